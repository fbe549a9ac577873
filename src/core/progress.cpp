#include "core/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace shm::core {

std::string formatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  const long t = std::lround(s);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

Progress::Progress(std::string label, double total, bool quiet)
    : Progress(std::move(label), total, quiet, stderr, isatty(STDERR_FILENO) != 0,
               [] { return std::chrono::steady_clock::now(); }) {}

Progress::Progress(std::string label, double total, bool quiet, std::FILE* out, bool tty, Clock clock)
    : label_(std::move(label)), total_(total), quiet_(quiet), out_(out), tty_(tty), clock_(std::move(clock)),
      start_(clock_()), lastDraw_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double done, const std::string& extra) {
  if (quiet_ || total_ <= 0) return;
  const auto now = clock_();
  // Short work stays silent: a line appears only once the work has run for a second.
  if (now - start_ < std::chrono::seconds(1)) return;
  const double frac = std::min(1.0, done / total_);
  const int decile = int(frac * 10);
  const bool due = tty_ ? now - lastDraw_ >= std::chrono::milliseconds(200) || frac >= 1.0
                        : decile > lastDecile_ || now - lastDraw_ >= std::chrono::minutes(1);
  if (!due) return;
  lastDraw_ = now;
  lastDecile_ = decile;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : NAN;
  const int bar = 24, filled = int(frac * bar);
  std::string b(size_t(filled), '#');
  b.append(size_t(bar - filled), '.');
  std::fprintf(out_, "%s%s [%s] %3.0f%%  elapsed %s  eta %s  %s%s", tty_ ? "\r" : "", label_.c_str(), b.c_str(),
               100.0 * frac, formatDuration(elapsed).c_str(), formatDuration(eta).c_str(), extra.c_str(),
               tty_ ? "\033[K" : "\n");
  std::fflush(out_);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (!quiet_ && tty_ && lastDecile_ >= 0) std::fputc('\n', out_);
}

}  // namespace shm::core
