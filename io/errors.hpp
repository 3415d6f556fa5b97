#pragma once
// The error vocabulary of every library's edge, mapped to hardpoint's exit status in
// cli/main.cpp (README "Exit status", docs/errors.md):
//   InputError  1  bad input: the message names the file and the line or key, and what was expected
//   Incomplete  2  ran but could not finish; what was finished is written and says where it stopped
//   IoError     3  an input could not be read or an output could not be written (disk full, ...)
// Header-only and free of any library, so kinematics, tire, study and io can all throw these.
#include <stdexcept>

namespace hardpoint {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Incomplete : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace exit_status {
inline constexpr int done = 0, bad_input = 1, incomplete = 2, io_failure = 3;
}

}  // namespace hardpoint
