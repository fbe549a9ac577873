#pragma once
// Paths a run must not leave behind if it is interrupted: the staging folder of --out and a partial
// video. While a RemoveOnSignal lives, SIGINT, SIGTERM or SIGHUP first removes its path (a file or a
// whole folder tree), then the signal takes its previous course, so the shell still sees the run
// ended by that signal; std::quick_exit (a hung SUMO) removes them too. The handler uses only
// system calls that are safe in a signal handler, on paths copied when they were registered.
// SIGKILL cannot be caught: OutputDir cleans what a killed run left on the next run into the same
// --out.

#include <filesystem>

namespace shm::core {

class RemoveOnSignal {
public:
  /// Registers `path` (absolute or relative to the current directory at the time of the signal).
  explicit RemoveOnSignal(const std::filesystem::path& path);
  /// Unregisters; the path itself is left as it is.
  ~RemoveOnSignal();
  RemoveOnSignal(const RemoveOnSignal&) = delete;
  RemoveOnSignal& operator=(const RemoveOnSignal&) = delete;

private:
  int slot_ = -1;  ///< index in the process-wide table, -1 when the table was full
};

/// Removes `path` and, if it is a folder, everything in it, with signal-safe system calls only.
void removeTreeSignalSafe(const char* path);

}  // namespace shm::core
