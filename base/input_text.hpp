#pragma once
// The one reader of a whole input file (model, study, .tir, Chrono, Adams, CSV, run directory),
// in chunks and no larger than a bound: a file far larger than any input (or an endless pipe)
// is refused once the bound is passed, without reading or allocating more. A missing,
// unreadable or directory path is an IoError (exit 3) naming the file and the system's reason;
// a leading UTF-8 byte-order mark (which editors on Windows write) is dropped.
#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <optional>
#include <string>
#include <string_view>

#include "base/errors.hpp"

namespace hardpoint {

// The rest of `in`, or nullopt as soon as it holds more than `max_bytes`.
inline std::optional<std::string> read_at_most(std::istream& in, std::size_t max_bytes) {
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk), in.gcount() > 0) {
    text.append(chunk, std::size_t(in.gcount()));
    if (text.size() > max_bytes) return std::nullopt;
  }
  return text;
}

// The bound of every input but the run directory's tables: a real model, study, .tir, Chrono or
// Adams file is tens of kilobytes.
inline constexpr std::size_t kMaxInputBytes = std::size_t(4) << 20;

// The whole of `file`, `what` naming the kind of file for the messages ("a model or study
// file"). Larger than max_bytes: InputError.
inline std::string read_input(const std::filesystem::path& file, std::size_t max_bytes, std::string_view what) {
  std::error_code ec;  // status() of a missing file sets it too: the type says what is there
  const auto status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found)
    throw IoError(fmt::format("{}: no such file", file.string()));
  if (std::filesystem::is_directory(status))
    throw IoError(fmt::format("{}: is a directory, expected {}", file.string(), what));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot read: {}", file.string(), std::strerror(errno)));
  std::optional<std::string> text = read_at_most(in, max_bytes);
  if (in.bad()) throw IoError(fmt::format("{}: cannot read: {}", file.string(), std::strerror(errno)));
  if (!text)
    throw InputError(fmt::format("{}: larger than {} MiB; {} is far smaller", file.string(), max_bytes >> 20, what));
  if (text->starts_with("\xEF\xBB\xBF")) text->erase(0, 3);
  return *std::move(text);
}

}  // namespace hardpoint
