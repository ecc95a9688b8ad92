#include "sim/atomic_write.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>

namespace farlab {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, int error) {
  throw std::system_error(std::error_code(error, std::generic_category()),
                          fmt::format("{}: cannot write", path.string()));
}

// Closes and removes the temporary file unless it was renamed into place.
struct TemporaryFile {
  std::filesystem::path path;
  int fd = -1;
  bool renamed = false;
  ~TemporaryFile() {
    if (fd >= 0) ::close(fd);
    if (!renamed && !path.empty()) ::unlink(path.c_str());
  }
};

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // Unique per process and call, so two writers of one file never share a temporary. O_EXCL
  // rather than mkstemp so the file gets the usual umask permissions, not 0600.
  static std::atomic<unsigned> serial{0};
  TemporaryFile temp;
  for (int attempt = 0; temp.fd < 0; ++attempt) {
    const auto name = fmt::format(".{}.{}-{}.tmp", path.filename().string(), ::getpid(), serial++);
    const std::filesystem::path candidate = folder / name;
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      temp.path = candidate;
      temp.fd = fd;
    } else if (errno != EEXIST || attempt >= 100) {
      fail(path, errno);
    }
  }
  // Replacing a file keeps its permissions, as editing it in place would.
  if (struct stat old; ::stat(path.c_str(), &old) == 0 && S_ISREG(old.st_mode)) ::fchmod(temp.fd, old.st_mode & 07777);

  for (std::string_view rest = contents; !rest.empty();) {
    const ssize_t n = ::write(temp.fd, rest.data(), rest.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(path, errno);
    rest.remove_prefix(static_cast<std::size_t>(n));
  }
  // Without fsync a crash soon after the rename can leave the new name on empty contents.
  if (::fsync(temp.fd) != 0) fail(path, errno);
  const int closed = ::close(temp.fd);
  temp.fd = -1;
  if (closed != 0) fail(path, errno);
  if (::rename(temp.path.c_str(), path.c_str()) != 0) fail(path, errno);
  temp.renamed = true;

  // Make the rename itself durable; the file is already complete in place if this fails.
  if (const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace farlab
