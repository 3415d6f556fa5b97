#include "io/atomic_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <optional>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace hardpoint::io {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& file, std::string_view what, int error) {
  throw IoError(fmt::format("{}: {}: {}", file.string(), what, std::strerror(error)));
}

// Writes all of content to fd; false with errno set on failure.
bool write_all(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    content.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

void write_stdout(std::string_view content) {
  std::fflush(stdout);  // what was printed before comes first
  if (!write_all(STDOUT_FILENO, content)) fail("-", "cannot write standard output", errno);
}

// A device, pipe or other non-regular file cannot be replaced: it is written in place.
void write_in_place(const fs::path& file, std::string_view content) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) fail(file, "cannot open for writing", errno);
  const bool ok = write_all(fd, content);
  const int error = errno;
  if (::close(fd) != 0 && ok) fail(file, "cannot write", errno);
  if (!ok) fail(file, "cannot write", error);
}

// The permissions a new file gets (0666 less the umask), or the replaced file's own.
mode_t mode_for(const fs::path& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) return st.st_mode & 07777;
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

// A file written beside its target, to be renamed over it (or removed, when abandoned).
struct Pending {
  fs::path file, target, tmp;
  void abandon() const { ::unlink(tmp.c_str()); }
  void commit() const {
    if (::rename(tmp.c_str(), target.c_str()) != 0) {
      const int error = errno;
      abandon();
      fail(file, "cannot replace", error);
    }
  }
};

Pending prepare(const fs::path& file, const fs::path& target, std::string_view content) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmp = (dir / fmt::format(".{}.XXXXXX", target.filename().string())).string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) fail(file, "cannot create a file in " + dir.string(), errno);
  const auto abandon = [&](std::string_view what, int error) {
    ::unlink(tmp.c_str());
    fail(file, what, error);
  };
  if (::fchmod(fd, mode_for(target)) != 0) {
    const int error = errno;
    ::close(fd);
    abandon("cannot set permissions", error);
  }
  const bool ok = write_all(fd, content);
  const int error = errno;
  if (!ok) {
    ::close(fd);
    abandon("cannot write", error);
  }
  if (::close(fd) != 0) abandon("cannot write", errno);
  return {file, target, tmp};
}

// The descriptor of /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N: this process's
// own open file, written directly (following the link would lead into /proc, or replace the
// file the shell opened for it).
std::optional<int> own_descriptor(const fs::path& file) {
  const std::string f = file.lexically_normal().string();
  if (f == "/dev/stdout") return STDOUT_FILENO;
  if (f == "/dev/stderr") return STDERR_FILENO;
  for (std::string_view dir : {"/dev/fd/", "/proc/self/fd/"})
    if (f.starts_with(dir)) {
      int fd = -1;
      const char* digits = f.data() + dir.size();
      const auto [end, ec] = std::from_chars(digits, f.data() + f.size(), fd);
      if (ec == std::errc() && end == f.data() + f.size()) return fd;
    }
  return std::nullopt;
}

// Where a file is written: the target a link (or a chain of them) names, which may not exist
// yet; nullopt for a device, pipe or other non-regular file, written in place.
std::optional<fs::path> replaced_target(const fs::path& file) {
  std::error_code ec;  // status() of a missing file sets it too: the type says what is there
  fs::path target = file;
  for (int depth = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++depth) {
    const fs::path next = fs::read_symlink(target, ec);
    if (ec || depth == 40) fail(file, "cannot follow the link", ec ? ec.value() : ELOOP);
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  const fs::file_status st = fs::status(target, ec);
  if (fs::is_directory(st)) fail(file, "cannot write", EISDIR);
  if (fs::exists(st) && !fs::is_regular_file(st)) return std::nullopt;
  return target;
}

void write_descriptor(int fd, const fs::path& file, std::string_view content) {
  std::fflush(nullptr);  // what was printed before comes first
  if (!write_all(fd, content)) fail(file, "cannot write", errno);
}

}  // namespace

void write_file(const fs::path& file, std::string_view content) {
  if (is_stdout(file)) return write_stdout(content);
  if (const auto fd = own_descriptor(file)) return write_descriptor(*fd, file, content);
  const std::optional<fs::path> target = replaced_target(file);
  if (!target) return write_in_place(file, content);
  prepare(file, *target, content).commit();
}

void write_files(const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<Pending> pending;
  try {
    for (const auto& [file, content] : files) {
      if (is_stdout(file) || own_descriptor(file))
        throw InputError(fmt::format("{}: a set of {} files cannot be written to standard output or a descriptor; give a "
                                     "file name", file.string(), files.size()));
      const std::optional<fs::path> target = replaced_target(file);
      if (!target) fail(file, "cannot write one of a set of files into a device or pipe", EINVAL);
      pending.push_back(prepare(file, *target, content));
    }
  } catch (...) {
    for (const Pending& p : pending) p.abandon();
    throw;
  }
  for (std::size_t i = 0; i < pending.size(); ++i) {
    try {
      pending[i].commit();
    } catch (...) {
      for (std::size_t j = i + 1; j < pending.size(); ++j) pending[j].abandon();
      throw;
    }
  }
}

void write_atomically(const fs::path& file, const std::function<void(std::ostream&)>& write) {
  // The content is made first: a producer that throws leaves nothing behind.
  std::ostringstream out;
  write(out);
  write_file(file, out.view());
}

}  // namespace hardpoint::io
