#pragma once
// The `sumo` / `sumo-gui` child of the TraCI client. libtraci would start it through a shell in the
// background and keep no process id, so a SUMO that ends before it listens was only noticed after
// a second per connection retry, and one that hangs outlived the run. Started here instead:
// - an exit before the port answers is seen within one poll (0.05 s), with SUMO's own error line;
// - the child is killed when its owner goes, and also when the step watchdog ends the process by
//   std::quick_exit, or at std::exit, so no SUMO is left running after the tool.
// Its output goes to an unlinked temporary file, read back only to explain a failure.

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace shm::traffic::sumo {

class SumoProcess {
public:
  /// Starts `cmd` (binary first, looked up on PATH) with "--remote-port <port>" appended.
  /// Throws core::Error("TraCI", ...) when it cannot be started.
  SumoProcess(const std::vector<std::string>& cmd, int port);
  /// Kills the child if it still runs.
  ~SumoProcess();
  SumoProcess(const SumoProcess&) = delete;
  SumoProcess& operator=(const SumoProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// Waits up to `grace_s` for the child to end on its own (SUMO does once its client has
  /// closed), then kills it; returns once it is reaped.
  void stop(double grace_s);
  /// Empty while the child runs; once it has ended, how ("exit status 1", "signal 9").
  std::optional<std::string> ended();
  /// The last line of its output starting "Error:" (without the prefix), else its last line; may be empty.
  std::string lastError() const;

private:
  pid_t pid_ = -1;
  int log_ = -1;  ///< the child's stdout and stderr
  std::optional<std::string> ended_;
};

/// A loopback TCP port free now (the kernel's pick).
int freeLoopbackPort();

}  // namespace shm::traffic::sumo
