#include "tire/load_transfer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace hardpoint::tire {
namespace {

void require(bool ok, const char* field, const char* expected, double value) {
  if (!ok) throw std::invalid_argument(fmt::format("{} must be {}, got {}", field, expected, value));
}

}  // namespace

Loads steady_state_loads(const Vehicle& v, const Manoeuvre& m) {
  require(v.mass > 0, "vehicle mass", "positive", v.mass);
  require(v.front_mass_fraction >= 0 && v.front_mass_fraction <= 1, "front mass fraction", "within 0..1",
          v.front_mass_fraction);
  require(v.cg_height >= 0 && std::isfinite(v.cg_height), "CG height", "zero or more", v.cg_height);
  require(v.track_front > 0 && std::isfinite(v.track_front), "front track", "positive", v.track_front);
  require(v.track_rear > 0 && std::isfinite(v.track_rear), "rear track", "positive", v.track_rear);
  require(m.longitudinal_g == 0 || (v.wheelbase > 0 && std::isfinite(v.wheelbase)), "wheelbase", "positive",
          v.wheelbase);
  require(m.speed >= 0 && std::isfinite(m.speed), "speed", "zero or more", m.speed);
  require(std::isfinite(m.lateral_g), "lateral acceleration", "finite", m.lateral_g);
  require(std::isfinite(m.longitudinal_g), "longitudinal acceleration", "finite", m.longitudinal_g);
  require(m.cla >= 0 && std::isfinite(m.cla), "ClA", "zero or more", m.cla);
  require(m.downforce_front >= 0 && m.downforce_front <= 1, "downforce front share", "within 0..1",
          m.downforce_front);
  require(m.air_density >= 0 && std::isfinite(m.air_density), "air density", "zero or more", m.air_density);
  require(m.lltd_front >= 0 && m.lltd_front <= 1, "LLTD front share", "within 0..1", m.lltd_front);
  require(m.g > 0 && std::isfinite(m.g), "g", "positive", m.g);
  require(m.vertical_g > 0 && std::isfinite(m.vertical_g), "vertical acceleration", "positive", m.vertical_g);

  Loads out;
  const double speed = m.speed / 3.6;  // m/s
  const double weight = v.mass * m.g;
  const double h = v.cg_height / 1000, mean_track = (v.track_front + v.track_rear) / 2000;  // m
  out.downforce = m.cla * m.air_density * speed * speed / 2;
  out.front_axle = v.front_mass_fraction * weight * m.vertical_g + m.downforce_front * out.downforce;
  out.rear_axle = (1 - v.front_mass_fraction) * weight * m.vertical_g + (1 - m.downforce_front) * out.downforce;
  if (m.longitudinal_g != 0) out.longitudinal_transfer = weight * m.longitudinal_g * h / (v.wheelbase / 1000);
  out.lateral_transfer = weight * m.lateral_g * h / mean_track;
  out.front_transfer = out.lateral_transfer * m.lltd_front;
  out.rear_transfer = out.lateral_transfer * (1 - m.lltd_front);

  const double front = (out.front_axle - out.longitudinal_transfer) / 2;
  const double rear = (out.rear_axle + out.longitudinal_transfer) / 2;
  out.tire = {front - out.front_transfer, front + out.front_transfer, rear - out.rear_transfer,
              rear + out.rear_transfer};
  constexpr const char* names[] = {"fl", "fr", "rl", "rr"};
  for (int i = 0; i < 4; ++i)
    if (out.tire[i] < 0)
      throw std::domain_error(
          fmt::format("the {} tire load comes out negative ({:.1f} N): that wheel would lift, and the "
                      "steady-state estimate no longer applies",
                      names[i], out.tire[i]));
  return out;
}

TireForces steady_state_forces(const Vehicle& v, const Manoeuvre& m, const Loads& loads, double front_share) {
  require(front_share >= 0 && front_share <= 1, "front share of the longitudinal force", "within 0..1", front_share);
  TireForces out;
  out.fz = loads.tire;
  const double total = loads.tire[0] + loads.tire[1] + loads.tire[2] + loads.tire[3];
  const double lateral = v.mass * m.lateral_g * m.g, longitudinal = v.mass * m.longitudinal_g * m.g;
  for (int axle = 0; axle < 2; ++axle) {
    const double share = axle == 0 ? front_share : 1 - front_share;
    const double on_axle = loads.tire[2 * axle] + loads.tire[2 * axle + 1];
    for (int i = 2 * axle; i < 2 * axle + 2; ++i) {
      out.fy[i] = lateral * loads.tire[i] / total;
      out.fx[i] = on_axle > 0 ? longitudinal * share * loads.tire[i] / on_axle : 0;
    }
  }
  return out;
}

}  // namespace hardpoint::tire
