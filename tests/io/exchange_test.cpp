// Import and export of hardpoints (Chrono JSON, Adams/Car .sub, CSV): the Chrono file's
// numbers converted by hand, round trips per format, unknown names listed, wrong units and
// axes caught.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <sys/wait.h>

#include "io/adams_file.hpp"
#include "io/chrono_file.hpp"
#include "io/model_file.hpp"
#include "io/point_table.hpp"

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
        EXPECT_LT((at(pa, t.point) - at(pb, t.point)).norm(), tol)
            << axle_name(ax) << " " << int(s) << " " << point_name(t.point);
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
  expect(at(f, Point::CHAS_UppFor), {160 + 40, 539, 243 + 336});    // UCA Location Chassis Front
  expect(at(f, Point::CHAS_UppAft), {-339 + 40, 587, 249 + 336});   // UCA Location Chassis Back
  expect(at(f, Point::UPRI_UppPnt), {-88 + 40, 808, 243 + 336});    // UCA Location Upright
  expect(at(f, Point::CHAS_LowFor), {199 + 40, 479, -206 + 336});   // LCA Location Chassis Front
  expect(at(f, Point::UPRI_LowPnt), {-40 + 40, 898, -265 + 336});   // LCA Location Upright
  expect(at(f, Point::CHAS_TiePnt), {-279 + 40, 479, -26 + 336});   // Tierod Location Chassis
  expect(at(f, Point::UPRI_TiePnt), {-220 + 40, 898, -26 + 336});   // Tierod Location Upright
  expect(at(f, Point::CHAS_AttPnt), {-64 + 40, 659, 94 + 336});     // Spring Location Chassis
  expect(at(f, Point::NSMA_AttPnt), {-40 + 40, 718, -206 + 336});   // Spring Location Arm
  expect(at(r, Point::CHAS_UppFor), {160 + 40 - 2500, 539, 243 + 336});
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
  EXPECT_EQ(ex.axle(Axle::Rear).type, SuspensionType::FiveLink);
  EXPECT_THAT(ex.notes, ::testing::Contains(HasSubstr("MultiLink as a five_link")));
  EXPECT_THAT(ex.unknown, ::testing::Contains(HasSubstr("MultiLink.json: Shock.Location Link")));
  const ModelSpec m = import(ex, tyre(620));
  EXPECT_EQ(m.axle(Axle::Rear).type, SuspensionType::FiveLink);
  const Hardpoints& r = m.axle(Axle::Rear).left;
  auto expect = [](const Vec3& got, Vec3 want) { EXPECT_LT((got - want).norm(), 1e-9) << got.transpose(); };
  expect(at(r, Point::CHAS_UppFor), {60 - 2460, 547, 82 + 310});     // Upper Arm Location Chassis Front
  expect(at(r, Point::CHAS_UppAft), {-157 - 2460, 508, 62 + 310});   // Upper Arm Location Chassis Back
  expect(at(r, Point::UPRI_UppFor), {56 - 2460, 864, 151 + 310});    // Upper Arm Location Upright
  expect(at(r, Point::UPRI_UppAft), {56 - 2460, 864, 151 + 310});
  expect(at(r, Point::CHAS_LowFor), {723 - 2460, 599, -72 + 310});   // Trailing Link Location Chassis
  expect(at(r, Point::UPRI_LowFor), {0 - 2460, 864, -156 + 310});    // Trailing Link Location Upright
  expect(at(r, Point::CHAS_LowAft), {36 - 2460, 338, -133 + 310});   // Lateral Location Chassis
  expect(at(r, Point::UPRI_LowAft), {29 - 2460, 842, -93 + 310});    // Lateral Location Upright
  expect(at(r, Point::CHAS_TiePnt), {-257 - 2460, 320, -116 + 310}); // Tierod Location Chassis
  expect(at(r, Point::UPRI_TiePnt), {-144 - 2460, 862, -56 + 310});  // Tierod Location Upright
  expect(at(r, Point::CHAS_AttPnt), {181 - 2460, 641, 110 + 310});   // Spring Location Chassis
  expect(at(r, Point::NSMA_AttPnt), {181 - 2460, 669, -164 + 310});  // Spring Location Link
  EXPECT_NEAR(m.axle(Axle::Rear).wheel_left.half_track, 950, 1e-9);
  EXPECT_NEAR(m.axle(Axle::Rear).wheel_left.longitudinal_offset, -2460, 1e-9);
  EXPECT_EQ(m.axle(Axle::Rear).steering.type, SteeringSpec::Type::Fixed);
  // The shipped example is this import (its numbers rounded to 6 decimals).
  expect_same(m, read_model_spec(fs::path(HARDPOINT_SOURCE_DIR) / "examples/five-link/model.yaml"), 1e-6);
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
  const auto files = write_adams(from_model_spec(a), temp("car.sub"));
  ASSERT_EQ(files.size(), 2u);
  ImportOptions opt;
  opt.base = a;  // tyre sizes and the c-factor: not in a subsystem file (the points are)
  expect_same(a, import(read_adams({files[0], files[1]}), opt));
}

TEST(RoundTrip, CsvWithAnAsymmetricAxle) {
  ModelSpec a = chrono_car();
  Hardpoints right = mirror(a.axle(Axle::Rear).left);
  at(right, Point::CHAS_TiePnt) += Vec3(3, -2, 1);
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

}  // namespace
}  // namespace hardpoint::io
