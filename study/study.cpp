#include "study/study.hpp"

#include "tire/peaks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <map>

namespace hardpoint::study {

std::string DesignVariable::key() const {
  return fmt::format("{}_{}{}", name, axle_name(axle),
                     symmetric ? "" : side == Side::Left ? "_left" : "_right");
}

double interpolate(const std::vector<std::pair<double, double>>& table, double x) {
  const double eps = 1e-9 * (1 + std::abs(x));
  if (table.empty() || x < table.front().first - eps || x > table.back().first + eps)
    throw std::out_of_range(fmt::format("{} is outside the table", x));
  if (table.size() == 1) return table.front().second;
  auto hi = std::upper_bound(table.begin(), table.end(), x,
                             [](double v, const auto& p) { return v < p.first; });
  if (hi == table.end()) --hi;
  if (hi == table.begin()) ++hi;
  const auto lo = hi - 1;
  const double t = (x - lo->first) / (hi->first - lo->first);
  return lo->second + t * (hi->second - lo->second);
}

namespace {

Vec3 to_vec(const genetic::Gene<3>& g) { return {g[0], g[1], g[2]}; }
genetic::Gene<3> to_gene(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// The study's baseline carries an explicit right side on any axle with a one-sided variable
// (see StudyProblem()), so each variable writes exactly the points it owns.
void apply(const DesignVariable& v, const genetic::Gene<3>& gene, ModelSpec& spec) {
  AxleSpec& axle = spec.axle(v.axle);
  const Vec3 p = to_vec(gene);
  if (v.symmetric || v.side == Side::Left) at(axle.left, v.name) = p;
  if (axle.right && (v.symmetric || v.side == Side::Right)) at(*axle.right, v.name) = v.symmetric ? mirror(p) : p;
}

Vec3 point_of(const DesignVariable& v, const ModelSpec& spec) {
  return at(spec.axle(v.axle).hardpoints(v.symmetric ? Side::Left : v.side), v.name);
}

}  // namespace

void EvaluationOptions::validate() const {
  if (!(solver_tolerance > 0 && solver_tolerance <= max_solver_tolerance))
    throw std::invalid_argument(
        fmt::format("solver_tolerance must be positive and at most {} mm, got {}", max_solver_tolerance, solver_tolerance));
}

namespace {

// The value of a tire target (thesis 5.7), with a warning when the camber optimum lies at the
// limit of what the tire file's fit covers.
double tire_target(const TireTarget& t, std::vector<std::string>& warnings) {
  warnings.insert(warnings.end(), t.tire.notes.begin(), t.tire.notes.end());
  if (t.of == TireTarget::Of::Ackerman)
    return tire::ackerman_target(t.tire, {t.inside_load, 0}, {t.outside_load, 0});
  const tire::BestCamber best = tire::best_camber(t.tire, tire::Wheel::Outside, t.load);
  if (best.at_limit)
    warnings.push_back(fmt::format("{}: the best camber ({:.2f} deg) lies at the limit of the tire file's inclination "
                                   "range; the tire asks for more than the fit covers",
                                   t.where, best.camber_deg));
  return best.camber_deg;
}

}  // namespace

StudyProblem::StudyProblem(Study study) : study_(std::move(study)) {
  const Study& s = study_;
  warnings_ = s.warnings;
  for (Objective& o : study_.objectives)
    if (o.target.kind == Target::Kind::Tire) o.target.value = tire_target(*o.target.tire, warnings_);
  try {
    s.evaluation.validate();
  } catch (const std::invalid_argument& e) {
    throw StudyError(e.what());
  }
  if (s.design.empty()) throw StudyError("design: no design variables");
  if (s.objectives.empty()) throw StudyError("objectives: none given (every objective is a constraint)");
  if (s.evaluations.size() > max_evaluations)
    throw StudyError(fmt::format("evaluations: {} given, at most {} (an infeasible design's reason code has 8 bits "
                                 "for its evaluation)",
                                 s.evaluations.size(), max_evaluations));
  std::map<std::pair<std::string, Axle>, int> sides;  // bit 1: left varied, bit 2: right varied
  for (const DesignVariable& v : s.design) {
    if (!s.baseline.has(v.axle))
      throw StudyError(fmt::format("design: {} on the {} axle, which the model does not have", v.name,
                                   axle_name(v.axle)));
    const AxleLayout layout = s.baseline.axle(v.axle).layout();
    if (!layout.find(v.name))
      throw StudyError(fmt::format("design: {} is not a point of the {} axle's {} (it has: {})", v.name,
                                   axle_name(v.axle), layout.what(), layout.point_names()));
    int& used = sides[{v.name, v.axle}];
    const int mine = v.symmetric ? 3 : v.side == Side::Left ? 1 : 2;
    if (used & mine)
      throw StudyError(fmt::format("design: {} on the {} axle is varied twice", v.name,
                                   axle_name(v.axle)));
    used |= mine;
    if (!v.symmetric && !study_.baseline.axle(v.axle).right)
      study_.baseline.axle(v.axle).right = mirror(study_.baseline.axle(v.axle).left);
    loci_.push_back({v.key(), v.region});
    const Vec3 p = point_of(v, s.baseline);
    if ((to_vec(v.region.nearest(to_gene(p))) - p).norm() > 1e-9)
      warnings_.push_back(fmt::format(
          "{}: design {}: the region does not contain the baseline point ({:.3f}, {:.3f}, {:.3f})",
          s.name, v.key(), p.x(), p.y(), p.z()));
  }

  Model baseline;
  try {
    baseline = build_model(s.baseline);
  } catch (const ModelError& e) {
    throw StudyError(fmt::format("baseline model: {}", e.what()));
  }
  if (s.packaging && s.baseline.packaging.present) {
    packaging_.emplace(baseline);
    if (!packaging_->empty()) packaging_names_.push_back("packaging_rim");
    if (!packaging_->empty() && packaging_->checks_links()) packaging_names_.push_back("packaging_links");
  }
  for (const Evaluation& e : s.evaluations) {
    SweepOptions opt;
    opt.solver.tolerance = s.evaluation.solver_tolerance;
    opt.load = e.load;
    sweep_options_.push_back(opt);
    grid_.push_back(e.sweep.values());
    kc_.push_back(e.kc ? std::optional(e.kc->summary_only()) : std::nullopt);
    kc_layout_.push_back(e.kc ? ChannelLayout::make_kc(baseline) : ChannelLayout{});
  }
  Workspace ws = make_workspace();
  for (std::size_t e = 0; e < s.evaluations.size(); ++e) {
    if (kc_[e]) {
      try {
        run_kc(baseline, e, ws.results[e]);
      } catch (const Infeasible& x) {
        throw StudyError(fmt::format("evaluation {}: the baseline design cannot be run on the K&C rig: {}",
                                     s.evaluations[e].name, x.what()));
      }
      continue;
    }
    run_sweep(baseline, s.evaluations[e].sweep, sweep_options_[e], ws.results[e]);
    if (!ws.results[e].complete())
      throw StudyError(fmt::format("evaluation {}: the baseline design cannot be swept: {}",
                                   s.evaluations[e].name, ws.results[e].failures[0].message()));
  }

  // The column of a channel in evaluation e's sweep; `what` names the objective or constraint.
  const auto column_of = [&](std::size_t e, const std::string& name, const std::string& what) {
    const SweepResult& r = ws.results[e];
    const auto c = r.layout.find(name);
    if (!c || *c == 0)
      throw StudyError(fmt::format("{}: unknown channel '{}' in evaluation {} (valid: {})", what, name,
                                   s.evaluations[e].name,
                                   fmt::join(r.layout.columns.begin() + 1, r.layout.columns.end(), ", ")));
    return *c;
  };
  for (std::size_t t = 0; t < s.objectives.size() + s.bounded.size(); ++t) {
    const Objective& o = term(t);
    const Evaluation& e = s.evaluations.at(o.evaluation);
    const SweepResult& r = ws.results[o.evaluation];
    auto column = [&](const std::string& name) { return column_of(o.evaluation, name, "objective " + o.name); };
    column_.push_back(column(o.channel));
    target_column_.push_back(o.target.kind == Target::Kind::Channel ? column(o.target.channel) : 0);
    if (!(o.scaling >= 0)) throw StudyError(fmt::format("objective {}: scaling must be >= 0", o.name));

    const std::vector<double>& grid = grid_[o.evaluation];
    auto covered = [&](const std::vector<std::pair<double, double>>& table, std::string_view what) {
      if (table.empty() || !std::is_sorted(table.begin(), table.end()))
        throw StudyError(fmt::format("objective {}: the {} table must be non-empty and sorted by input", o.name, what));
      if (table.front().first > grid.front() + 1e-9 || table.back().first < grid.back() - 1e-9)
        throw StudyError(fmt::format(
            "objective {}: the {} table covers {} to {} but evaluation {} runs from {} to {}",
            o.name, what, table.front().first, table.back().first, e.name, grid.front(), grid.back()));
    };
    std::vector<double> target(grid.size()), weight(grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) {
      switch (o.target.kind) {
        case Target::Kind::Table:
          if (i == 0) covered(o.target.table, "target");
          target[i] = interpolate(o.target.table, grid[i]);
          break;
        case Target::Kind::Baseline: target[i] = r.at(i, column_.back()) + o.target.value; break;
        case Target::Kind::BaselineStatic:
          target[i] = r.at(e.sweep.static_step(), column_.back()) + o.target.value;
          break;
        default: target[i] = o.target.value;
      }
      switch (o.weight.kind) {
        case Weight::Kind::Table:
          if (i == 0) covered(o.weight.table, "weight");
          weight[i] = interpolate(o.weight.table, grid[i]);
          break;
        case Weight::Kind::Falloff:
          if (!(o.weight.value > 0))
            throw StudyError(fmt::format("objective {}: falloff width must be positive", o.name));
          weight[i] = std::exp(-0.5 * std::pow(grid[i] / o.weight.value, 2));
          break;
        default: weight[i] = o.weight.value;
      }
    }
    fixed_target_.push_back(std::move(target));
    weight_.push_back(std::move(weight));
  }
  for (std::size_t k = 0; k < s.constraints.size(); ++k) {
    const Constraint& c = s.constraints[k];
    (c.hard ? hard_ : soft_).push_back(k);
    constraint_column_.push_back(0);
    constraint_step_.push_back(0);
    if (c.objective) continue;
    const SweepSpec& sweep = s.evaluations.at(c.evaluation).sweep;
    const std::string what = "constraint " + c.name;
    constraint_column_.back() = column_of(c.evaluation, c.channel, what);
    if (c.at == Constraint::At::static_position) constraint_step_.back() = sweep.static_step();
    if (c.at == Constraint::At::input) {
      const double i = std::round((c.input - sweep.from) / sweep.step);
      if (!(i >= 0 && i < double(sweep.count()) && std::abs(sweep.value(std::size_t(i)) - c.input) <= 1e-9 * (1 + std::abs(c.input))))
        throw StudyError(fmt::format("{}: at {} is not a step of evaluation {} ({} to {} by {})", what, c.input,
                                     s.evaluations[c.evaluation].name, sweep.from, sweep.to, sweep.step));
      constraint_step_.back() = std::size_t(i);
    }
    if (c.statistic == Constraint::Statistic::slope && sweep.count() < 2)
      throw StudyError(fmt::format("{}: a slope needs at least two steps; evaluation {} has one", what,
                                   s.evaluations[c.evaluation].name));
  }

  // From here on the sweeps compute only the columns the objectives read (corners nothing reads
  // are not solved): the baseline is swept once more so the column indices are the narrow ones.
  for (std::size_t e = 0; e < s.evaluations.size(); ++e) {
    std::vector<std::string>& read = sweep_options_[e].columns;
    const auto add = [&](const std::string& c) {
      if (!c.empty() && std::find(read.begin(), read.end(), c) == read.end()) read.push_back(c);
    };
    for (std::size_t t = 0; t < column_.size(); ++t)
      if (term(t).evaluation == e)
        for (const std::string& c : {term(t).channel, term(t).target.kind == Target::Kind::Channel ? term(t).target.channel : ""})
          add(c);
    for (const Constraint& c : s.constraints)
      if (!c.objective && c.evaluation == e) add(c.channel);
    if (kc_[e]) {  // the rig runs only the events of the gradients read
      kc_layout_[e] = ChannelLayout::make_kc(baseline, read);
      kc_[e]->events.fill(false);
      for (std::size_t i = 1; i < kc_layout_[e].ids.size(); ++i)
        kc_[e]->events[std::size_t(kc_event_of(kc_layout_[e].ids[i].channel))] = true;
      ws.results[e].layout = kc_layout_[e];
      run_kc(baseline, e, ws.results[e]);
      continue;
    }
    if (!packaging_names_.empty()) {
      sweep_options_[e].positions = true;
      for (const std::string& c : packaging_->columns()) add(c);
    }
    if (read.empty()) continue;  // an evaluation nothing reads: keep every column
    run_sweep(baseline, s.evaluations[e].sweep, sweep_options_[e], ws.results[e]);
  }
  for (std::size_t i = 0; i < column_.size(); ++i) {
    const Objective& o = term(i);
    const ChannelLayout& layout = ws.results[o.evaluation].layout;
    column_[i] = *layout.find(o.channel);
    if (o.target.kind == Target::Kind::Channel) target_column_[i] = *layout.find(o.target.channel);
  }
  for (std::size_t k = 0; k < s.constraints.size(); ++k)
    if (!s.constraints[k].objective)
      constraint_column_[k] = *ws.results[s.constraints[k].evaluation].layout.find(s.constraints[k].channel);
  if (!packaging_names_.empty())
    for (std::size_t e = 0; e < ws.results.size(); ++e)
      packaging_at_.push_back(kc_[e] ? std::vector<std::size_t>{} : packaging_->locate(ws.results[e].layout));
  if (study_.normalize != Normalize::none) normalize();
}

std::vector<double> normalization_factors(Normalize mode, const std::vector<std::vector<double>>& sample,
                                          const std::vector<double>& baseline, std::vector<std::size_t>& degenerate) {
  std::vector<double> factors(baseline.size(), 1.0);
  for (std::size_t i = 0; i < factors.size(); ++i) {
    double size = baseline[i];
    if (mode == Normalize::initial_spread) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const auto& row : sample) lo = std::min(lo, row[i]), hi = std::max(hi, row[i]);
      size = hi - lo;
    }
    if (size > zero_spread && std::isfinite(size))
      factors[i] = 1.0 / size;
    else
      degenerate.push_back(i);
  }
  return factors;
}

void StudyProblem::normalize() {
  // Unscaled values: every scaling 1 while the sample is evaluated, then scaling *= factor.
  std::vector<double> scaling;
  for (Objective& o : study_.objectives) scaling.push_back(std::exchange(o.scaling, 1.0));
  Workspace ws = make_workspace();
  const std::size_t n = objective_count();
  std::vector<double> baseline(n);
  // Without the soft constraints' penalties: the factors scale the objectives alone.
  const auto score = [&](std::span<const Gene> genome, std::vector<double>& f) {
    sweep_all(genome, ws);
    for (std::size_t i = 0; i < n; ++i) f[i] = fitness(i, ws);
  };
  score(baseline_genome(), baseline);
  std::vector<std::vector<double>> sample{baseline};
  std::vector<Gene> genome(loci_.size());
  if (study_.normalize == Normalize::initial_spread)
    for (std::size_t k = 0; k < normalization_samples; ++k) {
      genetic::sample_genome(loci_, 0, k, std::span(genome));
      std::vector<double> f(n);
      try {
        score(genome, f);
      } catch (const Infeasible&) {
        continue;  // the spread is over feasible designs
      }
      sample.push_back(std::move(f));
    }
  std::vector<std::size_t> degenerate;
  normalization_ = normalization_factors(study_.normalize, sample, baseline, degenerate);
  for (std::size_t i : degenerate)
    warnings_.push_back(fmt::format("{}: objective {}: {} is zero, so it is not normalized", study_.name,
                                    study_.objectives[i].name,
                                    study_.normalize == Normalize::baseline ? "the baseline's fitness"
                                                                            : "the spread over the initial sample"));
  for (std::size_t i = 0; i < n; ++i) study_.objectives[i].scaling = scaling[i] * normalization_[i];
}

StudyProblem::Workspace StudyProblem::make_workspace() const {
  Workspace ws;
  ws.spec = study_.baseline;
  ws.results.resize(study_.evaluations.size());
  for (std::size_t e = 0; e < kc_layout_.size(); ++e)
    if (kc_[e]) ws.results[e].layout = kc_layout_[e];
  ws.constraints.resize(constraint_count());
  return ws;
}

void StudyProblem::run_kc(const Model& model, std::size_t e, SweepResult& out) const {
  const KcResult r = kc_rig(model, *kc_[e]);
  if (r.failure)
    throw Infeasible(fmt::format("{}: {}", study_.evaluations[e].name, r.failure->message()),
                     {FailureReason::Kind::Sweep, e, r.failure->corner, r.failure->status});
  out.rows = 1;
  out.failures.clear();
  out.values.assign(out.layout.columns.size(), 0.0);  // the input column: 0
  for (std::size_t i = 1; i < out.layout.ids.size(); ++i) out.values[i] = r.value(out.layout.ids[i]);
}

const Objective& StudyProblem::term(std::size_t i) const {
  const std::size_t n = study_.objectives.size();
  return i < n ? study_.objectives[i] : study_.bounded[i - n];
}

std::vector<StudyProblem::Gene> StudyProblem::baseline_genome() const { return genome_of(study_.baseline); }

std::vector<StudyProblem::Gene> StudyProblem::genome_of(const ModelSpec& spec) const {
  std::vector<Gene> g;
  for (const DesignVariable& v : study_.design) g.push_back(to_gene(point_of(v, spec)));
  return g;
}

ModelSpec StudyProblem::design(std::span<const Gene> genome) const {
  ModelSpec spec = study_.baseline;
  for (std::size_t i = 0; i < study_.design.size(); ++i) apply(study_.design[i], genome[i], spec);
  return spec;
}

void StudyProblem::sweep_all(std::span<const Gene> genome, Workspace& ws) const {
  for (std::size_t i = 0; i < study_.design.size(); ++i) apply(study_.design[i], genome[i], ws.spec);
  try {
    ws.model = build_model(ws.spec);
  } catch (const ModelError& e) {
    throw Infeasible(e.what(), {});
  }
  for (std::size_t e = 0; e < study_.evaluations.size(); ++e) {
    if (kc_[e]) {
      run_kc(ws.model, e, ws.results[e]);
      continue;
    }
    run_sweep(ws.model, study_.evaluations[e].sweep, sweep_options_[e], ws.results[e]);
    if (!ws.results[e].complete()) {
      const SweepFailure& f = ws.results[e].failures[0];
      const std::string what = fmt::format("{}: {}", study_.evaluations[e].name, f.message());
      const SweepSpec& sweep = study_.evaluations[e].sweep;
      const std::size_t step = std::size_t(std::lround((f.value - sweep.from) / sweep.step));  // f.value is values()[step]
      if (f.axis) throw Infeasible(what, {FailureReason::Kind::InstantAxis, e, {}, {}, step});
      throw Infeasible(what, {FailureReason::Kind::Sweep, e, f.corner, f.status, step});
    }
  }
}

double StudyProblem::fitness(std::size_t i, Workspace& ws) const {
  const Objective& o = term(i);
  const SweepResult& r = ws.results[o.evaluation];
  const std::size_t k = r.rows, column = column_[i];
  ws.output.resize(k);
  ws.target.resize(k);
  ws.counted.resize(k);
  const double own_static = r.at(study_.evaluations[o.evaluation].sweep.static_step(), column);
  for (std::size_t s = 0; s < k; ++s) {
    const double out = ws.output[s] = r.at(s, column);
    switch (o.target.kind) {
      case Target::Kind::Static: ws.target[s] = own_static + o.target.value; break;
      case Target::Kind::Channel: ws.target[s] = r.at(s, target_column_[i]) + o.target.value; break;
      default: ws.target[s] = fixed_target_[i][s];
    }
    // A one-sided penalty counts a step on the allowed side of its target as on target.
    const bool allowed = (o.penalty == Objective::Penalty::Above && out < ws.target[s]) ||
                         (o.penalty == Objective::Penalty::Below && out > ws.target[s]);
    ws.counted[s] = allowed ? out : ws.target[s];
  }
  return genetic::objective_fitness(ws.output, ws.counted, weight_[i], o.scaling);  // eq. 30
}

ConstraintValue StudyProblem::constraint_value(std::size_t k, Workspace& ws) const {
  const Constraint& c = study_.constraints[k];
  if (c.objective) {
    const double f = fitness(objective_count() + *c.objective, ws);
    return {f, violation(c, f), std::nullopt};
  }
  const SweepResult& r = ws.results[c.evaluation];
  if (c.statistic == Constraint::Statistic::value && c.at == Constraint::At::every_step) {
    // The tightest step: the one nearest its bound, or furthest beyond it.
    ConstraintValue worst{0, 0, 0};
    double margin = -genetic::infinity;
    for (std::size_t i = 0; i < r.rows; ++i) {
      const double v = r.at(i, constraint_column_[k]);
      const double m = std::max(c.max ? v - *c.max : -genetic::infinity, c.min ? *c.min - v : -genetic::infinity);
      if (m > margin) margin = m, worst = {v, violation(c, v), i};
    }
    return worst;
  }
  ws.input.resize(r.rows);
  ws.channel.resize(r.rows);
  for (std::size_t i = 0; i < r.rows; ++i) ws.input[i] = r.at(i, 0), ws.channel[i] = r.at(i, constraint_column_[k]);
  const double v = statistic(c.statistic, ws.input, ws.channel, constraint_step_[k]);
  const bool one_step = c.statistic == Constraint::Statistic::value || c.statistic == Constraint::Statistic::slope;
  return {v, violation(c, v), one_step ? std::optional(constraint_step_[k]) : std::nullopt};
}

void StudyProblem::evaluate(std::span<const Gene> genome, Workspace& ws, std::span<double> objectives,
                            std::span<double> constraints) const {
  sweep_all(genome, ws);
  double penalty = 0;
  for (std::size_t k : soft_) penalty += study_.constraints[k].penalty * constraint_value(k, ws).violation;
  for (std::size_t i = 0; i < objectives.size(); ++i) objectives[i] = fitness(i, ws) + penalty;
  for (std::size_t h = 0; h < hard_.size(); ++h) constraints[h] = constraint_value(hard_[h], ws).violation;
  if (packaging_names_.empty()) return;
  const Packaging::Excess e = packaging_excess(ws);
  constraints[hard_.size()] = e.rim;
  if (packaging_names_.size() > 1) constraints[hard_.size() + 1] = e.links;
}

// A check with nothing to check (no pair of links apart) is kept.
Packaging::Excess StudyProblem::packaging_excess(const Workspace& ws) const {
  Packaging::Excess worst{-1e9, -1e9};
  for (std::size_t e = 0; e < ws.results.size(); ++e) {
    if (kc_[e]) continue;  // the rig has no positions
    const Packaging::Excess x = packaging_->excess(ws.model, ws.results[e], packaging_at_[e]);
    worst.rim = std::max(worst.rim, x.rim);
    worst.links = std::max(worst.links, x.links);
  }
  return worst;
}

std::vector<std::string> StudyProblem::constraint_names() const {
  std::vector<std::string> names;
  for (const Constraint& c : study_.constraints) names.push_back(c.name);
  names.insert(names.end(), packaging_names_.begin(), packaging_names_.end());
  return names;
}

std::string StudyProblem::violated_most(std::span<const Gene> genome) const {
  const auto values = constraint_values(genome);
  std::optional<std::size_t> worst;
  for (std::size_t k = 0; k < values.size(); ++k)
    if (hard(k) && values[k].violation > 0 && (!worst || values[k].violation > values[*worst].violation)) worst = k;
  if (!worst) return "";
  return fmt::format("{}: {}", constraint_names()[*worst], describe(*worst, values[*worst]));
}

bool StudyProblem::hard(std::size_t k) const { return k >= study_.constraints.size() || study_.constraints[k].hard; }

std::vector<std::pair<std::size_t, PackagingViolation>> StudyProblem::packaging_violations(std::span<const Gene> genome) const {
  std::vector<std::pair<std::size_t, PackagingViolation>> out;
  if (packaging_names_.empty()) return out;
  Workspace ws = make_workspace();
  sweep_all(genome, ws);
  for (std::size_t e = 0; e < ws.results.size(); ++e)
    if (!kc_[e])
      for (PackagingViolation& v : packaging_->violations(ws.model, ws.results[e])) out.emplace_back(e, std::move(v));
  return out;
}

std::string StudyProblem::describe(std::size_t e, const PackagingViolation& v) const {
  const SweepSpec& sweep = study_.evaluations[e].sweep;
  return fmt::format("{} {}: {} by {:.2f} mm {}", study_.evaluations[e].name, corner_name(v.corner), v.parts, v.by,
                     v.step ? "at " + motion_step_name(sweep.swept, sweep.value(*v.step)) : "at every step");
}

void StudyProblem::evaluate(std::span<const Gene> genome, Workspace& ws, std::span<double> objectives) const {
  evaluate(genome, ws, objectives, ws.constraints);
}

std::vector<ConstraintValue> StudyProblem::constraint_values(std::span<const Gene> genome) const {
  Workspace ws = make_workspace();
  sweep_all(genome, ws);
  std::vector<ConstraintValue> out;
  for (std::size_t k = 0; k < study_.constraints.size(); ++k) out.push_back(constraint_value(k, ws));
  if (packaging_names_.empty()) return out;
  const Packaging::Excess e = packaging_excess(ws);
  for (double x : {e.rim, e.links}) {
    if (out.size() == study_.constraints.size() + packaging_names_.size()) break;
    out.push_back({x, std::max(x, 0.0), std::nullopt});
  }
  return out;
}

std::string StudyProblem::describe(std::size_t k, const ConstraintValue& v) const {
  if (k >= study_.constraints.size()) {
    const PackagingSpec& p = packaging_->spec();
    return k == study_.constraints.size()
               ? fmt::format("the upright and the links reach {:.3g} mm beyond the rim's inside less {:g} mm (at most 0)",
                             v.value, p.rim_clearance)
               : fmt::format("two links come {:.3g} mm closer than {:g} mm (at most 0)", v.value, p.link_distance);
  }
  const Constraint& c = study_.constraints[k];
  std::string bounds;
  if (c.min) bounds += fmt::format("min {:g}", *c.min);
  if (c.max) bounds += fmt::format("{}max {:g}", c.min ? ", " : "", *c.max);
  if (c.objective) return fmt::format("objective {}'s fitness {:.6g} ({})", study_.bounded[*c.objective].name, v.value, bounds);
  const SweepSpec& sweep = study_.evaluations[c.evaluation].sweep;
  const std::optional<Column> column = find_column(c.channel);
  const std::string unit(column ? column_unit(*column) : "");
  std::string what = c.channel;
  if (c.statistic == Constraint::Statistic::slope)
    what = fmt::format("d {} / d {}", c.channel, motion_name(sweep.swept));
  else if (c.statistic != Constraint::Statistic::value)
    what = fmt::format("{} of {}", genetic::name(c.statistic), c.channel);
  const bool kc = study_.evaluations[c.evaluation].kc.has_value();  // one row: no step to name
  const std::string where = v.step && !kc ? fmt::format(" at {}", motion_step_name(sweep.swept, sweep.value(*v.step))) : "";
  return fmt::format("{}{} = {:.6g} {}({})", what, where, v.value,
                     c.statistic == Constraint::Statistic::slope ? "" : unit.empty() ? "" : unit + " ", bounds);
}

std::optional<FailureReason> StudyProblem::failure(std::span<const Gene> genome, Workspace& ws) const {
  std::vector<double> f(objective_count());
  try {
    evaluate(genome, ws, f);
  } catch (const Infeasible& e) {
    return e.reason;
  }
  if (std::all_of(f.begin(), f.end(), [](double x) { return std::isfinite(x); })) return std::nullopt;
  return FailureReason{FailureReason::Kind::NonFinite};
}

// kind (2 bits), corner (2), status (3), step (17: a sweep has at most 100001 steps; all ones
// when unknown), then the evaluation (8).
constexpr std::uint32_t kStepBits = 17, kNoStep = (1u << kStepBits) - 1;

std::uint32_t code_of(const FailureReason& r) {
  return std::uint32_t(r.kind) | std::uint32_t(r.corner) << 2 | std::uint32_t(r.status) << 4 |
         std::uint32_t(r.step.value_or(kNoStep)) << 7 | std::uint32_t(r.evaluation) << (7 + kStepBits);
}

FailureReason reason_of(std::uint32_t code) {
  const std::uint32_t step = code >> 7 & kNoStep;
  return {FailureReason::Kind(code & 3), code >> (7 + kStepBits), Corner(code >> 2 & 3), SolveStatus(code >> 4 & 7),
          step == kNoStep ? std::nullopt : std::optional<std::size_t>(step)};
}

std::vector<ObjectiveCurve> StudyProblem::curves(std::span<const Gene> genome) const {
  Workspace ws = make_workspace();
  sweep_all(genome, ws);
  std::vector<ObjectiveCurve> out;
  double penalty = 0;  // the soft constraints' (evaluate() adds it to every objective)
  for (std::size_t k : soft_) penalty += study_.constraints[k].penalty * constraint_value(k, ws).violation;
  for (std::size_t i = 0; i < study_.objectives.size(); ++i) {
    ObjectiveCurve c;
    c.fitness = fitness(i, ws) + penalty;
    const SweepResult& r = ws.results[study_.objectives[i].evaluation];
    for (std::size_t s = 0; s < r.rows; ++s) c.input.push_back(r.at(s, 0));
    c.output = ws.output;
    c.target = ws.target;
    c.weight = weight_[i];
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace hardpoint::study
