#pragma once
// An exclusive lock on a file or folder held for an object's lifetime (flock, so the kernel drops it
// when the process ends however it ends): a training run folder or a twin file in use by one process
// is refused to a second one, with the holder's pid, instead of both writing into it.

#include <filesystem>
#include <string>

namespace shm::core {

class FileLock {
public:
  /// Locks `path` (an existing file or folder) without waiting. Throws core::Error(flag, ...)
  /// naming the path and the pid of the process that holds it, or why it cannot be opened.
  FileLock(const std::filesystem::path& path, const std::string& flag);
  FileLock() = default;
  ~FileLock();
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  bool held() const { return fd_ >= 0; }

private:
  int fd_ = -1;  ///< the open descriptor the lock lives on
};

/// The pid of another process holding a flock on `path`, from /proc/locks; 0 if none is found.
long lockHolder(const std::filesystem::path& path);

}  // namespace shm::core
