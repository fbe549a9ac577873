#pragma once
// Progress line with ETA on stderr for long work. On a terminal it redraws one line;
// elsewhere (CI logs, pipes) it prints a line every 10 %, or after a minute without one, so logs
// stay short and a long stretch (one survey of a large deck) still shows it is moving. Work that
// ends within a second prints nothing.

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

namespace shm::core {

class Progress {
public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  /// `total` units of work (seconds simulated, episodes, steps); quiet suppresses all output.
  Progress(std::string label, double total, bool quiet = false);
  /// The same writing to `out` as a terminal (`tty`) or a log would get it, timed by `clock`.
  Progress(std::string label, double total, bool quiet, std::FILE* out, bool tty, Clock clock);
  ~Progress();

  /// Reports that `done` units are finished; `extra` is appended to the line (e.g. "reward -12.3").
  void update(double done, const std::string& extra = "");
  /// Ends the line.
  void finish();

private:
  std::string label_;
  double total_;
  bool quiet_;
  std::FILE* out_;
  bool tty_;
  Clock clock_;
  bool finished_ = false;
  int lastDecile_ = -1;
  std::chrono::steady_clock::time_point start_, lastDraw_;
};

/// Formats seconds as "1h02m", "3m05s" or "12s".
std::string formatDuration(double seconds);

}  // namespace shm::core
