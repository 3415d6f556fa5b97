#pragma once
// The one writer of every output file. A file appears whole or not at all: the content is
// written to a unique temporary beside the target, then renamed over it, so an interrupted
// or failed run never leaves a half-written file under the final name and two writers never
// share a temporary. A symbolic link is written through (its target is replaced, the link
// stays); a file that is not a regular one (a device, a pipe, /dev/stdout) is written
// directly, as is this process's own descriptor (/dev/stdout, /dev/fd/N); "-" is standard
// output. Failures throw IoError naming the target (never the
// temporary) and the system's reason ("No space left on device"); the temporary is removed.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/errors.hpp"

namespace hardpoint::io {

void write_atomically(const std::filesystem::path& file,
                      const std::function<void(std::ostream&)>& write);
void write_file(const std::filesystem::path& file, std::string_view content);
// A set of files (e.g. an export's vehicle, suspension and tyre files) that appear all or
// none: every one is written to its temporary before any is renamed over its target; a failure
// removes the temporaries. "-", a descriptor or a device is refused: a set needs file names.
void write_files(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// "-" names standard output wherever a file is written.
inline bool is_stdout(const std::filesystem::path& file) { return file == "-"; }

}  // namespace hardpoint::io
