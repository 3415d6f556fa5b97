#include "study/sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace hardpoint::study {

void SensitivityOptions::validate() const {
  if (!(step >= kMinStep && step <= kMaxStep))
    throw InputError(fmt::format("sensitivity step: expected {:g} to {:g} mm, got {:g}", kMinStep, kMaxStep, step));
}

std::string_view difference_name(Sensitivity::Difference d) {
  switch (d) {
    case Sensitivity::Difference::Central: return "central";
    case Sensitivity::Difference::Forward: return "forward";
    case Sensitivity::Difference::Backward: return "backward";
    case Sensitivity::Difference::None: return "none";
  }
  return "?";
}

namespace {

// The objectives of a design, or false when it is infeasible.
bool objectives_of(const StudyProblem& p, std::span<const StudyProblem::Gene> genome, StudyProblem::Workspace& ws,
                   std::vector<double>& f) {
  f.resize(p.objective_count());
  try {
    p.evaluate(genome, ws, f);
  } catch (const Infeasible&) {
    return false;
  }
  return std::all_of(f.begin(), f.end(), [](double x) { return std::isfinite(x); });
}

double mean(const std::vector<double>& f) { return std::accumulate(f.begin(), f.end(), 0.0) / double(f.size()); }

// Richardson extrapolation of a difference quotient taken at h and h/2: a central difference's
// error is c2 h^2 + c4 h^4 + ..., so (4 D(h/2) - D(h)) / 3 cancels the h^2 term; a one-sided
// one's is c1 h + c2 h^2 + ..., so 2 D(h/2) - D(h) cancels the h term.
double extrapolated(double at_h, double at_half, bool central) {
  return central ? (4 * at_half - at_h) / 3 : 2 * at_half - at_h;
}

}  // namespace

Sensitivity sensitivity(const StudyProblem& p, std::span<const StudyProblem::Gene> genome,
                        const SensitivityOptions& options) {
  options.validate();
  using D = Sensitivity::Difference;
  StudyProblem::Workspace ws = p.make_workspace();
  std::vector<double> centre, minus, plus, half_minus, half_plus;
  centre.resize(p.objective_count());
  p.evaluate(genome, ws, centre);  // an Infeasible design throws here, with its reason
  if (!std::all_of(centre.begin(), centre.end(), [](double x) { return std::isfinite(x); }))
    throw Infeasible("an objective of the design is not finite", {FailureReason::Kind::NonFinite});
  std::vector<StudyProblem::Gene> moved(genome.begin(), genome.end());
  Sensitivity out;
  out.step = options.step;
  const double h = options.step;
  for (std::size_t l = 0; l < moved.size(); ++l)
    for (std::size_t c = 0; c < 3; ++c) {
      Sensitivity::Row row;
      row.coordinate = fmt::format("{}_{}", p.loci()[l].key, "xyz"[c]);
      row.value = genome[l][c];
      const auto at = [&](double offset, std::vector<double>& f) {
        moved[l][c] = genome[l][c] + offset;
        const bool ok = objectives_of(p, moved, ws, f);
        moved[l][c] = genome[l][c];
        return ok;
      };
      const bool low = at(-h, minus) && at(-h / 2, half_minus);
      const bool high = at(h, plus) && at(h / 2, half_plus);
      row.difference = low && high ? D::Central : high ? D::Forward : low ? D::Backward : D::None;
      const bool central = row.difference == D::Central;
      // The quotient at step s from the values at -s (or 0) and +s (or 0).
      const auto quotient = [&](double a, double b, double s) { return (b - a) / (central ? 2 * s : s); };
      const auto derivative = [&](const auto& value) {  // value(f): f_i, or the mean of f
        if (row.difference == D::None) return std::numeric_limits<double>::quiet_NaN();
        const double a = value(low ? minus : centre), b = value(high ? plus : centre);
        const double a2 = value(low ? half_minus : centre), b2 = value(high ? half_plus : centre);
        return extrapolated(quotient(a, b, h), quotient(a2, b2, h / 2), central);
      };
      for (std::size_t i = 0; i < centre.size(); ++i)
        row.objectives.push_back(derivative([&](const std::vector<double>& f) { return f[i]; }));
      row.overall = derivative([&](const std::vector<double>& f) { return mean(f); });
      out.rows.push_back(std::move(row));
    }
  return out;
}

}  // namespace hardpoint::study
