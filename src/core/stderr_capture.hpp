#pragma once
// Output of a library that prints its own lines (SUMO's XML parser prints five for one bad net),
// caught so the tool can fold it into its one line of error. While a capture is alive, whatever the
// process writes to file descriptor 2 goes to an unlinked temporary file instead; finish() puts
// the real stderr back and returns the text. A line that must reach the user even during a
// capture (the step watchdog's, just before it ends the process) is written to consoleFd().

#include <string>

namespace shm::core {

class StderrCapture {
public:
  /// Starts capturing; when no temporary file can be made nothing is captured (the lines then
  /// reach stderr as they would without the capture).
  StderrCapture();
  /// Ends the capture if finish() did not.
  ~StderrCapture();
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  /// Ends the capture and returns what was written meanwhile (at most its first 64 kB).
  std::string finish();

private:
  int saved_ = -1;  ///< the real stderr, while capturing
  int file_ = -1;   ///< the capture's temporary file
};

/// The real stderr: the descriptor a capture saved while one is alive, else 2.
int consoleFd();

/// `text`'s non-empty lines joined by "; ", spaces around each dropped, cut to `max_bytes`: another
/// program's lines as one piece of a message line.
std::string foldLines(const std::string& text, std::size_t max_bytes = 500);

}  // namespace shm::core
