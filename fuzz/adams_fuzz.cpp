// The Adams/Car subsystem importer (io/adams_file): the input as a front .sub beside the
// shipped rear one, made into a model with the GT3 template.
#include "fuzz/fuzz.hpp"
#include "fuzz/import.hpp"
#include "io/adams_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = hardpoint::fuzz::scratch() / "front.sub";
  hardpoint::fuzz::write(file, data, size);
  try {
    hardpoint::fuzz::import_model(hardpoint::io::read_adams(
        {file, std::filesystem::path(HARDPOINT_SOURCE_DIR) / "tests/io/data/adams/gt3_rear.sub"}),
        hardpoint::fuzz::gt3_template());
  } catch (const std::exception&) {
  }
  return 0;
}
