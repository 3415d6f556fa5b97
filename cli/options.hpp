#pragma once
// Number checks and parsing shared by the commands' options.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "base/numbers.hpp"

namespace hardpoint::cli {

// CLI11's own PositiveNumber reports its range up to DBL_MAX in full; this says what it means,
// and every number also passes base/numbers.hpp's check (finite, at most 1e9).
inline CLI::Validator number_that(const char* what, bool (*ok)(double)) {
  return CLI::Validator(
      [=](const std::string& text) {
        double v = 0;
        const std::string problem = read_number(text, v);
        if (!problem.empty()) return fmt::format("expected {} number: {}", what, number_error(text, problem));
        if (!ok(v)) return fmt::format("expected {} number, got '{}'", what, text);
        return std::string();
      },
      "", what);
}
inline const CLI::Validator kPositive = number_that("a positive", [](double v) { return v > 0; });
inline const CLI::Validator kNonNegative = number_that("a non-negative", [](double v) { return v >= 0; });
inline const CLI::Validator kAny = number_that("a", [](double) { return true; });

// A number in an option's text; std::invalid_argument naming `what` otherwise.
inline double parse_number(const std::string& text, const std::string& what) {
  double v = 0;
  if (const std::string problem = read_number(text, v); !problem.empty())
    throw std::invalid_argument(fmt::format("{}: {}", what, number_error(text, problem)));
  return v;
}

}  // namespace hardpoint::cli
