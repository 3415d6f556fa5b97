// A reader for TNO/MF-Tyre tire property files (.tir): `[SECTION]` headers, `KEY = value`
// lines, `$` and `!` comments (whole-line or trailing), and table rows (lines starting with
// `{` or a number, e.g. in [SHAPE]) that are skipped. Values are kept as text with their line
// and converted on request, so an unknown key costs nothing and a bad value is reported
// where it is used.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "io/errors.hpp"

namespace hardpoint::tire {

// A malformed or incomplete tire file; the message starts with `file:line: [SECTION] KEY`.
struct TireFileError : InputError {
  using InputError::InputError;
};

// Section and key names, and the text values the readers compare, are case-insensitive.
std::string to_upper(std::string_view text);

class TirFile {
 public:
  // `name` is used in error messages (usually the path as given).
  static TirFile parse(std::string_view text, std::string name);
  static TirFile read(const std::filesystem::path& path);

  const std::string& name() const { return name_; }
  bool has(std::string_view section, std::string_view key) const;
  double number(std::string_view section, std::string_view key) const;  // throws if missing
  double number_or(std::string_view section, std::string_view key, double fallback) const;
  std::optional<std::string> text(std::string_view section, std::string_view key) const;

  // An error message located at the key (or its section, or the file) for callers that
  // reject a value they have read.
  std::string where(std::string_view section, std::string_view key) const;

 private:
  struct Entry {
    std::string value;  // unquoted
    int line = 0;
  };
  std::string name_;
  std::map<std::string, int> sections_;  // upper-case name -> header line
  std::map<std::pair<std::string, std::string>, Entry> entries_;

  const Entry* find(std::string_view section, std::string_view key) const;
  double to_number(std::string_view section, std::string_view key, const Entry& e) const;
};

}  // namespace hardpoint::tire
