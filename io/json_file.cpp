#include "io/json_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "base/input_text.hpp"

namespace hardpoint::io {
namespace {

using nlohmann::json;

// nlohmann's message without its "[json.exception.parse_error.101] " tag.
std::string untagged(const json::exception& e) {
  std::string what = e.what();
  if (what.starts_with("[json.exception.")) what.erase(0, what.find("] ") + 2);
  return what;
}

}  // namespace

json read_json(const std::filesystem::path& file, std::size_t max_bytes, std::string_view what) {
  const std::string text = read_input(file, max_bytes, what);
  std::vector<std::pair<std::set<std::string>, std::string>> open;  // per open object: its keys, the last one
  const json::parser_callback_t check = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) open.emplace_back();
    else if (event == json::parse_event_t::object_end && !open.empty()) open.pop_back();
    else if (event == json::parse_event_t::key && !open.empty()) {
      const std::string key = parsed.get<std::string>();
      if (!open.back().first.insert(key).second) {
        std::vector<std::string> path;
        for (std::size_t i = 0; i + 1 < open.size(); ++i) path.push_back(open[i].second);
        path.push_back(key);
        throw InputError(fmt::format("{}: \"{}\" is given twice in one object", file.string(), fmt::join(path, ".")));
      }
      open.back().second = key;
    }
    return true;
  };
  try {
    return json::parse(text, check);
  } catch (const json::parse_error& e) {
    const auto upto = text.begin() + std::ptrdiff_t(std::min<std::size_t>(e.byte, text.size()));
    throw InputError(fmt::format("{}:{}: invalid JSON: {}", file.string(), 1 + std::count(text.begin(), upto, '\n'),
                                 untagged(e)));
  } catch (const json::out_of_range& e) {  // a number beyond a double's range, where it is parsed
    throw InputError(fmt::format("{}: invalid JSON: {}", file.string(), untagged(e)));
  }
}

}  // namespace hardpoint::io
