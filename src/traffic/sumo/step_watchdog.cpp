#include "traffic/sumo/step_watchdog.hpp"

#include "core/number_text.hpp"
#include "core/stderr_capture.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <errno.h>  // program_invocation_short_name
#include <unistd.h>

namespace shm::traffic::sumo {
namespace {

long long nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

std::string hangMessage(const char* client, long step, double t_s, double allowed_s, double limit_s) {
  std::string what = std::string(client) + ": SUMO ";
  if (step == StepWatchdog::kStart) what += "gave no answer while starting";
  else if (step == StepWatchdog::kLoad) what += "gave no answer while loading the routes";
  else what += "step " + std::to_string(step) + " (t = " + core::significant(t_s, 12) + " s) gave no answer";
  return what + " within " + core::significant(allowed_s, 6) + " s (traffic.step_timeout_s: " +
         core::significant(limit_s, 6) + " s per step)";
}

StepWatchdog::StepWatchdog(double step_timeout_s) : limit_s_(step_timeout_s) {
  if (limit_s_ > 0.0 && std::isfinite(limit_s_)) thread_ = std::thread([this] { watch(); });
}

StepWatchdog::~StepWatchdog() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  stop_cv_.notify_one();
  thread_.join();
}

void StepWatchdog::arm(const char* client, long step, double t_s, long steps) {
  if (!thread_.joinable()) return;
  step_.store(step, std::memory_order_relaxed);
  t_s_.store(t_s, std::memory_order_relaxed);
  allowed_s_.store(limit_s_ * double(std::max(1L, steps)), std::memory_order_relaxed);
  started_ns_.store(nowNs(), std::memory_order_relaxed);
  client_.store(client, std::memory_order_release);
}

void StepWatchdog::disarm() { client_.store(nullptr, std::memory_order_release); }

void StepWatchdog::watch() {
  // Polled rather than woken per call: arming is a few atomic stores, cheap enough for every step.
  const auto period = std::chrono::duration<double>(std::clamp(limit_s_ / 8.0, 0.01, 0.25));
  std::unique_lock lock(mutex_);
  while (!stop_cv_.wait_for(lock, period, [this] { return stop_; })) {
    const char* client = client_.load(std::memory_order_acquire);
    if (!client) continue;
    const double elapsed_s = double(nowNs() - started_ns_.load(std::memory_order_relaxed)) * 1e-9;
    const double allowed_s = allowed_s_.load(std::memory_order_relaxed);
    if (elapsed_s <= allowed_s) continue;
    const std::string line = std::string(program_invocation_short_name) + ": traffic: " +
                             hangMessage(client, step_.load(), t_s_.load(), allowed_s, limit_s_) + "\n";
    // To the real stderr even while SUMO's own output is being captured (core/stderr_capture.hpp).
    std::fflush(stderr);
    [[maybe_unused]] const ssize_t written = ::write(core::consoleFd(), line.data(), line.size());
    // The blocked call cannot be unwound. 2: the tools' exit code for a failed backend (apps/cli.hpp);
    // at_quick_exit handlers remove the run's staging folder.
    std::quick_exit(2);
  }
}

}  // namespace shm::traffic::sumo
