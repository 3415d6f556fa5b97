#pragma once
// The one check every number read from outside passes (model and study files, .tir files,
// imported hardpoint tables, the command line): finite, and no larger in magnitude than
// kMaxInputMagnitude. No quantity hardpoint reads comes near it (mm, N, kg, deg, N/mm), and the
// bound keeps the squares and cubes the solvers form finite, so a value such as 1e308 is refused
// where it is read, with its file and key, instead of surfacing later as a NaN.
// In base/, like the error vocabulary, so every library's reader can use it.
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace hardpoint {

inline constexpr double kMaxInputMagnitude = 1e9;

// Empty when `v` is usable; otherwise what is wrong with it, for the caller's message.
inline std::string number_problem(double v) {
  if (std::isnan(v)) return "not a number (NaN)";
  if (std::isinf(v)) return "infinite";
  if (std::abs(v) > kMaxInputMagnitude)
    return fmt::format("{:g} is too large (numbers are at most {:g} in magnitude)", v, kMaxInputMagnitude);
  return {};
}

// Reads the whole of `text` (a leading '+' allowed) into `out`. Empty when it is a usable
// number; otherwise what is wrong, as number_problem says it.
inline std::string read_number(std::string_view text, double& out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  if (text.empty() || ec == std::errc::invalid_argument || end != text.data() + text.size()) return "not a number";
  if (ec == std::errc::result_out_of_range) return "out of the range of numbers";
  return number_problem(out);
}

// The message for text that read_number refused: "expected a number, got 'text'", with the
// reason when the text is a number but an unusable one.
inline std::string number_error(std::string_view text, const std::string& problem) {
  return fmt::format("expected a number, got '{}'{}", text, problem == "not a number" ? "" : ": " + problem);
}

}  // namespace hardpoint
