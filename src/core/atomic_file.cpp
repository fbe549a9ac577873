#include "core/atomic_file.hpp"

#include "core/error.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace shm::core {
namespace {

/// Writes all of `bytes` to `fd`; errno of the failure, or 0.
int writeAll(int fd, const std::string& bytes) {
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return ENOSPC;
    done += std::size_t(n);
  }
  return 0;
}

}  // namespace

void writeFile(const std::string& path, const std::string& bytes, bool append) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (fd < 0) throw Error("io", "cannot write " + path + ": " + std::strerror(errno));
  const int err = writeAll(fd, bytes);
  const int closed = ::close(fd) == 0 ? 0 : errno;
  if (err || closed) throw Error("io", "cannot write " + path + ": " + std::strerror(err ? err : closed));
}

void writeFileAtomic(const std::string& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmp = (dir / ("." + target.filename().string() + ".tmpXXXXXX")).string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw Error("io", "cannot create a temporary file for " + path + ": " + std::strerror(errno));
  auto fail = [&](const std::string& what, int err) {
    ::unlink(tmp.c_str());
    throw Error("io", what + " " + path + ": " + std::strerror(err));
  };
  if (const int err = writeAll(fd, bytes)) {
    ::close(fd);
    fail("cannot write", err);
  }
  // fsync before rename: otherwise a crash can leave the new name pointing at an empty file.
  // mkstemp creates the file private (0600); what this writes is ordinary data.
  const bool synced = ::fchmod(fd, 0644) == 0 && ::fsync(fd) == 0;
  const int sync_errno = errno;
  if (::close(fd) != 0 || !synced) fail("cannot write", synced ? errno : sync_errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot replace", errno);
}

}  // namespace shm::core
