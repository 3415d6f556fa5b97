// The study file reader (io/study_file) with a valid baseline model beside it, and the
// problem it prepares (which sweeps the baseline over every evaluation).
#include "fuzz/fuzz.hpp"
#include "io/study_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path& dir = hardpoint::fuzz::scratch();
  static const bool models = [&] {  // the shipped examples name model.yaml and gt3.yaml
    for (const char* m : {"examples/parametric/model.yaml", "examples/gt3/gt3.yaml"})
      fs::copy_file(fs::path(HARDPOINT_SOURCE_DIR) / m, dir / fs::path(m).filename(),
                    fs::copy_options::overwrite_existing);
    return true;
  }();
  (void)models;
  const auto file = dir / "study.yaml";
  hardpoint::fuzz::write(file, data, size);
  try {
    const hardpoint::study::StudyProblem problem(hardpoint::io::read_study(file));
  } catch (const std::exception&) {
  }
  return 0;
}
