// The run-directory reader (io/run_dir): the report's fixture run with one of its files
// replaced by the input (its first byte picks which).
#include "fuzz/fuzz.hpp"
#include "io/run_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const char* files[] = {"summary.json",   "convergence.csv", "objectives.csv", "points.csv",
                                "population.csv", "pareto.csv",      "geometry.json",  "curves/toe_fl.csv"};
  const fs::path dir = hardpoint::fuzz::scratch() / "run";
  static const bool copied = [&] {
    fs::copy(fs::path(HARDPOINT_SOURCE_DIR) / "tests/report/fixtures/run", dir,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    return true;
  }();
  (void)copied;
  if (size == 0) return 0;
  const fs::path target = dir / files[data[0] % std::size(files)];
  const fs::path keep = target.string() + ".orig";
  fs::copy_file(target, keep, fs::copy_options::overwrite_existing);
  hardpoint::fuzz::write(target, data + 1, size - 1);
  try {
    hardpoint::io::read_run_dir(dir);
  } catch (const std::exception&) {
  }
  fs::rename(keep, target);
  return 0;
}
