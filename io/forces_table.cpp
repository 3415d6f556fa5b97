#include "io/forces_table.hpp"

#include <fmt/format.h>

#include "io/atomic_file.hpp"

namespace hardpoint::io {

namespace {

nlohmann::json xyz(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

std::string_view sense(double tension) { return tension >= 0 ? "tension" : "compression"; }

}  // namespace

void write_forces_csv(const Model& model, const std::vector<CaseForces>& cases, const std::filesystem::path& file) {
  std::string out = "case,corner,kind,name,ends,value,unit,sense,x_N,y_N,z_N\n";
  for (const CaseForces& c : cases) {
    for (Corner k : kCorners) {
      if (!model.has(axle_of(k))) continue;
      const CornerForces& f = c.corner[std::size_t(k)];
      const std::string_view corner = corner_name(k);
      for (const MemberForce& m : f.members)
        out += fmt::format("{},{},member,{},{}-{},{:.6g},N,{},,,\n", c.load.name, corner, m.name, m.ends[0],
                           m.ends[1], m.force, sense(m.force));
      for (const PickupForce& p : f.pickups)
        out += fmt::format("{},{},pickup,{},,{:.6g},N,,{:.6g},{:.6g},{:.6g}\n", c.load.name, corner, p.name,
                           p.force.norm(), p.force.x(), p.force.y(), p.force.z());
      if (model.spec.axle(axle_of(k)).bar.type == BarSpec::Type::UBar)
        out += fmt::format("{},{},bar,torque,,{:.6g},N*m,,,,\n", c.load.name, corner, f.bar_torque);
      if (model.spec.axle(axle_of(k)).actuation.torsion_bar)
        out += fmt::format("{},{},torsion_bar,torque,,{:.6g},N*m,,,,\n", c.load.name, corner, f.torsion_bar_torque);
      if (model.spec.axle(axle_of(k)).third_spring.kind() == ThirdSpring::Rockers)
        out += fmt::format("{},{},third_spring,force,ROCK_3rdPnt-ROCK_3rdPnt,{:.6g},N,{},,,\n", c.load.name, corner,
                           f.third_spring, sense(f.third_spring));
    }
    // A solid axle's members and pickups under their place: a side's corner, or the axle.
    for (const std::optional<SolidAxleForces>& f : c.solid) {
      if (!f) continue;
      for (const AxleMemberForce& m : f->members)
        out += fmt::format("{},{},member,{},{}-{},{:.6g},N,{},,,\n", c.load.name, m.where, m.name, axle_point_name(m.a),
                           axle_point_name(m.b), m.force, sense(m.force));
      for (const AxlePickupForce& p : f->pickups)
        out += fmt::format("{},{},pickup,{},,{:.6g},N,,{:.6g},{:.6g},{:.6g}\n", c.load.name, p.where,
                           axle_point_name(p.point), p.force.norm(), p.force.x(), p.force.y(), p.force.z());
    }
  }
  write_file(file, out);
}

nlohmann::json forces_json(const Model& model, const MotionState& state, const std::vector<CaseForces>& cases) {
  nlohmann::json pose = nlohmann::json::object();
  for (Motion m : kMotions) pose[std::string(motion_column(m))] = state[m];
  nlohmann::json out{{"model", model.spec.name}, {"pose", pose}, {"cases", nlohmann::json::array()}};
  for (const CaseForces& c : cases) {
    nlohmann::json corners = nlohmann::json::object();
    for (Corner k : kCorners) {
      if (!model.has(axle_of(k))) continue;
      const CornerForces& f = c.corner[std::size_t(k)];
      const WheelLoad& w = c.load.wheel[std::size_t(k)];
      nlohmann::json members = nlohmann::json::array(), pickups = nlohmann::json::array();
      for (const MemberForce& m : f.members)
        members.push_back({{"name", m.name}, {"ends", {m.ends[0], m.ends[1]}}, {"force_N", m.force}, {"sense", sense(m.force)}});
      for (const PickupForce& p : f.pickups) pickups.push_back({{"point", p.name}, {"force_N", xyz(p.force)}});
      nlohmann::json corner{{"load", {{"contact_patch_force_N", xyz(w.force)}, {"contact_patch_moment_Nm", xyz(w.moment)},
                                      {"wheel_centre_force_N", xyz(w.centre_force)}}},
                            {"members", members},
                            {"pickups", pickups}};
      if (model.spec.axle(axle_of(k)).bar.type == BarSpec::Type::UBar) corner["bar_torque_Nm"] = f.bar_torque;
      if (model.spec.axle(axle_of(k)).actuation.torsion_bar) corner["torsion_bar_torque_Nm"] = f.torsion_bar_torque;
      if (model.spec.axle(axle_of(k)).third_spring.kind() == ThirdSpring::Rockers) corner["third_spring_N"] = f.third_spring;
      corners[std::string(corner_name(k))] = corner;
    }
    nlohmann::json item{{"name", c.load.name}, {"corners", corners}};
    for (Axle a : kAxles) {
      const std::optional<SolidAxleForces>& f = c.solid[std::size_t(a)];
      if (!f) continue;
      const SolidAxleModel& m = *model.solid_axle(a);
      nlohmann::json members = nlohmann::json::array(), pickups = nlohmann::json::array(), load = nlohmann::json::object();
      for (const AxleMemberForce& x : f->members)
        members.push_back({{"name", x.name}, {"where", x.where}, {"ends", {axle_point_name(x.a), axle_point_name(x.b)}},
                           {"force_N", x.force}, {"sense", sense(x.force)}});
      for (const AxlePickupForce& p : f->pickups)
        pickups.push_back({{"point", axle_point_name(p.point)}, {"where", p.where}, {"force_N", xyz(p.force)}});
      for (Side s : {Side::Left, Side::Right}) {
        const WheelLoad& w = c.load.wheel[std::size_t(corner_of(a, s))];
        load[std::string(corner_name(corner_of(a, s)))] = {{"contact_patch_force_N", xyz(w.force)},
                                                           {"contact_patch_moment_Nm", xyz(w.moment)},
                                                           {"wheel_centre_force_N", xyz(w.centre_force)}};
      }
      nlohmann::json axle{{"layout", axle_layout_name(m.spec.links, m.spec.lateral)}, {"load", load},
                          {"members", members}, {"pickups", pickups}};
      if (m.spec.lateral == LateralLocator::Watt) axle["watt_pivot_force_N"] = xyz(f->watt_pivot);
      item["solid_axles"][std::string(axle_name(a))] = axle;
    }
    out["cases"].push_back(item);
  }
  return out;
}

}  // namespace hardpoint::io
