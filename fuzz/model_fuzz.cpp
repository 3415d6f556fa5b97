// The model file reader and the model it builds (io/model_file).
#include "fuzz/fuzz.hpp"
#include "io/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = hardpoint::fuzz::scratch() / "model.yaml";
  hardpoint::fuzz::write(file, data, size);
  try {
    hardpoint::io::load_model(file);
  } catch (const std::exception&) {
  }
  return 0;
}
