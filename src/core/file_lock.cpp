#include "core/file_lock.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

namespace shm::core {

long lockHolder(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return 0;
  char id[64];  // /proc/locks names a file by major:minor:inode, the device numbers in hex
  std::snprintf(id, sizeof id, "%02x:%02x:%llu", major(st.st_dev), minor(st.st_dev), (unsigned long long)st.st_ino);
  std::ifstream locks("/proc/locks");
  for (std::string line; std::getline(locks, line);) {
    std::istringstream f(line);
    std::string n, kind, mode, access, file;
    long pid = 0;
    if (f >> n >> kind >> mode >> access >> pid >> file && kind == "FLOCK" && file == id && pid != ::getpid()) return pid;
  }
  return 0;
}

FileLock::FileLock(const std::filesystem::path& path, const std::string& flag) {
  // O_NONBLOCK: a FIFO given in place of a file does not hang the open.
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd_ < 0) throw Error(flag, "cannot open '" + path.string() + "' to lock it: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int err = errno;
  ::close(fd_);
  fd_ = -1;
  if (err != EWOULDBLOCK) throw Error(flag, "cannot lock '" + path.string() + "': " + std::strerror(err));
  const long pid = lockHolder(path);
  throw Error(flag, "'" + path.string() + "' is in use by another process" +
                        (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                        "; wait for it to end or choose another");
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);
}

FileLock::FileLock(FileLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

}  // namespace shm::core
