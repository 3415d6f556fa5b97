#pragma once
// The one JSON reader of io/ (Chrono vehicle files, the run directory's JSON files): the file
// read as every input is (base/input_text.hpp) and parsed by nlohmann, a key given twice in one
// object refused (nlohmann would keep the last), every fault said with the file and line and
// without nlohmann's "[json.exception...]" tags.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <type_traits>

namespace hardpoint::io {

// `what` names the kind of file for the reader's messages ("a run record").
nlohmann::json read_json(const std::filesystem::path& file, std::size_t max_bytes, std::string_view what);

// v as T when it is one, for the reader to say what it expected otherwise: an integral T only
// from a whole number in T's range (nlohmann's get would truncate 2.5 and wrap -1 into a size).
template <class T>
std::optional<T> json_as(const nlohmann::json& v) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    if (v.is_number_unsigned() && v.get<std::uint64_t>() <= std::uint64_t(std::numeric_limits<T>::max()))
      return T(v.get<std::uint64_t>());
    if (v.is_number_integer() && std::is_signed_v<T> && v.get<std::int64_t>() >= std::int64_t(std::numeric_limits<T>::min()))
      return T(v.get<std::int64_t>());
    return std::nullopt;
  } else {
    try {
      return v.get<T>();
    } catch (const nlohmann::json::exception&) {
      return std::nullopt;
    }
  }
}

}  // namespace hardpoint::io
