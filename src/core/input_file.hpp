#pragma once
// Every file a tool reads as input (a config, a SUMO net, an FCD trace, a model, an image, a
// result file) is opened here, the same way: only a regular file is read, and no more of it than
// its kind's cap. A FIFO, device, socket or folder is refused at once (it is looked at with stat
// and opened non-blocking, so a FIFO with no writer cannot stall the open and /dev/zero cannot fill
// memory), and a file over its cap is refused before it is parsed. Errors are one core::Error
// naming the input and the path: "config: cannot read '/dev/zero': a character device, not a
// regular file".

#include <cstdint>
#include <string>

namespace shm::core {

/// Caps by kind of input, bytes (MB = 10^6). Each lies orders of magnitude above the real files
/// of its kind, so only a wrong or hostile file meets it.
constexpr std::uint64_t kMaxConfigBytes = 4'000'000;       ///< YAML config or --bridge file, run args (default.yaml: 10 kB)
constexpr std::uint64_t kMaxModelBytes = 512'000'000;      ///< .shmnn weights (the shipped policy: 0.84 MB)
constexpr std::uint64_t kMaxNetBytes = 2'000'000'000;      ///< SUMO .net.xml (the shipped bridge: 0.13 MB)
constexpr std::uint64_t kMaxFcdBytes = 2'000'000'000;      ///< FCD trace for traffic.fcd_input
constexpr std::uint64_t kMaxResultBytes = 512'000'000;     ///< a file a tool wrote: summary.json, a log, a plot

/// The whole of `path`, a regular file of at most `max_bytes`. Throws core::Error(where, "cannot
/// read '<path>': <why>") when the path is missing, too long for the system, not a regular file, or
/// over the cap; `cap_name` (e.g. "limits.max_image_mb = 64") names the cap in that error, else
/// it is given in MB.
std::string readInputFile(const std::string& path, const std::string& where, std::uint64_t max_bytes,
                          const std::string& cap_name = "");

/// Throws as readInputFile does when `path` is missing, too long or not a regular file, reading
/// nothing: for a file another program (SUMO) will open.
void checkInputFile(const std::string& path, const std::string& where);

/// At most the first `bytes` bytes of `path`, checked as readInputFile checks it but with no cap
/// on the file's size (for a look at a header).
std::string readInputHead(const std::string& path, const std::string& where, std::uint64_t bytes);

}  // namespace shm::core
