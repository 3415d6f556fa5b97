#pragma once
// Shared by the fuzz targets: the input as a file in a scratch directory (the readers take
// paths), and the rule every target checks: a reader either returns or throws a
// std::exception with a message (InputError, IoError, ...); a crash, a hang, a sanitizer
// report or an unbounded allocation is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace hardpoint::fuzz {

// A directory of this process's own, made once (files of several inputs do not mix).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const auto base = std::filesystem::exists("/dev/shm") ? std::filesystem::path("/dev/shm")
                                                          : std::filesystem::temp_directory_path();
    auto d = base / ("hp_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline void write(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
}

}  // namespace hardpoint::fuzz
