// The Chrono vehicle JSON importer (io/chrono_file): the input as a suspension template (the
// vehicle's own axle files), read with a wheelbase and made into a model.
#include "fuzz/fuzz.hpp"
#include "fuzz/import.hpp"
#include "io/chrono_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = hardpoint::fuzz::scratch() / "suspension.json";
  hardpoint::fuzz::write(file, data, size);
  try {
    hardpoint::fuzz::import_model(hardpoint::io::read_chrono(file, 2500.0), hardpoint::fuzz::one_tyre());
  } catch (const std::exception&) {
  }
  return 0;
}
