#include "tire/tir_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "base/input_text.hpp"
#include "base/numbers.hpp"

namespace hardpoint::tire {

std::string to_upper(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::toupper(c); });
  return out;
}

namespace {

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

// `$` and `!` start a comment unless they are inside a quoted string.
std::string_view strip_comment(std::string_view line) {
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\'') quoted = !quoted;
    if (!quoted && (line[i] == '$' || line[i] == '!')) return line.substr(0, i);
  }
  return line;
}

bool is_key(std::string_view s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

bool is_table_row(std::string_view s) {
  const char c = s.front();
  return c == '{' || c == '-' || c == '+' || c == '.' || std::isdigit(static_cast<unsigned char>(c));
}

}  // namespace

void throw_in_line_order(std::vector<TireFileError> errors) {
  if (errors.empty()) return;
  std::stable_sort(errors.begin(), errors.end(),
                   [](const TireFileError& a, const TireFileError& b) { return a.line < b.line; });
  std::string all;
  for (const TireFileError& e : errors) {
    if (!all.empty()) all += '\n';
    all += e.what();
  }
  throw TireFileError(all, errors.front().line);
}

TirFile TirFile::parse(std::string_view text, std::string name) {
  TirFile file;
  file.name_ = std::move(name);
  std::string section;
  int line_no = 0;
  std::size_t start = 0;
  const auto problem = [&](const std::string& what) {
    file.problems_.emplace_back(fmt::format("{}:{}: {}", file.name_, line_no, what), line_no);
  };
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = trim(strip_comment(text.substr(start, end - start)));
    start = end + 1;
    ++line_no;
    if (line.empty()) continue;
    if (line.front() == '[') {
      section.clear();  // the lines up to the next good header belong to no section
      if (line.back() != ']') {
        problem(fmt::format("expected a section header [NAME], got '{}'", line));
        continue;
      }
      const std::string name_upper = to_upper(trim(line.substr(1, line.size() - 2)));
      if (!is_key(name_upper)) {
        problem(fmt::format("bad section name '{}'", line));
        continue;
      }
      section = name_upper;
      const auto [it, added] = file.sections_.try_emplace(section, Section{line_no});
      // Table-only sections ([DEFLECTION_LOAD_CURVE], ...) may repeat; keys may not be split.
      if (!added) {
        if (it->second.has_keys)
          problem(fmt::format("[{}] repeated (first at line {}); only a section without keys may repeat", section,
                              it->second.line));
        if (!it->second.repeated) it->second.repeated = line_no;
      }
      continue;
    }
    if (is_table_row(line)) continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      problem(fmt::format("expected KEY = value, got '{}'", line));
      continue;
    }
    const std::string key = to_upper(trim(line.substr(0, eq)));
    std::string_view value = trim(line.substr(eq + 1));
    if (!is_key(key)) {
      problem(fmt::format("bad key name '{}'", trim(line.substr(0, eq))));
      continue;
    }
    if (section.empty()) {
      problem(fmt::format("{} is outside any [SECTION]", key));
      continue;
    }
    Section& sec = file.sections_[section];
    sec.has_keys = true;
    if (sec.repeated) {
      problem(fmt::format("[{}] {}: the section is repeated (first at line {}); only a section without keys may repeat",
                          section, key, sec.line));
      continue;
    }
    if (!value.empty() && value.front() == '\'') {
      if (value.size() < 2 || value.back() != '\'') {
        problem(fmt::format("[{}] {}: unterminated string", section, key));
        continue;
      }
      value = value.substr(1, value.size() - 2);
    }
    const auto [it, added] = file.entries_.try_emplace({section, key}, Entry{std::string(value), line_no});
    if (!added) problem(fmt::format("[{}] {} repeated (first at line {})", section, key, it->second.line));
  }
  return file;
}

TirFile TirFile::read(const std::filesystem::path& path) {
  // Real .tir files are tens of kilobytes; a file far larger is refused before it is held.
  return parse(read_input(path, kMaxInputBytes, "a tire property file"), path.string());
}

const TirFile::Entry* TirFile::find(std::string_view section, std::string_view key) const {
  const auto it = entries_.find({to_upper(section), to_upper(key)});
  return it == entries_.end() || it->second.value.empty() ? nullptr : &it->second;
}

bool TirFile::has(std::string_view section, std::string_view key) const {
  return find(section, key) != nullptr;
}

bool TirFile::is_empty(std::string_view section, std::string_view key) const {
  const auto it = entries_.find({to_upper(section), to_upper(key)});
  return it != entries_.end() && it->second.value.empty();
}

int TirFile::line(std::string_view section, std::string_view key) const {
  const auto it = entries_.find({to_upper(section), to_upper(key)});
  if (it != entries_.end()) return it->second.line;
  const auto sec = sections_.find(to_upper(section));
  return sec == sections_.end() ? 0 : sec->second.line;
}

std::string TirFile::where(std::string_view section, std::string_view key) const {
  const std::string sec = to_upper(section), k = to_upper(key);
  const int at = line(sec, k);
  return at > 0 ? fmt::format("{}:{}: [{}] {}", name_, at, sec, k) : fmt::format("{}: [{}] {}", name_, sec, k);
}

double TirFile::to_number(std::string_view section, std::string_view key, const Entry& e) const {
  double x = 0;
  if (const std::string problem = read_number(e.value, x); !problem.empty())
    throw TireFileError(fmt::format("{}: {}", where(section, key), number_error(e.value, problem)), e.line);
  return x;
}

double TirFile::number(std::string_view section, std::string_view key) const {
  const Entry* e = find(section, key);
  if (!e) {
    const char* why = is_empty(section, key) ? " has no value" : sections_.contains(to_upper(section)) ? " missing"
                                                                                                   : " missing (no such section)";
    throw TireFileError(where(section, key) + why, line(section, key));
  }
  return to_number(section, key, *e);
}

double TirFile::number_or(std::string_view section, std::string_view key, double fallback) const {
  const Entry* e = find(section, key);
  return e ? to_number(section, key, *e) : fallback;
}

std::optional<std::string> TirFile::text(std::string_view section, std::string_view key) const {
  const Entry* e = find(section, key);
  if (!e) return std::nullopt;
  return e->value;
}

}  // namespace hardpoint::tire
