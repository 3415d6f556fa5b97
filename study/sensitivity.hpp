#pragma once
// Sensitivities of a design (docs/study.md "Sensitivities"): the derivative of every
// objective's fitness, and of the overall fitness, with respect to every design coordinate,
// by central finite differences extrapolated (Richardson): which points matter, which are
// free for packaging.
#include <span>
#include <string>
#include <vector>

#include "study/study.hpp"

namespace hardpoint::study {

struct SensitivityOptions {
  // mm: each coordinate is moved by -step, -step/2, +step/2 and +step in turn, and the
  // differences extrapolated (Richardson) to an error of order step^4. At least 1e-4 mm: below,
  // the solver's tolerance (1e-7 mm in studies) would be a visible part of the difference; at
  // most 10 mm, past which the geometry is no longer local.
  static constexpr double kMinStep = 1e-4, kMaxStep = 10;
  double step = 0.01;
  void validate() const;  // throws InputError naming the bad field
};

struct Sensitivity {
  enum class Difference { Central, Forward, Backward, None };  // None: infeasible on both sides
  struct Row {
    std::string coordinate;     // <POINT>_<axle>[_left|_right]_x|y|z, as in population.csv
    double value = 0;           // mm, at the design
    Difference difference = Difference::Central;
    double overall = 0;               // d(overall fitness)/d(coordinate), per mm
    std::vector<double> objectives;   // d f_i / d(coordinate), per mm, in the study's order
  };
  double step = 0;
  std::vector<Row> rows;  // every coordinate of every design variable
};

std::string_view difference_name(Sensitivity::Difference d);

// A coordinate whose moved design is infeasible on one side gets the one-sided difference of
// the other, on both sides NaN (Difference::None). Throws Infeasible when the design itself is.
Sensitivity sensitivity(const StudyProblem& problem, std::span<const StudyProblem::Gene> genome,
                        const SensitivityOptions& options = {});

}  // namespace hardpoint::study
