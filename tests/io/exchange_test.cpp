// Import and export of hardpoints (Chrono JSON, Adams/Car .sub, CSV): the Chrono file's
// numbers converted by hand, round trips per format, unknown names listed, wrong units and
// axes caught.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <functional>
#include <sys/wait.h>

#include "io/adams_file.hpp"
#include "io/chrono_file.hpp"
#include "io/model_file.hpp"
#include "io/point_table.hpp"
#include "kinematics/sweep.hpp"

namespace hardpoint::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kData = fs::path(HARDPOINT_SOURCE_DIR) / "tests/io/data";

fs::path temp(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hp_exchange_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = temp(name);
  std::ofstream(p) << text;
  return p;
}

ImportOptions tyre(double diameter) {
  ImportOptions o;
  for (auto& a : o.overrides) a.tire_diameter = diameter, a.rim_diameter = 0.6 * diameter, a.tire_width = 220;
  return o;
}

// For files that do not give the steering: the Chrono car's rack (2 pi x 10 mm per revolution).
ImportOptions tyre_and_rack(double diameter) {
  ImportOptions o = tyre(diameter);
  o.overrides[0].c_factor = 2 * kPi * 10;
  return o;
}

ModelSpec import(const Exchange& ex, const ImportOptions& opt) {
  std::vector<std::string> notes;
  return to_model_spec(ex, opt, "test", notes);
}

ModelSpec chrono_car() {
  return import(read_chrono(kData / "chrono/hardpoint_vehicle.json", std::nullopt), tyre(620));
}

void expect_same(const ModelSpec& a, const ModelSpec& b, double tol = 1e-9) {
  for (Axle ax : kAxles) {
    for (Side s : {Side::Left, Side::Right}) {
      const Hardpoints pa = a.axle(ax).hardpoints(s), pb = b.axle(ax).hardpoints(s);
      for (const TypePoint& t : a.axle(ax).layout().points)
        EXPECT_LT((at(pa, t.name) - at(pb, t.name)).norm(), tol)
            << axle_name(ax) << " " << int(s) << " " << t.name;
      const WheelSpec &wa = a.axle(ax).wheel(s), &wb = b.axle(ax).wheel(s);
      EXPECT_NEAR(wa.half_track, wb.half_track, tol);
      EXPECT_NEAR(wa.longitudinal_offset, wb.longitudinal_offset, tol);
      EXPECT_NEAR(wa.vertical_offset, wb.vertical_offset, tol);
      EXPECT_NEAR(wa.static_camber, wb.static_camber, tol);
      EXPECT_NEAR(wa.static_toe, wb.static_toe, tol);
      EXPECT_NEAR(wa.tire_diameter, wb.tire_diameter, tol);
    }
    EXPECT_EQ(a.axle(ax).steering.type, b.axle(ax).steering.type);
    EXPECT_NEAR(a.axle(ax).steering.c_factor, b.axle(ax).steering.c_factor, tol);
    if (a.axle(ax).steering.type == SteeringSpec::Type::PitmanArm) {
      for (std::size_t i = 0; i < kPitmanPointCount; ++i)
        EXPECT_LT((a.axle(ax).steering.points[i] - b.axle(ax).steering.points[i]).norm(), tol) << kPitmanPointNames[i];
    }
  }
}

// DoubleWishbone.json by hand. The vehicle file places the suspension at (1.25, 0, -0.21) m
// (front) and (-1.25, 0, -0.21) m (rear); the spindle (wheel centre) is at (-0.040, 1.100,
// -0.026) m in the template, camber and toe 0, so the front contact patch lies one tyre
// radius (310 mm) straight below the front spindle: x = 1250 - 40 = 1210 mm, z = -210 - 26 - 310
// = -546 mm. That becomes the origin: a template point (x, y, z) m on the front axle lands at
// (1000x + 1250 - 1210, 1000y, 1000z - 210 + 546) mm, on the rear at x - 2500 mm.
TEST(ChronoImport, PointsAreTheFilesNumbersConverted) {
  const ModelSpec m = chrono_car();
  const Hardpoints& f = m.axle(Axle::Front).left;
  const Hardpoints& r = m.axle(Axle::Rear).left;
  auto expect = [](const Vec3& got, Vec3 want) { EXPECT_LT((got - want).norm(), 1e-9) << got.transpose(); };
  expect(at(f, "CHAS_UppFor"), {160 + 40, 539, 243 + 336});    // UCA Location Chassis Front
  expect(at(f, "CHAS_UppAft"), {-339 + 40, 587, 249 + 336});   // UCA Location Chassis Back
  expect(at(f, "UPRI_UppPnt"), {-88 + 40, 808, 243 + 336});    // UCA Location Upright
  expect(at(f, "CHAS_LowFor"), {199 + 40, 479, -206 + 336});   // LCA Location Chassis Front
  expect(at(f, "UPRI_LowPnt"), {-40 + 40, 898, -265 + 336});   // LCA Location Upright
  expect(at(f, "CHAS_TiePnt"), {-279 + 40, 479, -26 + 336});   // Tierod Location Chassis
  expect(at(f, "UPRI_TiePnt"), {-220 + 40, 898, -26 + 336});   // Tierod Location Upright
  expect(at(f, "CHAS_AttPnt"), {-64 + 40, 659, 94 + 336});     // Spring Location Chassis
  expect(at(f, "NSMA_AttPnt"), {-40 + 40, 718, -206 + 336});   // Spring Location Arm
  expect(at(r, "CHAS_UppFor"), {160 + 40 - 2500, 539, 243 + 336});
  const WheelSpec& w = m.axle(Axle::Front).wheel_left;
  EXPECT_NEAR(w.half_track, 1100, 1e-9);  // spindle y, camber 0
  EXPECT_NEAR(w.longitudinal_offset, 0, 1e-9);
  EXPECT_NEAR(m.axle(Axle::Rear).wheel_left.longitudinal_offset, -2500, 1e-9);
  // The rack's c-factor: one pinion revolution, 2 pi x 10 mm.
  EXPECT_EQ(m.axle(Axle::Front).steering.type, SteeringSpec::Type::Rack);
  EXPECT_NEAR(m.axle(Axle::Front).steering.c_factor, 2 * kPi * 10, 1e-9);
  EXPECT_EQ(m.axle(Axle::Rear).steering.type, SteeringSpec::Type::Fixed);
}

TEST(ChronoImport, TyreFileAndShockListed) {
  const TireSize t = read_chrono_tire(kData / "chrono/hardpoint_tire.json");
  EXPECT_NEAR(t.diameter, 620, 1e-9);
  EXPECT_NEAR(t.width, 220, 1e-9);
  const Exchange ex = read_chrono(kData / "chrono/hardpoint_vehicle.json", std::nullopt);
  EXPECT_THAT(ex.unknown, ::testing::Contains(HasSubstr("Shock.Location Chassis")));
  EXPECT_THAT(ex.unknown, ::testing::Contains(HasSubstr("Shock.Location Arm")));
}

// MultiLink.json by hand. The vehicle file puts the DoubleWishbone in front as above (origin at
// x = 1210 mm, z = -546 mm) and the MultiLink at (-1.25, 0, -0.236) m, its spindle at (0, 0.950,
// 0) m: a rear template point (x, y, z) m lands at (1000x - 1250 - 1210, 1000y, 1000z - 236 +
// 546) mm. The upper arm's upright end is both upper links' upright end.
TEST(ChronoImport, AMultiLinkIsAFiveLinkWithTheFilesNumbersConverted) {
  const Exchange ex = read_chrono(kData / "chrono/hardpoint_multilink_vehicle.json", std::nullopt);
  ASSERT_TRUE(ex.axle(Axle::Rear).layout);
  EXPECT_EQ(ex.axle(Axle::Rear).layout->type, SuspensionType::FiveLink);
  EXPECT_THAT(ex.notes, ::testing::Contains(HasSubstr("MultiLink as a five_link")));
  EXPECT_THAT(ex.unknown, ::testing::Contains(HasSubstr("MultiLink.json: Shock.Location Link")));
  const ModelSpec m = import(ex, tyre(620));
  EXPECT_EQ(m.axle(Axle::Rear).type, SuspensionType::FiveLink);
  const Hardpoints& r = m.axle(Axle::Rear).left;
  auto expect = [](const Vec3& got, Vec3 want) { EXPECT_LT((got - want).norm(), 1e-9) << got.transpose(); };
  expect(at(r, "CHAS_UppFor"), {60 - 2460, 547, 82 + 310});     // Upper Arm Location Chassis Front
  expect(at(r, "CHAS_UppAft"), {-157 - 2460, 508, 62 + 310});   // Upper Arm Location Chassis Back
  expect(at(r, "UPRI_UppFor"), {56 - 2460, 864, 151 + 310});    // Upper Arm Location Upright
  expect(at(r, "UPRI_UppAft"), {56 - 2460, 864, 151 + 310});
  expect(at(r, "CHAS_LowFor"), {723 - 2460, 599, -72 + 310});   // Trailing Link Location Chassis
  expect(at(r, "UPRI_LowFor"), {0 - 2460, 864, -156 + 310});    // Trailing Link Location Upright
  expect(at(r, "CHAS_LowAft"), {36 - 2460, 338, -133 + 310});   // Lateral Location Chassis
  expect(at(r, "UPRI_LowAft"), {29 - 2460, 842, -93 + 310});    // Lateral Location Upright
  expect(at(r, "CHAS_TiePnt"), {-257 - 2460, 320, -116 + 310}); // Tierod Location Chassis
  expect(at(r, "UPRI_TiePnt"), {-144 - 2460, 862, -56 + 310});  // Tierod Location Upright
  expect(at(r, "CHAS_AttPnt"), {181 - 2460, 641, 110 + 310});   // Spring Location Chassis
  expect(at(r, "NSMA_AttPnt"), {181 - 2460, 669, -164 + 310});  // Spring Location Link
  EXPECT_NEAR(m.axle(Axle::Rear).wheel_left.half_track, 950, 1e-9);
  EXPECT_NEAR(m.axle(Axle::Rear).wheel_left.longitudinal_offset, -2460, 1e-9);
  EXPECT_EQ(m.axle(Axle::Rear).steering.type, SteeringSpec::Type::Fixed);
  // The shipped example is this import (its numbers rounded to 6 decimals).
  expect_same(m, read_model_spec(fs::path(HARDPOINT_SOURCE_DIR) / "examples/five-link/model.yaml"), 1e-6);
}

// SemiTrailingArm.json by hand, placed as the MultiLink above (its spindle at (0, 1.1, 0) m):
// a rear point (x, y, z) m lands at (1000x - 2460, 1000y, 1000z + 310) mm.
TEST(ChronoImport, ASemiTrailingArmIsTheSemiTrailingArmType) {
  const Exchange ex = read_chrono(kData / "chrono/hardpoint_semitrailing_vehicle.json", std::nullopt);
  ASSERT_TRUE(ex.axle(Axle::Rear).layout);
  EXPECT_EQ(ex.axle(Axle::Rear).layout->type, SuspensionType::SemiTrailingArm);
  for (const char* u : {"SemiTrailingArm.json: Trailing Arm.Location Spindle", "SemiTrailingArm.json: Shock.Location Chassis",
                        "SemiTrailingArm.json: Shock.Location Arm"})
    EXPECT_THAT(ex.unknown, ::testing::Contains(HasSubstr(u)));
  const ModelSpec m = import(ex, tyre(620));
  const Hardpoints& r = m.axle(Axle::Rear).left;
  auto expect = [](const Vec3& got, Vec3 want) { EXPECT_LT((got - want).norm(), 1e-9) << got.transpose(); };
  expect(at(r, "CHAS_ArmFor"), {500 - 2460, 900, 0 + 310});    // Trailing Arm Location Chassis Outer
  expect(at(r, "CHAS_ArmAft"), {420 - 2460, 600, -50 + 310});  // Trailing Arm Location Chassis Inner
  expect(at(r, "CHAS_AttPnt"), {300 - 2460, 800, 400 + 310});  // Spring Location Chassis
  expect(at(r, "NSMA_AttPnt"), {300 - 2460, 800, 0 + 310});    // Spring Location Arm
  EXPECT_NEAR(m.axle(Axle::Rear).wheel_left.half_track, 1100, 1e-9);
  EXPECT_NEAR(m.axle(Axle::Rear).wheel_left.longitudinal_offset, -2460, 1e-9);
  EXPECT_EQ(m.axle(Axle::Rear).steering.type, SteeringSpec::Type::Fixed);
  const Model model = build_model(m);  // a car that sweeps
  EXPECT_TRUE(run_sweep(model, {Motion::Heave, -50, 50, 10, {}, {}, {}}).complete());
}

TEST(ChronoImport, TemplateAloneNeedsAWheelbase) {
  try {
    read_chrono(kData / "chrono/DoubleWishbone.json", std::nullopt);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--wheelbase"));
  }
  // With one, both axles get the template: the same car as the vehicle file's.
  ImportOptions opt = tyre(620);
  opt.overrides[0].c_factor = 60;  // no steering file: --c-factor
  expect_same(import(read_chrono(kData / "chrono/DoubleWishbone.json", 2500.0), opt), [] {
    ModelSpec m = chrono_car();
    m.axle(Axle::Front).steering.c_factor = 60;
    return m;
  }());
}

std::string slurp_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// nlohmann keeps the last of two equal keys; the reader refuses the second, naming its path.
// A parse error or a value of the wrong type names the file, the key and what was found.
TEST(ChronoImport, DuplicatedKeysAndWrongTypesAreNamed) {
  const std::string text = slurp_text(kData / "chrono/DoubleWishbone.json");
  const fs::path twice = write("twice.json", replaced(text, "\"Mass\":                     23.965,",
                                                      "\"Mass\": 23.965, \"COM\": [0, 0, 0],"));
  EXPECT_THAT(error_of([&] { read_chrono(twice, 2500.0); }),
              HasSubstr("twice.json: \"Lower Control Arm.COM\" is given twice in one object"));
  const fs::path overflow = write("overflow.json", replaced(text, "23.965", "1e400"));
  const std::string o = error_of([&] { read_chrono(overflow, 2500.0); });
  EXPECT_THAT(o, HasSubstr("overflow.json: invalid JSON: number overflow parsing '1e400'"));
  EXPECT_THAT(o, ::testing::Not(HasSubstr("[json.exception")));
  const fs::path text_type = write("type.json", replaced(text, "\"Template\":", "\"Template\": 3, \"x\":"));
  EXPECT_THAT(error_of([&] { read_chrono(text_type, 2500.0); }), HasSubstr("\"Template\": expected a string, got 3"));
}

// import -> export -> import, for each format, gives the same model.
TEST(RoundTrip, Chrono) {
  const ModelSpec a = chrono_car();
  write_chrono(from_model_spec(a), temp("car.json"));
  ImportOptions opt;
  for (auto& o : opt.overrides) {
    const TireSize t = read_chrono_tire(temp("car_front_tire.json"));
    o.tire_diameter = t.diameter, o.tire_width = t.width, o.rim_diameter = t.rim_diameter;
  }
  expect_same(a, import(read_chrono(temp("car.json"), std::nullopt), opt));
}

TEST(RoundTrip, Adams) {
  const ModelSpec a = chrono_car();
  std::vector<std::string> notes;
  const auto files = write_adams(from_model_spec(a), temp("car.sub"), notes);
  EXPECT_THAT(notes, ::testing::IsEmpty());  // a double A-arm car: every point has its template name
  ASSERT_EQ(files.size(), 2u);
  ImportOptions opt;
  opt.base = a;  // tyre sizes and the c-factor: not in a subsystem file (the points are)
  expect_same(a, import(read_adams({files[0], files[1]}), opt));
}

TEST(RoundTrip, CsvWithAnAsymmetricAxle) {
  ModelSpec a = chrono_car();
  Hardpoints right = mirror(a.axle(Axle::Rear).left);
  at(right, "CHAS_TiePnt") += Vec3(3, -2, 1);
  a.axle(Axle::Rear).right = right;
  write_point_table(from_model_spec(a), temp("car.csv"));
  ImportOptions opt;
  opt.base = a;  // tyre sizes and the c-factor
  const ModelSpec b = import(read_point_table(temp("car.csv")), opt);
  ASSERT_TRUE(b.axle(Axle::Rear).right);
  EXPECT_FALSE(b.axle(Axle::Front).right);
  expect_same(a, b);
}

// A hand-written subsystem without a symmetry column (hpl_ names), in Adams' axes.
constexpr const char* kSub = R"($---------------------------------------------------------------------MDI_HEADER
[MDI_HEADER]
 FILE_TYPE  =  'sub'
 FILE_VERSION  =  4.0
$--------------------------------------------------------------------------UNITS
[UNITS]
 LENGTH  =  'mm'
 ANGLE  =  'deg'
[SUBSYSTEM_HEADER]
 MINOR_ROLE  =  'front'
[HARDPOINT]
{hardpoint_name  x_value  y_value  z_value}
'hpl_lca_front'  -239.0  -479.0  130.0
'hpl_lca_rear'  239.0  -539.0  136.0
'hpl_lca_outer'  0.0  -898.0  71.0
'hpl_uca_front'  -200.0  -539.0  579.0
'hpl_uca_rear'  299.0  -587.0  585.0
'hpl_uca_outer'  48.0  -808.0  579.0
'hpl_tierod_inner'  239.0  -479.0  310.0
'hpl_tierod_outer'  180.0  -898.0  310.0
'hpl_spring_lower'  0.0  -718.0  130.0
'hpl_spring_upper'  24.0  -659.0  430.0
'hpl_wheel_center'  0.0  -1100.0  310.0
'hpl_drive_shaft_inr'  0.0  -300.0  310.0
'hps_global_reference'  0.0  0.0  0.0
[PARAMETER]
{parameter_name  symmetry  type  value}
'camber_angle'  'left/right'  'real'  -1.5
)";

TEST(AdamsImport, AxesUnitsAndUnknownNames) {
  const fs::path sub = write("front.sub", kSub);
  const Exchange ex = read_adams({sub});
  // Adams X rearward, Y right: ISO (x, y, z) = (-x, -y, z).
  EXPECT_LT((ex.axle(Axle::Front).left.at("CHAS_LowFor") - Vec3(239, 479, 130)).norm(), 1e-12);
  EXPECT_LT((ex.axle(Axle::Front).left.at("TIRE_WheelCentre") - Vec3(0, 1100, 310)).norm(), 1e-12);
  EXPECT_EQ(ex.axle(Axle::Front).static_camber, -1.5);
  EXPECT_THAT(ex.unknown, ::testing::ElementsAre(HasSubstr("front.sub:24: drive_shaft_inr"),
                                                 HasSubstr("front.sub:25: global_reference (single)")));
  // In metres the same numbers are a car 1000 times too large.
  std::string metres = kSub;
  metres.replace(metres.find("'mm'"), 4, "'meter'");
  ImportOptions opt = tyre(620);
  opt.overrides[0].c_factor = 60;
  Exchange big = read_adams({write("big.sub", metres)});
  big.axle(Axle::Rear) = big.axle(Axle::Front);
  for (auto& [n, p] : big.axle(Axle::Rear).left) p.x() -= 2500e3;
  try {
    import(big, opt);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("front track is 2.2"));
    EXPECT_THAT(e.what(), HasSubstr("mm read as metres"));
  }
}

TEST(AdamsImport, BadNumberNamesFileAndLine) {
  std::string bad = kSub;
  bad.replace(bad.find("-239.0"), 6, "-2x9.0");
  try {
    read_adams({write("bad.sub", bad)});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.sub:13: lca_front x: expected a number, got '-2x9.0'"));
  }
}

TEST(AdamsImport, DuplicatesAndUnknownUnitsAreRefusedAMissingUnitsBlockIsSaid) {
  EXPECT_THAT(error_of([] { read_adams({write("p.sub", replaced(kSub, "'hpl_lca_rear'", "'hpl_lca_front'"))}); }),
              HasSubstr("p.sub:14: lca_front (left) is given twice"));
  EXPECT_THAT(error_of([] { read_adams({write("k.sub", replaced(kSub, " ANGLE  =  'deg'", " LENGTH = 'm'"))}); }),
              HasSubstr("k.sub:8: [UNITS] LENGTH is given twice (first on line 7)"));
  EXPECT_THAT(error_of([] { read_adams({write("b.sub", replaced(kSub, "[SUBSYSTEM_HEADER]", "[UNITS]"))}); }),
              HasSubstr("b.sub:9: [UNITS] is given twice"));
  EXPECT_THAT(error_of([] { read_adams({write("g.sub", replaced(kSub, "'deg'", "'grad'"))}); }),
              HasSubstr("g.sub: [UNITS] ANGLE = 'GRAD': expected deg or radian"));
  const Exchange none = read_adams({write("n.sub", replaced(kSub, "[UNITS]", "[OTHER]"))});
  EXPECT_THAT(none.notes, ::testing::ElementsAre(HasSubstr("n.sub: no [UNITS] block: lengths taken as mm, angles as degrees")));
  EXPECT_TRUE(read_adams({write("u.sub", kSub)}).notes.empty());
}

TEST(CsvImport, AnOpenQuoteOrARepeatedColumnIsRefused) {
  EXPECT_THAT(error_of([] { read_point_table(write("q.csv", "name,x,y,z\n\"CHAS_LowFor,1,2,3\n")); }),
              HasSubstr("q.csv:2: a quote (\") is not closed on this line"));
  EXPECT_THAT(error_of([] { read_point_table(write("c.csv", "name,x,y,z,x\nCHAS_LowFor,1,2,3,4\n")); }),
              HasSubstr("c.csv:1: the column x is given twice"));
}

// A c-factor no rack has is refused where the model is made (build_model, as for every reader),
// with the range in the message.
TEST(Import, AnImplausibleCFactorIsRefused) {
  ImportOptions opt = tyre(620);
  opt.overrides[0].c_factor = 1e300;
  const std::string e = error_of([&] { import(read_chrono(kData / "chrono/DoubleWishbone.json", 2500.0), opt); });
  EXPECT_THAT(e, HasSubstr("test: front axle: steering.c_factor: expected 10 to 500 mm per steering-wheel revolution, got 1e+300"));
}

std::string table(double scale, double sx, double sy) {
  std::string out = "name;x;y;z;axle\n\"UNKNOWN_Pnt\";1;2;3;front\n";
  const Exchange car = from_model_spec(chrono_car());
  for (Axle a : kAxles)
    for (const auto& [name, p] : car.axle(a).left)
      out += fmt::format("{};{};{};{};{}\n", name, sx * scale * p.x(), sy * scale * p.y(), scale * p.z(), axle_name(a));
  return out;
}

TEST(CsvImport, UnknownNamesListedAndSemicolons) {
  const Exchange ex = read_point_table(write("points.csv", table(1, 1, 1)));
  EXPECT_THAT(ex.unknown, ::testing::ElementsAre(HasSubstr("points.csv:2: UNKNOWN_Pnt")));
  expect_same(chrono_car(), import(ex, tyre_and_rack(620)));
}

TEST(CsvImport, WrongUnitsAndAxesAreCaught) {
  auto error = [](const std::string& text) {
    try {
      import(read_point_table(write("wrong.csv", text)), tyre_and_rack(620));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Metres in a file read as mm: the 2.2 m track becomes 2.2 mm (the tyres stay 620 mm, so the
  // contact patches are off the ground plane first unless the heights are consistent: use a
  // tyre of 0.62 mm too).
  const std::string metres = [&] {
    try {
      ImportOptions opt = tyre_and_rack(0.62);
      opt.overrides[0].rim_diameter = opt.overrides[1].rim_diameter = 0.4;
      opt.overrides[0].tire_width = opt.overrides[1].tire_width = 0.2;
      import(read_point_table(write("metres.csv", table(0.001, 1, 1))), opt);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }();
  EXPECT_THAT(metres, HasSubstr("front track is 2.2 mm, expected 500-3500 mm: a file in metres read as mm?"));
  EXPECT_THAT(error(table(1, 1, -1)), HasSubstr("does the file's Y axis point right?"));
  EXPECT_THAT(error(table(1, -1, 1)), HasSubstr("does the file's X axis point rearward?"));
}

// The commands as a user meets them: what is not imported is listed, bad input exits 1 naming
// the file and the option that is missing.
int run(const std::string& args, std::string& out) {
  const fs::path log = temp("cli.log");
  const int raw = std::system((std::string(HARDPOINT_BINARY_DIR) + "/hardpoint " + args + " >" + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  out.assign(std::istreambuf_iterator<char>(in), {});
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(ImportCommand, ListsWhatIsNotImportedAndNamesWhatIsMissing) {
  std::string out;
  const std::string vehicle = (kData / "chrono/hardpoint_vehicle.json").string();
  const std::string model = temp("cli.yaml").string();
  ASSERT_EQ(run("import " + vehicle + " --tire " + (kData / "chrono/hardpoint_tire.json").string() + " -o " + model, out), 0) << out;
  EXPECT_THAT(out, HasSubstr("not imported (no counterpart in the model): "));
  EXPECT_THAT(out, HasSubstr("Shock.Location Arm"));
  EXPECT_THAT(out, HasSubstr("note: vehicle data are not in the file"));
  EXPECT_THAT(out, HasSubstr("track 2200.0 / 2200.0 mm, wheelbase 2500.0 mm"));
  expect_same(read_model_spec(model), [] {
    ModelSpec m = chrono_car();
    for (auto& a : m.axles) a.wheel_left.tire_width = 220;
    return m;
  }());
  EXPECT_EQ(run("import " + vehicle + " -o " + model, out), 1);
  EXPECT_THAT(out, HasSubstr("front axle: the file gives no tyre diameter: give --tire-diameter, --tire or --template"));
  const std::string alone = (kData / "chrono/DoubleWishbone.json").string();
  EXPECT_EQ(run("import " + alone + " --tire-diameter 620 -o " + model, out), 1);
  EXPECT_THAT(out, HasSubstr(alone + ": a suspension template describes one axle: give --wheelbase MM"));
  // A table of its header alone (or of names the model has not) gives no point: refused, not
  // made into the template's car.
  const std::string gt3 = std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml";
  const std::string header = write("header.csv", "name,axle,side,x,y,z\n").string();
  EXPECT_EQ(run("import " + header + " --template " + gt3 + " -o " + model, out), 1);
  EXPECT_THAT(out, HasSubstr(header + ": no point of the model in the file (the model's points: CHAS_LowFor, "));
  const std::string other = write("other.csv", "name,x,y,z\nUNKNOWN_Pnt,1,2,3\n").string();
  EXPECT_EQ(run("import " + other + " --template " + gt3 + " -o " + model, out), 1);
  EXPECT_THAT(out, HasSubstr("no point of the model in the file; not points of the model: " + other + ":2: UNKNOWN_Pnt"));
}

// ---- Every type: MacPherson struts, rockers, rods and bars (issue 23, "Exchange for every type")

const fs::path kExamples = fs::path(HARDPOINT_SOURCE_DIR) / "examples";

ExchangeLayout layout_of_axle(const AxleSpec& a) { return {a.type, a.actuation, a.bar}; }

// hardpoint_macpherson.json is examples/macpherson's front written in the keys of Chrono's
// MacPhersonStrut template (metres, its frame 0.3 m above the ground, camber and toe 0; the
// strut is its spring's axis). Alone, with --wheelbase 2600, it gives both axles: each point is
// the example's (the rear 2600 mm back), since the 632 mm tyre puts the contact patch 0.316 m
// under the 0.016 m spindle, on the example's ground.
TEST(ChronoImport, AMacPhersonStrutIsTheMacPhersonType) {
  const Exchange ex = read_chrono(kData / "chrono/hardpoint_macpherson.json", 2600.0);
  const ModelSpec m = import(ex, tyre_and_rack(632));
  const ModelSpec example = read_model_spec(kExamples / "macpherson/model.yaml");
  const AxleSpec& want = example.axle(Axle::Front);
  for (Axle a : kAxles) {
    EXPECT_EQ(m.axle(a).type, SuspensionType::MacPherson) << axle_name(a);
    for (const TypePoint& t : want.layout().points) {
      const Vec3 p = at(want.left, t.name) - Vec3(a == Axle::Rear ? 2600 : 0, 0, 0);
      EXPECT_LT((at(m.axle(a).left, t.name) - p).norm(), 1e-9) << axle_name(a) << " " << t.name;
    }
    EXPECT_NEAR(m.axle(a).wheel_left.half_track, 760, 1e-9);
  }
  EXPECT_THAT(ex.unknown, ::testing::Contains(HasSubstr("Shock.Location Chassis")));
}

// hardpoint_antirollbar.json is an AntirollBarRSD (Arm Length L 0.52 m, Width W 0.2 m,
// Droplink Height H -0.07 m, 3000 N m/rad) at (-0.26, 0, -0.05) m on the front axle of
// hardpoint_vehicle_arb.json, whose template frame is 0.3 m above the ground (as above). By
// Chrono's ChAntirollBarRSD the tube turns about Y; the left arm runs from (0, L, 0) to
// (W, L, 0) and the drop link goes H down to the lower control arm: CHAS_BarPnt (-260, 520,
// 250) mm, BARA_LnkPnt (-60, 520, 250), LOWA_BarPnt (-60, 520, 180); 3000 N m/rad is
// 3000 pi / 180 N m/deg.
TEST(ChronoImport, AnAntirollBarRSDIsAUBarOnTheLowerArm) {
  const Exchange ex = read_chrono(kData / "chrono/hardpoint_vehicle_arb.json", std::nullopt);
  const ModelSpec m = import(ex, tyre(632));
  const AxleSpec& f = m.axle(Axle::Front);
  EXPECT_EQ(f.bar.type, BarSpec::Type::UBar);
  EXPECT_EQ(f.bar.on, Mount::LowerArm);
  EXPECT_NEAR(f.bar.stiffness, 3000 * kPi / 180, 1e-9);
  EXPECT_LT((at(f.left, "CHAS_BarPnt") - Vec3(-260, 520, 250)).norm(), 1e-9);
  EXPECT_LT((at(f.left, "BARA_LnkPnt") - Vec3(-60, 520, 250)).norm(), 1e-9);
  EXPECT_LT((at(f.left, "LOWA_BarPnt") - Vec3(-60, 520, 180)).norm(), 1e-9);
  EXPECT_EQ(m.axle(Axle::Rear).bar.type, BarSpec::Type::None);
  EXPECT_NO_THROW(build_model(m));
  // A bar of another template is named, never dropped silently.
  fs::create_directories(temp("chrono"));
  for (const char* f : {"hardpoint_macpherson.json", "hardpoint_rack.json"})
    fs::copy_file(kData / "chrono" / f, temp("chrono") / f, fs::copy_options::overwrite_existing);
  write("chrono/hardpoint_antirollbar.json",
        replaced(slurp_text(kData / "chrono/hardpoint_antirollbar.json"), "AntirollBarRSD", "AntirollBarBeam"));
  const Exchange other = read_chrono(write("arb.json", slurp_text(kData / "chrono/hardpoint_vehicle_arb.json")), std::nullopt);
  EXPECT_THAT(other.unknown, ::testing::Contains(HasSubstr(
                                 "hardpoint_antirollbar.json: Template \"AntirollBarBeam\" (the anti-roll bar imported is AntirollBarRSD)")));
  EXPECT_EQ(import(other, tyre(632)).axle(Axle::Front).bar.type, BarSpec::Type::None);
}

// Every layout a file's points can describe has points of its own, which name it back.
TEST(Exchange, EveryLayoutIsToldByItsPoints) {
  ASSERT_FALSE(exchange_layouts().empty());
  for (const ExchangeLayout& l : exchange_layouts()) {
    std::vector<std::string> names;
    for (const TypePoint& t : axle_layout(l.type, l.actuation, l.bar).points) names.emplace_back(t.name);
    const std::optional<ExchangeLayout> back = layout_of(names);
    ASSERT_TRUE(back) << axle_layout(l.type, l.actuation, l.bar).what();
    EXPECT_TRUE(*back == l) << axle_layout(l.type, l.actuation, l.bar).what() << " read back as "
                            << axle_layout(back->type, back->actuation, back->bar).what();
  }
}

// What neither a table nor a subsystem file gives: the wheels and the steering, as options.
ImportOptions wheels_of(const ModelSpec& m) {
  ImportOptions o;
  for (Axle a : kAxles) {
    const WheelSpec& w = m.axle(a).wheel_left;
    ExchangeAxle& x = o.overrides[int(a)];
    x.tire_diameter = w.tire_diameter, x.rim_diameter = w.rim_diameter, x.tire_width = w.tire_width;
    x.static_camber = w.static_camber, x.static_toe = w.static_toe;
    x.rack = m.axle(a).steering.type == SteeringSpec::Type::Rack;
    if (*x.rack) x.c_factor = m.axle(a).steering.c_factor;
  }
  return o;
}

// Export then import, through a CSV table and Adams subsystem files, gives the same points to
// 1e-9 mm for rockers with push and pull rods, a separate damper, U-bars and T-bars on rockers
// and lower arms and MacPherson struts; with the model as --template the same layout, bar
// stiffness included; without it the layout from the points alone (the stiffness 0).
// examples/pitman's front (a single-axle model) with its double A-arms behind it too, 3300 mm
// back, steered by a fixed toe link; in the import's frame (the origin on the ground under the
// front contact patches: every point moved by minus the front wheel's offsets), or in the file's.
ModelSpec pitman_car(bool ground_frame = true) {
  ModelSpec spec = read_model_spec(kExamples / "pitman/model.yaml");
  AxleSpec& front = spec.axle(Axle::Front);
  const Vec3 to_ground = ground_frame ? Vec3(-front.wheel_left.longitudinal_offset, 0, -front.wheel_left.vertical_offset)
                                      : Vec3::Zero();
  for (const TypePoint& t : front.layout().points) at(front.left, t.name) += to_ground;
  for (Vec3& p : front.steering.points) p += to_ground;
  if (ground_frame) front.wheel_left.longitudinal_offset = front.wheel_left.vertical_offset = 0;
  AxleSpec rear = front;
  rear.steering = {};
  for (const TypePoint& t : rear.layout().points) at(rear.left, t.name) += Vec3(-3300, 0, 0);
  rear.wheel_left.longitudinal_offset -= 3300;
  spec.axle(Axle::Rear) = rear;
  spec.present[int(Axle::Rear)] = true;
  return spec;
}

TEST(RoundTrip, RockersRodsBarsStrutsAndEveryTypeThroughCsvAndAdams) {
  for (const ModelSpec& a : {read_model_spec(kExamples / "fsae/model.yaml"), read_model_spec(kExamples / "fsae/model-tbar.yaml"),
                             read_model_spec(kExamples / "macpherson/model.yaml"),
                             read_model_spec(kExamples / "five-link/model.yaml"),
                             read_model_spec(kExamples / "semi-trailing/model.yaml"), pitman_car()}) {
    SCOPED_TRACE(a.name);
    const Exchange ex = from_model_spec(a);
    write_point_table(ex, temp("every.csv"));
    std::vector<std::string> notes;
    const auto files = write_adams(ex, temp("every.sub"), notes);
    const auto read_csv = [&] { return read_point_table(temp("every.csv")); };
    const auto read_sub = [&] { return read_adams({files[0], files[1]}); };
    ImportOptions with = wheels_of(a), bare = wheels_of(a);
    with.base = a;
    for (const auto& [format, read] : std::vector<std::pair<const char*, std::function<Exchange()>>>{
             {"csv", read_csv}, {"adams", read_sub}}) {
      SCOPED_TRACE(format);
      const ModelSpec b = import(read(), with), c = import(read(), bare);
      expect_same(a, b);
      expect_same(a, c);
      // The Pitman arm's box ratio is in no table: the base model's, or 1.
      EXPECT_EQ(b.axle(Axle::Front).steering.box_ratio, a.axle(Axle::Front).steering.box_ratio);
      for (Axle ax : kAxles) {
        EXPECT_TRUE(layout_of_axle(b.axle(ax)) == layout_of_axle(a.axle(ax))) << axle_name(ax);
        ExchangeLayout labels = layout_of_axle(a.axle(ax));
        labels.bar.stiffness = 0;
        EXPECT_TRUE(layout_of_axle(c.axle(ax)) == labels) << axle_name(ax);
      }
    }
  }
}

// Chrono's templates carry MacPherson struts, AntirollBarRSD U-bars (on the lower arm, its arm
// along X, its drop link vertical), five-links whose upper links meet at the upright (its
// MultiLink) and semi-trailing arms: export then import gives the same points and bar.
TEST(RoundTrip, ChronoStrutsMultiLinksSemiTrailingArmsAndAntirollBar) {
  for (const ModelSpec& a : {read_model_spec(kExamples / "macpherson/model.yaml"),
                             import(read_chrono(kData / "chrono/hardpoint_vehicle_arb.json", std::nullopt), tyre(632)),
                             read_model_spec(kExamples / "five-link/model.yaml"),
                             read_model_spec(kExamples / "semi-trailing/model.yaml")}) {
    write_chrono(from_model_spec(a), temp("strut.json"));
    ImportOptions opt;
    for (Axle ax : kAxles) {
      const TireSize t = read_chrono_tire(temp(fmt::format("strut_{}_tire.json", axle_name(ax))));
      auto& o = opt.overrides[int(ax)];
      o.tire_diameter = t.diameter, o.tire_width = t.width, o.rim_diameter = t.rim_diameter;
    }
    const ModelSpec b = import(read_chrono(temp("strut.json"), std::nullopt), opt);
    expect_same(a, b);
    for (Axle ax : kAxles) EXPECT_TRUE(layout_of_axle(b.axle(ax)) == layout_of_axle(a.axle(ax))) << a.name << " " << axle_name(ax);
  }
}

// A Pitman arm's box ratio is said as not carried by a table; Chrono's export, which writes a
// RackPinion only, refuses it.
TEST(ExportCommand, APitmanArmsBoxRatioIsSaidAndChronoRefusesIt) {
  const Exchange ex = from_model_spec(pitman_car());
  EXPECT_THAT(not_carried_by_points(ex),
              ::testing::Contains("front axle: the Pitman arm's box_ratio, 16 (steering-wheel deg per arm deg)"));
  EXPECT_EQ(error_of([&] { write_chrono(ex, temp("pitman_car.json")); }),
            "front axle: a Pitman-arm steering: the Chrono export writes a RackPinion steering only; export it with "
            "--format csv or adams");
  // In the file's own frame (the ground 493 mm below its origin) the import moves the linkage
  // with the corners: each point keeps its place relative to CHAS_LowFor.
  const ModelSpec a = pitman_car(false);
  write_point_table(from_model_spec(a), temp("pitman_car.csv"));
  const ModelSpec b = import(read_point_table(temp("pitman_car.csv")), wheels_of(a));
  const Vec3 shift = at(b.axle(Axle::Front).left, "CHAS_LowFor") - at(a.axle(Axle::Front).left, "CHAS_LowFor");
  EXPECT_GT(shift.norm(), 400);
  for (std::size_t i = 0; i < kPitmanPointCount; ++i)
    EXPECT_LT((b.axle(Axle::Front).steering.points[i] - a.axle(Axle::Front).steering.points[i] - shift).norm(), 1e-9)
        << kPitmanPointNames[i];
}

// Chrono's MultiLink has an upper A-arm: one point on the upright for both upper links. A
// five-link whose upper links do not meet there is refused with the reason, nothing written.
TEST(ChronoExport, AFiveLinkWhoseUpperLinksDoNotMeetIsRefused) {
  ModelSpec spec = read_model_spec(kExamples / "five-link/model.yaml");
  at(spec.axle(Axle::Rear).left, "UPRI_UppAft") += Vec3(-30, 5, 0);
  EXPECT_EQ(error_of([&] { write_chrono(from_model_spec(spec), temp("pure.json")); }),
            "rear axle: a five_link suspension whose UPRI_UppFor and UPRI_UppAft differ by [-30, 5, 0] mm cannot be "
            "Chrono's MultiLink: its \"Upper Arm.Location Upright\" is one point for both; export it with --format csv "
            "or adams");
  EXPECT_FALSE(fs::exists(temp("pure.json")));
}

// What a format cannot carry is refused by name (Chrono: a rocker) or said (a table: the bar's
// stiffness; Adams: the points without a name in its template; every format: the vehicle data,
// rates, bushings and tyre stiffness).
TEST(ExportCommand, NamesWhatTheFormatCannotCarry) {
  const std::string fsae = (kExamples / "fsae/model.yaml").string();
  std::string out;
  EXPECT_EQ(run("export " + fsae + " --format chrono -o " + temp("fsae.json").string(), out), 1);
  EXPECT_THAT(out, HasSubstr("front axle: a double_wishbone suspension with a push_rod and a u_bar: Chrono's "
                             "templates written are DoubleWishbone, MacPhersonStrut, MultiLink, SemiTrailingArm (no "
                             "rocker, no spring apart from its damper)"));
  EXPECT_FALSE(fs::exists(temp("fsae.json")));
  ASSERT_EQ(run("export " + fsae + " --format csv -o " + temp("fsae.csv").string(), out), 0) << out;
  // examples/fsae/model.yaml's vehicle block, the front's spring rate, five bushings, tyre.
  EXPECT_THAT(out, HasSubstr("not exported (no exchange format carries it): the vehicle data (mass 300 kg, "
                             "front_mass_fraction 0.47, cg_height 290 mm, brake_front_fraction 0.65, drive_front_fraction 0)"));
  EXPECT_THAT(out, HasSubstr("not exported (no exchange format carries it): front axle: spring_rate 35 N/mm, 5 bushings, "
                             "the tyre's stiffness"));
  EXPECT_THAT(out, HasSubstr("not exported (no place for it in csv): front axle: the anti-roll bar's stiffness, 2 N m/deg"));
  EXPECT_THAT(out, HasSubstr("not exported (no place for it in csv): rear axle: the anti-roll bar's stiffness, 1.5 N m/deg"));
  ASSERT_EQ(run("export " + fsae + " --format adams -o " + temp("fsae.sub").string(), out), 0) << out;
  EXPECT_THAT(out, HasSubstr("note: front axle: bara_lnkpnt, chas_barpnt, chas_rocax1, chas_rocax2, chas_sprpnt, "
                             "lowa_rodpnt, rock_barpnt, rock_rodpnt, rock_sprpnt have no hardpoint in Adams/Car's "
                             "double-wishbone template"));
  EXPECT_THAT(slurp_text(temp("fsae_front.sub")), HasSubstr("'rock_rodpnt'  'left/right'  0  -250  460\n"));
}

// Points that make no layout are refused with the nearest layout's missing and extra points:
// the GT3's front with a push rod's outer end too is a double A-arm with one point extra (a
// push-rod layout would miss five: the rocker axis, ROCK_RodPnt, ROCK_SprPnt, CHAS_SprPnt);
// without its coil-over's lower end, a double A-arm missing one.
TEST(Import, PointsThatMakeNoLayoutNameTheNearest) {
  const ModelSpec gt3 = read_model_spec(kExamples / "gt3/gt3.yaml");
  Exchange extra = from_model_spec(gt3);
  extra.axle(Axle::Front).layout.reset();
  Exchange missing = extra;
  extra.axle(Axle::Front).left["LOWA_RodPnt"] = Vec3(0, 500, 150);
  missing.axle(Axle::Front).left.erase("NSMA_AttPnt");
  EXPECT_THAT(error_of([&] { import(extra, wheels_of(gt3)); }),
              HasSubstr("test: front axle, left side: not points of it: LOWA_RodPnt (a double_wishbone suspension has "
                        "CHAS_AttPnt, CHAS_LowAft,"));
  EXPECT_THAT(error_of([&] { import(missing, wheels_of(gt3)); }),
              HasSubstr("test: front axle, left side: missing points NSMA_AttPnt (a double_wishbone suspension has "));
}

// A steering subsystem other than a RackPinion (Chrono's PitmanArm) is said, not taken
// silently: the axle steers by a rack whose c-factor the file does not give.
TEST(ChronoImport, APitmanArmIsSaid) {
  fs::create_directories(temp("chrono"));
  fs::copy_file(kData / "chrono/DoubleWishbone.json", temp("chrono/DoubleWishbone.json"),
                fs::copy_options::overwrite_existing);
  write("chrono/pitman.json", R"({"Name": "a Pitman arm", "Type": "Steering", "Template": "PitmanArm"})");
  const fs::path vehicle = write("pitman_vehicle.json",
                                 replaced(slurp_text(kData / "chrono/hardpoint_vehicle.json"), "chrono/hardpoint_rack.json",
                                          "chrono/pitman.json"));
  const Exchange ex = read_chrono(vehicle, std::nullopt);
  EXPECT_THAT(ex.notes, ::testing::Contains(HasSubstr(
                            "pitman.json: steering template \"PitmanArm\" has no counterpart: the front axle steers with a rack")));
  EXPECT_TRUE(ex.axle(Axle::Front).rack.value_or(false));
  EXPECT_FALSE(ex.axle(Axle::Front).c_factor);
}

}  // namespace
}  // namespace hardpoint::io
