// The .tir reader (tire/tir_file) and the tire it builds (tire/magic_formula), then one force.
#include "fuzz/fuzz.hpp"
#include "tire/magic_formula.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hardpoint::tire;
  try {
    const Tire t = tire_from(TirFile::parse(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.tir"));
    lateral_force(t, 4, t.fz_nominal, 1);
  } catch (const std::exception&) {
  }
  return 0;
}
