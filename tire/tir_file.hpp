// A reader for TNO/MF-Tyre tire property files (.tir): `[SECTION]` headers, `KEY = value`
// lines, `$` and `!` comments (whole-line or trailing), and table rows (lines starting with
// `{` or a number, e.g. in [SHAPE]) that are skipped. Values are kept as text with their line
// and converted on request, so an unknown key costs nothing and a bad value is reported
// where it is used. Syntax problems do not stop the reading: they are kept (problems()), so
// that the caller reports every error of a file at once, in line order.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/errors.hpp"

namespace hardpoint::tire {

// A malformed or incomplete tire file; each line of the message starts with
// `file:line: [SECTION] KEY`. `line` is the first one's (0: the file as a whole).
struct TireFileError : InputError {
  explicit TireFileError(const std::string& what, int line = 0) : InputError(what), line(line) {}
  int line = 0;
};

// Throws one TireFileError listing `errors` in line order (the file-wide ones first); does
// nothing when there are none.
void throw_in_line_order(std::vector<TireFileError> errors);

// Section and key names, and the text values the readers compare, are case-insensitive.
std::string to_upper(std::string_view text);

class TirFile {
 public:
  // `name` is used in error messages (usually the path as given).
  static TirFile parse(std::string_view text, std::string name);
  static TirFile read(const std::filesystem::path& path);

  const std::string& name() const { return name_; }
  // Syntax errors found while parsing, in line order.
  const std::vector<TireFileError>& problems() const { return problems_; }

  // A key written with an empty value (`USE_MODE =`) counts as absent for has(), number_or()
  // and text(), so a key the model does not use may be left empty; number() refuses it.
  bool has(std::string_view section, std::string_view key) const;
  bool is_empty(std::string_view section, std::string_view key) const;  // given, without a value
  double number(std::string_view section, std::string_view key) const;  // throws if missing
  double number_or(std::string_view section, std::string_view key, double fallback) const;
  std::optional<std::string> text(std::string_view section, std::string_view key) const;
  int line(std::string_view section, std::string_view key) const;  // 0 when not given

  // An error message located at the key (or its section, or the file) for callers that
  // reject a value they have read.
  std::string where(std::string_view section, std::string_view key) const;

 private:
  struct Entry {
    std::string value;  // unquoted
    int line = 0;
  };
  struct Section {
    int line = 0;          // first header
    int repeated = 0;      // a later header's line, 0 if none: allowed for table-only sections
    bool has_keys = false;
  };
  std::string name_;
  std::map<std::string, Section> sections_;  // by upper-case name
  std::vector<TireFileError> problems_;
  std::map<std::pair<std::string, std::string>, Entry> entries_;

  const Entry* find(std::string_view section, std::string_view key) const;
  double to_number(std::string_view section, std::string_view key, const Entry& e) const;
};

}  // namespace hardpoint::tire
