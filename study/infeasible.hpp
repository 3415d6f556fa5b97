#pragma once
// Infeasible evaluations by reason (docs/study.md "Infeasible designs"): how many designs of
// each generation failed, and why (which evaluation, corner and solver status).
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "study/study.hpp"

namespace hardpoint::study {

using FailureCounts = std::map<FailureReason, std::size_t>;

// "model", "sweep", "non_finite", "instant_axis"; "not_converged", "singular", "branch_jump" (file fields).
std::string_view kind_name(FailureReason::Kind k);
std::string_view status_name(SolveStatus s);

// Wraps the evaluator of a run and appends one FailureCounts per batch (per generation) to
// `log`. The reason of each infeasible design is found by evaluating it once more on the
// calling thread: a result depends only on its genome, so it fails again, and for the same
// reason. That costs one evaluation per infeasible design, and works whatever the evaluator
// (threads or MPI ranks) and however the batch was split.
class FailureCounter final : public genetic::Evaluator<StudyProblem> {
 public:
  FailureCounter(const StudyProblem& problem, genetic::Evaluator<StudyProblem>& inner,
                 std::vector<FailureCounts>& log)
      : problem_(problem), inner_(inner), log_(log), workspace_(problem.make_workspace()) {}

  void evaluate(const genetic::Batch<3>& batch) override {
    inner_.evaluate(batch);
    FailureCounts& counts = log_.emplace_back();
    for (std::size_t i = 0; i < batch.size(); ++i)
      if (!batch.feasible[i])  // (nullopt would mean a non-deterministic problem: counted as non-finite)
        ++counts[problem_.failure(batch.genome(i), workspace_).value_or(FailureReason{FailureReason::Kind::NonFinite})];
  }

 private:
  const StudyProblem& problem_;
  genetic::Evaluator<StudyProblem>& inner_;
  std::vector<FailureCounts>& log_;
  StudyProblem::Workspace workspace_;
};

}  // namespace hardpoint::study
