#pragma once
// Progress line with ETA on stderr for long work. On a terminal it redraws one line;
// elsewhere (CI logs, pipes) it prints a line every 10 % so logs stay short. Work that ends
// within a second prints nothing.

#include <chrono>
#include <string>

namespace shm::core {

class Progress {
public:
  /// `total` units of work (seconds simulated, episodes, steps); quiet suppresses all output.
  Progress(std::string label, double total, bool quiet = false);
  ~Progress();

  /// Reports that `done` units are finished; `extra` is appended to the line (e.g. "reward -12.3").
  void update(double done, const std::string& extra = "");
  /// Ends the line.
  void finish();

private:
  std::string label_;
  double total_;
  bool quiet_;
  bool tty_;
  bool finished_ = false;
  int lastDecile_ = -1;
  std::chrono::steady_clock::time_point start_, lastDraw_;
};

/// Formats seconds as "1h02m", "3m05s" or "12s".
std::string formatDuration(double seconds);

}  // namespace shm::core
