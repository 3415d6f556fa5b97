#include "io/atomic_file.hpp"

#include <fmt/format.h>

#include <cerrno>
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

void replace(const fs::path& file, const fs::path& target, std::string_view content) {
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
  if (::rename(tmp.c_str(), target.c_str()) != 0) abandon("cannot replace", errno);
}

}  // namespace

void write_file(const fs::path& file, std::string_view content) {
  if (is_stdout(file)) return write_stdout(content);
  std::error_code ec;  // status() of a missing file sets it too: the type says what is there
  // Through a link, or a chain of them, to the file it names, which may not exist yet.
  fs::path target = file;
  for (int depth = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++depth) {
    const fs::path next = fs::read_symlink(target, ec);
    if (ec || depth == 40) fail(file, "cannot follow the link", ec ? ec.value() : ELOOP);
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  const fs::file_status st = fs::status(target, ec);
  if (fs::is_directory(st)) fail(file, "cannot write", EISDIR);
  if (fs::exists(st) && !fs::is_regular_file(st)) return write_in_place(target, content);
  replace(file, target, content);
}

void write_atomically(const fs::path& file, const std::function<void(std::ostream&)>& write) {
  // The content is made first: a producer that throws leaves nothing behind.
  std::ostringstream out;
  write(out);
  write_file(file, out.view());
}

}  // namespace hardpoint::io
