#include "core/input_file.hpp"

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/quote.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace shm::core {
namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& where, const std::string& why) {
  throw Error(where, "cannot read " + quoted(path) + ": " + why);
}

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

[[noreturn]] void refuseErrno(const std::string& path, const std::string& where, int err) {
  if (err == ENAMETOOLONG) {
    if (path.size() >= PATH_MAX)
      refuse(path, where, "the path is " + std::to_string(path.size()) + " bytes, over the system's PATH_MAX of " +
                              std::to_string(PATH_MAX));
    refuse(path, where, "a name in the path is over the system's NAME_MAX of " + std::to_string(NAME_MAX) + " bytes");
  }
  refuse(path, where, std::strerror(err));
}

/// An open file descriptor, closed when it goes out of scope.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

void requireRegular(const std::string& path, const std::string& where) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) refuseErrno(path, where, errno);
  if (!S_ISREG(st.st_mode)) refuse(path, where, std::string(kindOf(st.st_mode)) + ", not a regular file");
}

// Opens `path` for reading after checking, before and after the open, that it is a regular file:
// the stat keeps devices from being opened at all (opening some has effects), the non-blocking open
// keeps a FIFO put there between the two from blocking, and fstat checks what was opened.
std::uint64_t openRegular(const std::string& path, const std::string& where, Fd& f) {
  requireRegular(path, where);
  f.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (f.fd < 0) refuseErrno(path, where, errno);
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) refuseErrno(path, where, errno);
  if (!S_ISREG(st.st_mode)) refuse(path, where, std::string(kindOf(st.st_mode)) + ", not a regular file");
  return std::uint64_t(st.st_size);
}

// Reads up to `limit` bytes; `more` tells whether the file went on past them.
std::string readUpTo(const std::string& path, const std::string& where, int fd, std::uint64_t limit, std::uint64_t hint,
                     bool& more) {
  std::string out;
  out.reserve(std::size_t(std::min(hint, limit)));
  char buf[65536];
  more = false;
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) refuseErrno(path, where, errno);
    if (n == 0) return out;
    const std::uint64_t room = limit - out.size();
    if (std::uint64_t(n) > room) {
      out.append(buf, std::size_t(room));
      more = true;
      return out;
    }
    out.append(buf, std::size_t(n));
  }
}

std::string capText(std::uint64_t max_bytes, const std::string& cap_name) {
  return cap_name.empty() ? "the " + significant(double(max_bytes) / 1e6, 3) + " MB this input may have" : cap_name;
}

}  // namespace

std::string readInputFile(const std::string& path, const std::string& where, std::uint64_t max_bytes,
                          const std::string& cap_name) {
  Fd f;
  const std::uint64_t size = openRegular(path, where, f);
  if (size > max_bytes) refuse(path, where, std::to_string(size) + " bytes, over " + capText(max_bytes, cap_name));
  bool more = false;
  std::string bytes = readUpTo(path, where, f.fd, max_bytes, size, more);
  // A file that grows while read, or reports no size (/proc), is held to the cap all the same.
  if (more) refuse(path, where, "it holds more than " + capText(max_bytes, cap_name));
  return bytes;
}

void checkInputFile(const std::string& path, const std::string& where) { requireRegular(path, where); }

std::string readInputHead(const std::string& path, const std::string& where, std::uint64_t bytes) {
  Fd f;
  const std::uint64_t size = openRegular(path, where, f);
  bool more = false;
  return readUpTo(path, where, f.fd, bytes, size, more);
}

}  // namespace shm::core
