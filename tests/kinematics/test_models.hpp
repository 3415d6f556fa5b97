#pragma once
// Models built in code for the closed-form tests, and the shipped GT3 example.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>

#include "io/model_file.hpp"
#include "kinematics/model.hpp"
#include "kinematics/sweep.hpp"

namespace hardpoint::test {

// A sweep's value at a row, by column name (a missing column fails the test).
inline double value(const SweepResult& r, std::size_t row, const std::string& col) {
  const auto c = r.layout.find(col);
  EXPECT_TRUE(c.has_value()) << col;
  return c ? r.at(row, *c) : 0.0;
}

// A corner's input at ground offset `offset` along `normal` and rack travel `rack` (mm), its tie
// rod's inner end moved as a sweep moves it (steer()); a toe link's does not move.
inline CornerInput at_rack(const CornerModel& m, const Vec3& normal, double offset, double rack) {
  CornerInput in{normal, offset};
  if (m.rack_per_steer_deg != 0) steer(m, rack / m.rack_per_steer_deg, in);
  return in;
}

inline Model gt3() { return io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml"); }
inline Model fsae() { return io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/fsae/model.yaml"); }
inline Model fsae_third_spring() {
  return io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/fsae/model-third-spring.yaml");
}
inline Model fsae_tbar() { return io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/fsae/model-tbar.yaml"); }

// The FSAE car with each rocker's spring a torsion bar on the rocker axis, rates k_t (N m/deg);
// the front's coil-over ends become its damper's (the rear keeps its own damper).
inline Model fsae_torsion_bars(double front, double rear) {
  ModelSpec s = fsae().spec;
  for (Axle a : kAxles) {
    AxleSpec& axle = s.axle(a);
    if (!axle.actuation.damper) {
      at(axle.left, "ROCK_DmpPnt") = at(axle.left, "ROCK_SprPnt");
      at(axle.left, "CHAS_DmpPnt") = at(axle.left, "CHAS_SprPnt");
      axle.actuation.damper = true;
    }
    axle.actuation.torsion_bar = true;
    axle.spring_rate.reset();
    axle.torsion_bar_rate = a == Axle::Front ? front : rear;
  }
  return build_model(s);
}

// A point's name as the sweep's layout of corner c's axle gives it.
inline std::string_view name(const SweepResult& r, Point p, Corner c) { return r.layout.axle[int(axle_of(c))].name(p); }

// A point's position column (with SweepOptions::positions) at a row.
inline Vec3 position(const SweepResult& r, std::size_t row, Point p, Corner c) {
  const std::string base = fmt::format("{}_{}_", name(r, p, c), corner_name(c));
  return {r.at(row, *r.layout.find(base + "x")), r.at(row, *r.layout.find(base + "y")),
          r.at(row, *r.layout.find(base + "z"))};
}

// A planar double wishbone: every pivot axis parallel to x, the upright's points at x = 0 but
// the tie-rod end 150 mm ahead of the lower ball joint, the tie rod parallel to and as long as
// the lower arm. The planar motion then satisfies every constraint, so front-view geometry
// done by hand predicts the solver. Both axles get the same corner, at x = 0 and x = -2500.
struct Planar {
  double lower_pivot_y = 200, lower_pivot_z = 150, lower_ball_y = 700, lower_ball_z = 150;
  double upper_pivot_y = 300, upper_pivot_z = 450, upper_ball_y = 650, upper_ball_z = 450;
  double half_track = 800, tire_diameter = 600;
  double c_factor = 60;

  ModelSpec spec() const {
    ModelSpec s;
    s.name = "planar double wishbone";
    s.vehicle = {1000, 0.5, 300, 0.6, 0.0};
    for (Axle a : kAxles) {
      const double x0 = a == Axle::Front ? 0 : -2500;
      Hardpoints& h = s.axle(a).left;
      at(h, "CHAS_LowFor") = {x0 + 100, lower_pivot_y, lower_pivot_z};
      at(h, "CHAS_LowAft") = {x0 - 100, lower_pivot_y, lower_pivot_z};
      at(h, "CHAS_UppFor") = {x0 + 100, upper_pivot_y, upper_pivot_z};
      at(h, "CHAS_UppAft") = {x0 - 100, upper_pivot_y, upper_pivot_z};
      at(h, "UPRI_LowPnt") = {x0, lower_ball_y, lower_ball_z};
      at(h, "UPRI_UppPnt") = {x0, upper_ball_y, upper_ball_z};
      at(h, "CHAS_TiePnt") = {x0 + 150, lower_pivot_y, lower_pivot_z};
      at(h, "UPRI_TiePnt") = {x0 + 150, lower_ball_y, lower_ball_z};
      at(h, "NSMA_AttPnt") = {x0, 680, 250};
      at(h, "CHAS_AttPnt") = {x0, 400, 600};
      s.axle(a).wheel_left = {half_track, x0, 0, 0, 0, 0, 400, tire_diameter, 250};
      s.axle(a).steering = a == Axle::Front ? SteeringSpec{SteeringSpec::Type::Rack, c_factor}
                                            : SteeringSpec{};
    }
    return s;
  }
};


// A planar MacPherson strut: the lower arm's pivot axis parallel to x, every upright point at
// x = 0 but the tie-rod end, 150 mm ahead of the lower ball joint, the tie rod parallel to and
// as long as the lower arm. The strut axis runs from UPRI_StrPnt through the top mount. Both
// axles get the same corner, at x = 0 and x = -2500.
struct PlanarStrut {
  double lower_pivot_y = 250, lower_pivot_z = 150, lower_ball_y = 720, lower_ball_z = 130;
  double strut_y = 640, strut_z = 350, top_y = 600, top_z = 700;
  double half_track = 800, tire_diameter = 600;

  ModelSpec spec() const {
    ModelSpec s;
    s.name = "planar MacPherson";
    s.vehicle = {1000, 0.5, 300, 0.6, 0.0};
    for (Axle a : kAxles) {
      const double x0 = a == Axle::Front ? 0 : -2500;
      AxleSpec& axle = s.axle(a);
      axle.type = SuspensionType::MacPherson;
      Hardpoints& h = axle.left;
      at(h, "CHAS_LowFor") = {x0 + 100, lower_pivot_y, lower_pivot_z};
      at(h, "CHAS_LowAft") = {x0 - 100, lower_pivot_y, lower_pivot_z};
      at(h, "UPRI_LowPnt") = {x0, lower_ball_y, lower_ball_z};
      at(h, "CHAS_TiePnt") = {x0 + 150, lower_pivot_y, lower_pivot_z};
      at(h, "UPRI_TiePnt") = {x0 + 150, lower_ball_y, lower_ball_z};
      at(h, "UPRI_StrPnt") = {x0, strut_y, strut_z};
      at(h, "CHAS_StrPnt") = {x0, top_y, top_z};
      axle.wheel_left = {half_track, x0, 0, 0, 0, 0, 400, tire_diameter, 250};
    }
    return s;
  }
};

}  // namespace hardpoint::test
