#pragma once
// hardpoint's one error vocabulary, below every library (kinematics, genetic, tire, study, io,
// report). Every error that leaves a library is one of these four kinds; the CLI maps the kind
// to its exit status (cli/main.cpp) and the Python module to an exception class (python/), both
// through error_kind() below, so the two can never disagree (docs/errors.md):
//   1 bad input    InputError, and any std::invalid_argument (an Options::validate() naming its
//                  field): the message names the file and the line or key, what was expected
//                  and what was found
//   2 incomplete   Incomplete: ran but could not finish; what was finished is written and says
//                  where it stopped (also: out of memory)
//   3 I/O failure  IoError, std::filesystem::filesystem_error: a file could not be read or
//                  written (missing, unreadable, disk full, ...), with the system's reason
//   4 internal     any other exception, std::logic_error above all: a bug in hardpoint, never
//                  the user's input
// Header-only and free of any library but the standard one.
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>

namespace hardpoint {

// InputError is a std::invalid_argument, so that one handler serves both the readers' errors
// and the validate() of every Options struct (which throw std::invalid_argument).
struct InputError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct Incomplete : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The kinds, numbered as the CLI's exit statuses.
enum class ErrorKind { bad_input = 1, incomplete = 2, io_failure = 3, internal = 4 };

inline ErrorKind error_kind(const std::exception& e) {
  if (dynamic_cast<const std::invalid_argument*>(&e)) return ErrorKind::bad_input;
  if (dynamic_cast<const Incomplete*>(&e) || dynamic_cast<const std::bad_alloc*>(&e)) return ErrorKind::incomplete;
  if (dynamic_cast<const IoError*>(&e) || dynamic_cast<const std::filesystem::filesystem_error*>(&e))
    return ErrorKind::io_failure;
  return ErrorKind::internal;
}

// What a person is told: the message, and for an internal error that it is one.
inline std::string error_message(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e)) return "out of memory";
  if (error_kind(e) == ErrorKind::internal)
    return std::string("internal error (a bug in hardpoint, please report it): ") + e.what();
  return e.what();
}

namespace exit_status {
inline constexpr int done = 0, bad_input = 1, incomplete = 2, io_failure = 3, internal = 4;
}

}  // namespace hardpoint
