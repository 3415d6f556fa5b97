// Numbers and names as the YAML readers take them in: every number passes one check
// (base/numbers.hpp) where it is read, and every refusal names the file, the line and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <unistd.h>

#include "base/input_text.hpp"
#include "genetic/checkpoint.hpp"
#include "io/model_file.hpp"
#include "io/study_file.hpp"
#include "tire/peaks.hpp"
#include "tests/files.hpp"

namespace hardpoint::io {
namespace {

namespace fs = std::filesystem;
using hardpoint::test::slurp;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using ::testing::Contains;

const fs::path kExamples = fs::path(HARDPOINT_SOURCE_DIR) / "examples";

// A copy of a shipped file with one edit, beside the original's model (studies name it relatively).
struct Edited {
  fs::path path;
  Edited(const fs::path& original, const std::string& from, const std::string& to) {
    const std::string text = slurp(original);
    const std::string edited = std::regex_replace(text, std::regex(from), to, std::regex_constants::format_first_only);
    EXPECT_NE(edited, text) << from;
    const fs::path dir = fs::temp_directory_path() / ("hp_read_input_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::copy_file(original.parent_path() / "model.yaml", dir / "model.yaml", fs::copy_options::overwrite_existing);
    path = dir / original.filename();
    std::ofstream(path) << edited;
  }
};

const fs::path kModel = kExamples / "parametric" / "model.yaml";
const fs::path kRun1 = kExamples / "parametric" / "run01.yaml";

TEST(ReadInput, ModelCoordinatesMustBeUsableNumbers) {
  for (const char* bad : {"1e308", ".nan", "-.inf"}) {
    const Edited m(kModel, R"(CHAS_LowFor: \[[^,]+,)", std::string("CHAS_LowFor: [") + bad + ",");
    EXPECT_THAT([&] { read_model_spec(m.path); },
                ThrowsMessage<InputError>(HasSubstr(".CHAS_LowFor: expected a number, got '" + std::string(bad) + "'")))
        << bad;
  }
  // The message says why, not that the point "lies on the pivot axis".
  const Edited huge(kModel, R"(CHAS_LowFor: \[[^,]+,)", "CHAS_LowFor: [1e308,");
  EXPECT_THAT([&] { read_model_spec(huge.path); }, ThrowsMessage<InputError>(HasSubstr("1e+308 is too large")));
}

TEST(ReadInput, StudyTablesAndRegionsMustBeUsableNumbers) {
  const Edited target(kRun1, "target: 0", "target: {table: [[-50, 0], [0, .nan], [50, 0]]}");
  EXPECT_THAT([&] { read_study(target.path); },
              ThrowsMessage<InputError>(HasSubstr("objectives[0].target.table: expected a number, got '.nan'")));
  const Edited weight(kRun1, "target: 0", "target: 0, weight: {table: [[-50, 1], [50, .inf]]}");
  EXPECT_THAT([&] { read_study(weight.path); },
              ThrowsMessage<InputError>(HasSubstr("weight.table: expected a number, got '.inf': infinite")));
  const Edited sphere(kRun1, "radius: 50", "radius: 1e308");
  EXPECT_THAT([&] { read_study(sphere.path); },
              ThrowsMessage<InputError>(HasSubstr("run01.yaml:9: design[1].sphere.radius: expected a number, got "
                                                  "'1e308': 1e+308 is too large")));
}

// A channel is checked against the registry where the study names it, with its line.
// ga.seed takes what --seed takes: every 64-bit whole number, said with its range otherwise.
TEST(ReadInput, AStudySeedIsA64BitWholeNumber) {
  const Edited big(kRun1, "\n  seed: 1\n", "\n  seed: 18446744073709551615\n");
  EXPECT_EQ(read_study(big.path).ga.seed, 18446744073709551615ull);
  const Edited over(kRun1, "\n  seed: 1\n", "\n  seed: 18446744073709551616\n");
  EXPECT_THAT([&] { read_study(over.path); },
              ThrowsMessage<InputError>(HasSubstr("ga.seed: expected a whole number from 0 to 18446744073709551615, "
                                                  "got '18446744073709551616'")));
}

TEST(ReadInput, StudyChannelsAreTheRegistrysChannels) {
  const Edited typo(kRun1, "channel: toe_fl", "channel: toee_fl");
  EXPECT_THAT([&] { read_study(typo.path); },
              ThrowsMessage<InputError>(HasSubstr("run01.yaml:13: objectives[0].channel: 'toee_fl' is not a channel "
                                                  "(the channels: camber_fl|fr|rl|rr,")));
  const Edited scope(kRun1, "channel: toe_fl", "channel: toe_front");  // toe is a corner channel
  EXPECT_THAT([&] { read_study(scope.path); }, ThrowsMessage<InputError>(HasSubstr("'toe_front' is not a channel")));
  const Edited target(kRun1, "target: 0", "target: {channel: roll_centre_z}");  // an axle channel needs its axle
  EXPECT_THAT([&] { read_study(target.path); },
              ThrowsMessage<InputError>(HasSubstr("objectives[0].target.channel: 'roll_centre_z' is not a channel")));
  const Edited axle(kRun1, "target: 0", "target: {channel: toe_fr}");
  EXPECT_NO_THROW(read_study(axle.path));
}

// A tire target is read as the tire file and its loads; its value is the tire library's optimum
// (tire/peaks.hpp), computed when the study is prepared, not by the reader.
TEST(ReadInput, ATireTargetIsTheTiresOptimumComputedWhenTheStudyIsPrepared) {
  const fs::path tir = kExamples / "tires" / "mf_185_80R14.tir";
  const tire::Tire tyre = tire::read_tire(tir);
  const auto with = [&](const std::string& target) {
    return Edited(kRun1, "target: 0", "target: {tire: {file: " + tir.string() + ", " + target + "}}");
  };
  const Edited ackerman = with("ackerman: {inside_load: 645.6, outside_load: 6225.6}");
  const study::Study read = read_study(ackerman.path);
  ASSERT_EQ(read.objectives[0].target.kind, study::Target::Kind::Tire);
  EXPECT_EQ(read.objectives[0].target.value, 0);
  EXPECT_EQ(study::StudyProblem(read).study().objectives[0].target.value,
            tire::ackerman_target(tyre, {645.6, 0}, {6225.6, 0}));
  // This tire's camber optimum lies at its file's inclination limit, which a warning says.
  const Edited camber = with("camber: {load: 6225.6}");
  const study::StudyProblem p(read_study(camber.path));
  EXPECT_EQ(p.study().objectives[0].target.value, tire::best_camber(tyre, tire::Wheel::Outside, 6225.6).camber_deg);
  EXPECT_EQ(std::abs(p.study().objectives[0].target.value), tyre.inclination_limit);
  EXPECT_THAT(p.warnings(), Contains(HasSubstr("run01.yaml:13: objectives[0].target.tire: the best camber (-15.00 deg) "
                                               "lies at the limit of the tire file's inclination range")));
  const Edited negative = with("ackerman: {inside_load: 645.6, outside_load: -5}");
  EXPECT_THAT([&] { read_study(negative.path); },
              ThrowsMessage<InputError>(HasSubstr("run01.yaml:13: objectives[0].target.tire.ackerman.outside_load: "
                                                  "expected a positive tire load in N, got -5")));
  // A tire file that cannot be read is an I/O failure (exit 3), said with the study's line.
  const Edited missing(kRun1, "target: 0", "target: {tire: {file: /nonexistent.tir, camber: {load: 3000}}}");
  EXPECT_THAT([&] { read_study(missing.path); },
              ThrowsMessage<IoError>(HasSubstr("run01.yaml:13: objectives[0].target.tire.file: /nonexistent.tir")));
}

// roll_axis / pitch_axis: a fixed axis or `instant`, which needs both axles (run01's model has one).
// constraints: (docs/study.md "Constraints"): every refusal names the file, the line and the key.
TEST(ReadInput, StudyConstraintsAreRefusedClearly) {
  const auto refused = [&](const std::string& constraint, const std::string& message) {
    const Edited s(kRun1, "ga:", "constraints:\n  - " + constraint + "\nga:");
    EXPECT_THAT([&] { read_study(s.path); }, ThrowsMessage<InputError>(HasSubstr(message))) << constraint;
    EXPECT_THAT([&] { read_study(s.path); }, ThrowsMessage<InputError>(HasSubstr(s.path.string() + ":")));
  };
  refused("{name: c, evaluation: heave, channel: toee_fl, max: 1}", "constraints[0].channel: 'toee_fl' is not a channel");
  refused("{name: c, evaluation: heave, channel: toe_fl, statistic: mean, max: 1}",
          "unknown constraints[0].statistic 'mean'; valid: value, max_abs, range, slope");
  refused("{name: c, evaluation: heave, channel: toe_fl, min: 2, max: 1}", "constraints[0]: min 2 is above max 1");
  refused("{name: c, evaluation: heave, channel: toe_fl, max: .nan}", "constraints[0].max: expected a number, got '.nan'");
  refused("{name: c, evaluation: heave, channel: toe_fl, min: -.inf}", "constraints[0].min: expected a number, got '-.inf'");
  refused("{name: c, evaluation: heave, channel: toe_fl}", "constraints[0]: give min, max or both");
  refused("{name: c, evaluation: heave, channel: toe_fl, statistic: range, at: static, max: 1}",
          "constraints[0].at: a range covers every step");
  refused("{name: c, evaluation: heave, channel: toe_fl, max: 1, type: soft}", "missing key constraints[0].penalty");
  refused("{name: c, evaluation: heave, channel: toe_fl, max: 1, penalty: 2}", "a hard constraint has no penalty");
  refused("{objective: nothing, max: 1}", "constraints[0].objective: no objective named 'nothing'");
  refused("{objective: bump_steer, channel: toe_fl, max: 1}", "constraints[0].channel: not a key of a constraint on an objective");
  // At a step the evaluation does not have: refused when the study is prepared.
  const Edited at(kRun1, "ga:", "constraints:\n  - {name: c, evaluation: heave, channel: toe_fl, at: 12, max: 1}\nga:");
  EXPECT_THAT([&] { study::StudyProblem(read_study(at.path)); },
              ThrowsMessage<study::StudyError>(HasSubstr("constraint c: at 12 is not a step of evaluation heave")));
}

TEST(ReadInput, StudyMotionAxesAreFixedOrInstantWithBothAxles) {
  const Edited instant(kRun1, "range: \\[-50, 50, 5\\]", "range: [-50, 50, 5], pitch_axis: instant");
  EXPECT_THAT([&] { read_study(instant.path); },
              ThrowsMessage<InputError>(HasSubstr("run01.yaml:11: evaluations.heave.pitch_axis: instant needs both axles")));
  const Edited word(kRun1, "range: \\[-50, 50, 5\\]", "range: [-50, 50, 5], roll_axis: instantaneous");
  EXPECT_THAT([&] { read_study(word.path); },
              ThrowsMessage<InputError>(HasSubstr("evaluations.heave.roll_axis: expected instant or {point: [x, y, z], "
                                                  "direction: [dx, dy, dz]}, got 'instantaneous'")));
}

TEST(ReadInput, SpringRatesArePositiveFiniteNumbers) {
  for (const std::string bad : {"-5", "0", ".inf", ".nan"}) {
    const Edited m(kModel, "\n  steering:", "\n  spring_rate: " + bad + "\n  steering:");
    EXPECT_THAT([&] { read_model_spec(m.path); },
                ThrowsMessage<InputError>(HasSubstr("model.yaml:32: front.spring_rate: expected a")))
        << bad;
  }
  const Edited good(kModel, "\n  steering:", "\n  spring_rate: 120\n  steering:");
  EXPECT_EQ(read_model_spec(good.path).axle(Axle::Front).spring_rate, 120.0);
}

TEST(ReadInput, AKeyMustBeAName) {
  const Edited model(kModel, "\nname:", "\n[a, b]: 1\nname:");
  EXPECT_THAT([&] { read_model_spec(model.path); },
              ThrowsMessage<InputError>(HasSubstr(model.path.string() + ":")));
  EXPECT_THAT([&] { read_model_spec(model.path); },
              ThrowsMessage<InputError>(HasSubstr("expected a name as the key, got a list")));
  // A null key (`~: 1`) is nothing, not "a list or mapping".
  const Edited null_key(kModel, "\nname:", "\n~: 1\nname:");
  EXPECT_THAT([&] { read_model_spec(null_key.path); },
              ThrowsMessage<InputError>(HasSubstr("expected a name as the key, got nothing")));
  const Edited study(kRun1, "heave: \\{motion", "[x]: {motion");
  EXPECT_THAT([&] { read_study(study.path); },
              ThrowsMessage<InputError>(HasSubstr("evaluations: expected a name as the key")));
}

TEST(ReadInput, FilesThatCannotBeReadAsSuch) {
  // A file that cannot be read is an I/O failure (exit 3, docs/errors.md), not bad input.
  EXPECT_THAT([] { read_model_spec("/nonexistent/model.yaml"); },
              ThrowsMessage<IoError>("/nonexistent/model.yaml: no such file"));
  EXPECT_THAT([] { read_model_spec(kExamples); },
              ThrowsMessage<IoError>(kExamples.string() + ": is a directory, expected a model or study file"));
  // A list of millions of numbers would take gigabytes as YAML nodes: refused by its size first.
  const fs::path big = fs::temp_directory_path() / ("hp_read_input_big_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(big);
    out << "name: [";
    for (int i = 0; i < 2'500'000; ++i) out << "0,";
    out << "0]\n";
  }
  EXPECT_THAT([&] { read_model_spec(big); }, ThrowsMessage<InputError>(HasSubstr("larger than 4 MiB")));
  fs::remove(big);
}

TEST(ReadInput, AFileWithoutReadPermissionSaysSo) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files without read permission";
  const Edited locked(kModel, "\nname: ", "\nname:  ");
  fs::permissions(locked.path, fs::perms::none);
  EXPECT_THAT([&] { read_model_spec(locked.path); },
              ThrowsMessage<IoError>(locked.path.string() + ": cannot read: Permission denied"));
}

}  // namespace
}  // namespace hardpoint::io

namespace hardpoint {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The one vocabulary (base/errors.hpp): every library's errors fall into the four kinds that
// the CLI's exit status and the Python exception classes are made from.
TEST(ErrorKind, EveryLibrarysErrorsHaveTheirKind) {
  EXPECT_EQ(error_kind(InputError("x")), ErrorKind::bad_input);
  EXPECT_EQ(error_kind(std::invalid_argument("an Options::validate()")), ErrorKind::bad_input);
  EXPECT_EQ(error_kind(ModelError("x")), ErrorKind::bad_input);
  EXPECT_EQ(error_kind(genetic::CheckpointError("x")), ErrorKind::bad_input);
  EXPECT_EQ(error_kind(Incomplete("x")), ErrorKind::incomplete);
  EXPECT_EQ(error_kind(std::bad_alloc()), ErrorKind::incomplete);
  EXPECT_EQ(error_kind(IoError("x")), ErrorKind::io_failure);
  EXPECT_EQ(error_kind(std::filesystem::filesystem_error("x", std::make_error_code(std::errc::io_error))),
            ErrorKind::io_failure);
  // A broken promise of the code itself is never the user's bad input.
  EXPECT_EQ(error_kind(std::logic_error("x")), ErrorKind::internal);
  EXPECT_EQ(error_kind(std::out_of_range("x")), ErrorKind::internal);
  EXPECT_EQ(error_kind(std::runtime_error("x")), ErrorKind::internal);
  EXPECT_THAT(error_message(std::logic_error("no factors")), HasSubstr("internal error"));
  EXPECT_EQ(error_message(InputError("f.yaml:3: bad")), "f.yaml:3: bad");
}

TEST(ReadInput, AByteOrderMarkIsNotPartOfTheFirstName) {
  const fs::path file = fs::temp_directory_path() / ("hp_bom_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file) << "\xEF\xBB\xBFname,x\n";
  EXPECT_EQ(read_input(file, 100, "a table"), "name,x\n");
  fs::remove(file);
}

}  // namespace
}  // namespace hardpoint

namespace hardpoint::io {
namespace {

// Model files are written with the shortest text that reads back to the same double (the one
// writer behind optimize's best.yaml, import and Python's save): 60.4 stays 60.4, and
// 0.1 + 0.2 keeps the 17 digits it needs.
TEST(WriteModel, NumbersAreTheShortestThatReadBackTheSame) {
  ModelSpec spec = read_model_spec(std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml");
  spec.axle(Axle::Front).steering.c_factor = 60.4;
  spec.vehicle.mass = 1420;
  const double x = 0.1 + 0.2;  // 0.30000000000000004, not 0.3
  at(spec.axle(Axle::Front).left, "CHAS_LowFor").x() = x;
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("hp_shortest_" + std::to_string(::getpid()) + ".yaml");
  write_model_spec(spec, file);
  const std::string text = hardpoint::test::slurp(file);
  EXPECT_THAT(text, ::testing::HasSubstr("c_factor: 60.4\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("mass: 1420\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("CHAS_LowFor: [0.30000000000000004, "));
  const ModelSpec back = read_model_spec(file);
  EXPECT_EQ(back.axle(Axle::Front).steering.c_factor, 60.4);
  EXPECT_EQ(at(back.axle(Axle::Front).left, "CHAS_LowFor").x(), x);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace hardpoint::io
