#pragma once
// Checked file writes. writeFile: every byte written or an error naming the file (a full disk, an
// I/O error), never a silent short file. writeFileAtomic: crash-safe replacement: the bytes are
// written to a temporary beside the target, synced to disk, and renamed over it, so a reader (or a
// run killed half-way) sees the old file or the new one, never a part. The rename is atomic within
// one file system, which "beside" guarantees.

#include <string>

namespace shm::core {

/// Writes `bytes` to `path` (created or truncated, mode 0644), or, with `append`, adds them at its end.
/// Throws core::Error("io", ...) naming the path and the system's reason on a failed or short write
/// or close.
void writeFile(const std::string& path, const std::string& bytes, bool append = false);

/// Replaces `path` with `bytes` (mode 0644) through a unique temporary ".<name>.tmpXXXXXX" beside
/// it, fsync and a rename. Throws core::Error("io", ...) naming the path and the system's reason
/// when the temporary cannot be written or renamed; the temporary is removed then.
void writeFileAtomic(const std::string& path, const std::string& bytes);

}  // namespace shm::core
