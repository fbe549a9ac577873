#pragma once
// Crash-safe file replacement: the text is written to a temporary beside the target, flushed,
// and renamed over it, so a reader (or a run killed half-way) sees the old file or the new one,
// never a part. The rename is atomic within one file system, which "beside" guarantees.

#include <string>

namespace shm::core {

/// Replaces `path` with `bytes` through "<path>.tmp-<pid>" and a rename. Throws
/// core::Error("io", ...) naming the path when the temporary cannot be written or renamed; the
/// temporary is removed then.
void writeFileAtomic(const std::string& path, const std::string& bytes);

}  // namespace shm::core
