// Readers for the files `hardpoint optimize` writes into a run directory (see docs/report.md).
// Every reader throws std::runtime_error naming the file, and the line or key, that is missing
// or malformed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "report/simulation_page.hpp"   // ChannelTable
#include "report/views.hpp"

namespace hardpoint::report {

struct Summary {
  std::string study, stop_reason, hardpoint_version;
  std::uint64_t seed = 0;
  long long threads = 0, population = 0, generations = 0, evaluations = 0, failed_evaluations = 0,
            convergence_generation = 0;
  double evaluations_per_second = 0, wall_seconds = 0, best_overall_fitness = 0, baseline_overall_fitness = 0;
  bool complete = false;
};

struct Convergence {
  std::vector<double> generation, failed_evaluations, best, mean, selection_pressure;
};

struct Curve {
  std::string input;   // the input column, e.g. "heave_mm"
  std::vector<double> x, baseline, best, target, weight;
};

struct Objective {
  std::string name, motion, channel, input, unit;
  double scaling, baseline_fitness, baseline_share, best_fitness, best_share;
  Curve curve;
};

// A row of points.csv (thesis Table 22).
struct PickupPoint {
  std::string point, axle;
  Vec3 baseline, best, delta;
  double distance;
};

// population.csv or pareto.csv: the fitness f_i of every objective per individual.
struct Individuals {
  std::vector<long long> rank;
  std::vector<bool> feasible;
  std::map<std::string, std::vector<double>> fitness;   // by objective name
};

// Positions per step of one of the study's sweeps (geometry.json "sweeps"), baseline then best.
struct SweepPositions {
  std::string name;                    // the evaluation's name
  std::vector<ChannelTable> designs;   // columns: the input, then "<POINT>_<corner>_x|y|z"
};

struct RunDir {
  Summary summary;
  Convergence convergence;
  std::vector<Objective> objectives;   // in the order of objectives.csv
  std::vector<PickupPoint> points;
  Individuals population, pareto;
  std::vector<Geometry> designs;       // baseline, best
  std::vector<Region> regions;
  std::vector<SweepPositions> sweeps;  // empty for run directories written before them
};

RunDir read_run_dir(const std::filesystem::path& dir);

}  // namespace hardpoint::report
