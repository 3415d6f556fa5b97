// The CSV hardpoint-table importer (io/point_table), made into a model with the GT3 template.
#include "fuzz/fuzz.hpp"
#include "fuzz/import.hpp"
#include "io/point_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = hardpoint::fuzz::scratch() / "points.csv";
  hardpoint::fuzz::write(file, data, size);
  try {
    hardpoint::fuzz::import_model(hardpoint::io::read_point_table(file), hardpoint::fuzz::gt3_template());
  } catch (const std::exception&) {
  }
  return 0;
}
