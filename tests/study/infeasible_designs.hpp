#pragma once
// A study and an initial population made by hand, in which known designs fail for known
// reasons at known steps (tests/study/infeasible_test.cpp, tests/mpi/failure_codes_test.cpp).
#include <stdexcept>
#include <vector>

#include "../kinematics/test_models.hpp"
#include "study/infeasible.hpp"

namespace hardpoint::test {

// The planar double wishbone with four design variables: the front-left upright's lower and
// upper ball joints and tie-rod end (one-sided) and the front tie-rod inner point (symmetric),
// in boxes wide enough to hold the hand-made designs; evaluations "small" (heave +-1 mm) and
// "heave" (-40 to +40 mm by 10: its step 7 is +30 mm).
inline study::Study infeasible_study() {
  using study::DesignVariable;
  study::Study s;
  s.name = "planar";
  s.baseline = Planar{}.spec();
  const auto box = [](genetic::Gene<3> lo, genetic::Gene<3> hi) { return genetic::Region<3>::box(lo, hi); };
  s.design = {DesignVariable{"UPRI_UppPnt", Axle::Front, false, Side::Left, box({-50, 250, 400}, {50, 700, 500})},
              DesignVariable{"CHAS_TiePnt", Axle::Front, true, Side::Left, box({100, -10, 100}, {200, 250, 200})},
              DesignVariable{"UPRI_LowPnt", Axle::Front, false, Side::Left, box({-50, 200, 100}, {50, 750, 200})},
              DesignVariable{"UPRI_TiePnt", Axle::Front, false, Side::Left, box({100, 200, 100}, {200, 750, 200})}};
  s.evaluations = {{"small", SweepSpec{Motion::Heave, -1, 1, 1, {}, {}, {}}, {}, {}},
                   {"heave", SweepSpec{Motion::Heave, -40, 40, 10, {}, {}, {}}, {}, {}}};
  study::Objective o;
  o.name = "toe";
  o.evaluation = 1;
  o.channel = "toe_fl";
  s.objectives = {o};
  return s;
}

// Short parallel arms: the front-left upright's lower ball joint, upper ball joint and tie-rod
// end each moved to 25 mm outboard of its chassis end, at the same height (Planar: lower arm and
// tie rod from y = 200, z = 150; upper arm from y = 300, z = 450). The three links are then
// parallel and 25 mm long, so the upright (and the wheel on it) translates on a circle of radius
// 25 mm without turning: the contact patch follows the body's ground by moving 25 sin(theta)
// mm down, which heave +-10 and +-20 mm (sin = 0.4, 0.8) can do and +-30 mm cannot. The sweep
// walks up first from the static step, so the design fails at heave +30 mm, evaluation "heave"
// step 7, front-left corner (the right corner keeps the baseline's points).
inline std::vector<genetic::Gene<3>> short_arms(std::vector<genetic::Gene<3>> genome) {
  genome[0] = {0, 325, 450};
  genome[2] = {0, 225, 150};
  genome[3] = {150, 225, 150};
  return genome;
}
inline constexpr std::size_t short_arms_step = 7;

// Two designs assemble, one has no model, three fail at heave +30 mm.
inline std::vector<std::vector<genetic::Gene<3>>> infeasible_designs(const study::StudyProblem& p) {
  const auto base = p.baseline_genome();  // (0, 650, 450), (150, 200, 150), (0, 700, 150), (150, 700, 150)
  // The tie-rod inner point on the centre plane: left and right coincide, no rack axis.
  auto no_rack = base;
  no_rack[1] = {150, 0, 150};
  return {base, short_arms(base), no_rack, short_arms(base), base, short_arms(base)};
}

// The initial population `designs` (the GA evaluates nothing else) counted by a FailureCounter
// around `inner`; `evaluated_again` is the counter's.
inline study::FailureCounts counted(const study::StudyProblem& p, genetic::Evaluator<study::StudyProblem>& inner,
                                    const std::vector<std::vector<genetic::Gene<3>>>& designs,
                                    std::size_t& evaluated_again) {
  genetic::Options o;
  o.population_size = designs.size();
  o.max_evaluations = designs.size();
  std::vector<study::FailureCounts> log;
  study::FailureCounter counter(p, inner, log);
  genetic::Start<3> start;
  start.initial_genomes = designs;
  genetic::optimize(p, o, {}, start, &counter);
  evaluated_again = counter.evaluated_again();
  if (log.size() != 1) throw std::logic_error("counted: the initial population was not one batch");
  return log[0];
}

}  // namespace hardpoint::test
