#include "io/kc_table.hpp"

#include <cmath>
#include <fmt/format.h>

#include "io/atomic_file.hpp"

namespace hardpoint::io {

namespace {

// JSON has no infinity or NaN (a rigid corner's stiffness, a fixed axle's steering ratio).
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

void write_kc_csv(const KcResult& r, const std::filesystem::path& file) {
  std::string out =
      "event,input,value,corner,toe_deg,camber_deg,wheel_centre_x_mm,wheel_centre_y_mm,wheel_centre_z_mm,"
      "contact_patch_y_mm,pad_force_N\n";
  for (const KcCurve& c : r.curves)
    for (std::size_t i = 0; i < c.input.size(); ++i)
      for (Corner k : kCorners) {
        const auto& states = c.corner[std::size_t(k)];
        if (states.empty()) continue;
        const KcState& s = states[i];
        out += fmt::format("{},{},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", kc_event_name(c.event),
                           kc_event_input(c.event), c.input[i], corner_name(k), s.toe, s.camber, s.wheel_centre.x(),
                           s.wheel_centre.y(), s.wheel_centre.z(), s.contact.y(), s.pad_force);
      }
  write_file(file, out);
}

void write_kc_summary_csv(const KcResult& r, const std::filesystem::path& file) {
  std::string out = "gradient,unit,fl_or_front,fr_or_rear,rl,rr,definition\n";
  for (const KcGradient& g : r.summary)
    out += g.axle ? fmt::format("{},{},{:.6g},{:.6g},,,\"{}\"\n", g.name, g.unit, g.value[0], g.value[1], g.definition)
                  : fmt::format("{},{},{:.6g},{:.6g},{:.6g},{:.6g},\"{}\"\n", g.name, g.unit, g.value[0], g.value[1],
                                g.value[2], g.value[3], g.definition);
  write_file(file, out);
}

std::string kc_left_out(const Model& model) {
  for (Axle a : kAxles)
    if (const SolidAxleModel* s = model.solid_axle(a))
      return fmt::format("the {} axle, a {}, is not on the K&C rig yet: its wheels have no K&C values; `hardpoint "
                         "forces` gives its member forces and `hardpoint simulate` its kinematic rates",
                         axle_name(a), axle_layout_name(s->spec.links, s->spec.lateral));
  return {};
}

nlohmann::json kc_json(const Model& model, const KcResult& r) {
  nlohmann::json events = nlohmann::json::object(), summary = nlohmann::json::object();
  for (const KcCurve& c : r.curves) {
    nlohmann::json corners = nlohmann::json::object();
    for (Corner k : kCorners) {
      const auto& states = c.corner[std::size_t(k)];
      if (states.empty()) continue;
      nlohmann::json e{{"toe_deg", nlohmann::json::array()}, {"camber_deg", nlohmann::json::array()},
                       {"wheel_centre_mm", nlohmann::json::array()}, {"contact_patch_y_mm", nlohmann::json::array()},
                       {"pad_force_N", nlohmann::json::array()}};
      for (const KcState& s : states) {
        e["toe_deg"].push_back(s.toe);
        e["camber_deg"].push_back(s.camber);
        e["wheel_centre_mm"].push_back({s.wheel_centre.x(), s.wheel_centre.y(), s.wheel_centre.z()});
        e["contact_patch_y_mm"].push_back(s.contact.y());
        e["pad_force_N"].push_back(s.pad_force);
      }
      corners[std::string(corner_name(k))] = e;
    }
    events[std::string(kc_event_name(c.event))] = {{"input", kc_event_input(c.event)}, {"values", c.input}, {"corners", corners}};
  }
  for (const KcGradient& g : r.summary) {
    nlohmann::json values = nlohmann::json::object();
    if (g.axle) {
      for (Axle a : kAxles)
        if (model.has(a)) values[std::string(axle_name(a))] = number(g.value[std::size_t(a)]);
    } else {
      for (Corner k : kCorners)
        if (model.has(axle_of(k))) values[std::string(corner_name(k))] = number(g.value[std::size_t(k)]);
    }
    summary[std::string(g.name)] = {{"unit", g.unit}, {"definition", g.definition}, {"values", values}};
  }
  nlohmann::json out{{"model", model.spec.name}, {"events", events}, {"summary", summary}};
  if (const std::string left_out = kc_left_out(model); !left_out.empty()) out["left_out"] = left_out;
  return out;
}

}  // namespace hardpoint::io
