#include "study/infeasible.hpp"

namespace hardpoint::study {

std::string_view kind_name(FailureReason::Kind k) {
  switch (k) {
    case FailureReason::Kind::Model: return "model";
    case FailureReason::Kind::Sweep: return "sweep";
    case FailureReason::Kind::NonFinite: return "non_finite";
    case FailureReason::Kind::InstantAxis: return "instant_axis";
  }
  return "?";
}

std::string_view status_name(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::NotConverged: return "not_converged";
    case SolveStatus::Singular: return "singular";
    case SolveStatus::BranchJump: return "branch_jump";
    case SolveStatus::Unreachable: return "unreachable";
  }
  return "?";
}

}  // namespace hardpoint::study
