#pragma once
// The files of an optimization run directory (docs/study.md lists them): the record of what
// was run, the GA's log and populations, the best design as a model file, the tables of the
// thesis (Tables 21, 22) and every objective's curves. All written atomically.
#include <filesystem>
#include <string>

#include "study/study.hpp"

namespace hardpoint::io {

struct RunRecord {
  std::string study_file;     // absolute path of the study that was run
  std::string hardpoint_version;
  genetic::Options ga;        // the effective options (study file plus command-line overrides)
  bool complete = false;      // false: stopped by a signal; resumable with --resume
};

// With a polish stage, its best design (when better than the GA's) is the run's best design,
// and polish.csv and summary.json's "polish" record the stage.
void write_run(const std::filesystem::path& dir, const study::StudyProblem& problem,
               const genetic::Result<3>& result, const RunRecord& record,
               const study::PolishResult<3>* polish = nullptr);

// run.json, read back by --resume.
void write_record(const std::filesystem::path& dir, const RunRecord& record);
RunRecord read_record(const std::filesystem::path& dir);

// The index of the feasible individual with the lowest overall fitness.
std::size_t best_individual(const genetic::Population<3>& pop);

}  // namespace hardpoint::io
