#pragma once
// Where a command's text for people goes. Standard output, unless a data output of the command
// is "-": then standard output carries that data alone (e.g. `--json - | python3 -m json.tool`)
// and the text goes to standard error. Nowhere with --quiet. Warnings and errors always go to
// standard error.
#include <fmt/format.h>

#include <cstdio>
#include <initializer_list>
#include <string_view>
#include <utility>

#include "base/errors.hpp"

namespace hardpoint::cli {

class People {
 public:
  // `outputs`: the command's data outputs (empty ones are not given); at most one may be "-".
  People(std::initializer_list<std::string_view> outputs, bool quiet) {
    std::string_view dash;
    for (std::string_view o : outputs)
      if (o == "-" || o == "/dev/stdout") {
        if (!dash.empty()) throw InputError("only one output can be standard output ('-')");
        dash = o;
      }
    stream_ = quiet ? nullptr : dash.empty() ? stdout : stderr;
  }
  template <class... T>
  void operator()(fmt::format_string<T...> text, T&&... args) const {
    if (stream_) fmt::print(stream_, text, std::forward<T>(args)...);
  }

 private:
  std::FILE* stream_ = stdout;
};

}  // namespace hardpoint::cli
