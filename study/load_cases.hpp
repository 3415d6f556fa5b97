#pragma once
// The load cases of a sweep or of the member forces (docs/forces.md, "Load-case file" and
// "Named cases"): a load-case file, or a named steady-state case computed from the vehicle and
// the manoeuvre. For `hardpoint forces|simulate --case` and Python's `load=` alike.
#include <optional>
#include <string>
#include <vector>

#include "kinematics/forces.hpp"
#include "kinematics/model.hpp"
#include "tire/load_transfer.hpp"

namespace hardpoint::study {

struct LoadCaseRequest {
  std::string cases;          // a load-case file's path or a named case
  tire::Manoeuvre manoeuvre;  // aero and LLTD; the accelerations come from the named case
  std::optional<double> lateral_g, longitudinal_g, vertical_g;
  std::optional<double> lltd_front;  // default: the front share of the model's roll stiffness
  bool inboard_brakes = false;
};

// The cases of `r` on `model` (read from `model_file`, named in messages); InputError for a
// bad one.
std::vector<LoadCase> load_cases(const Model& model, const std::string& model_file, const LoadCaseRequest& r);
std::string named_load_cases();  // "cornering, braking, combined, bump"

// The LLTD as the front share of the model's static roll stiffness (docs/tire.md): InputError
// naming `file` without spring rates on both axles. Returns where it came from, for the output.
std::string lltd_from_model(const Model& model, const std::string& file, double& lltd);

}  // namespace hardpoint::study
