#include "traffic/run_ahead.hpp"

#include <chrono>
#include <cstdlib>
#include <string>

namespace shm::traffic {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Ranks of this job on this machine, as the MPI launcher says; 1 when not launched by one.
unsigned localRanks() {
  for (const char* name : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"}) {
    const char* v = std::getenv(name);
    if (!v || !*v) continue;
    char* end = nullptr;
    const unsigned long n = std::strtoul(v, &end, 10);
    if (*end == '\0' && n > 0) return unsigned(n);
  }
  return 1;
}

}  // namespace

std::size_t snapshotBytes(std::size_t vehicles) { return sizeof(double) + vehicles * sizeof(Footprint); }

bool runAheadWanted(const config::TrafficConfig& cfg) {
  const bool sumo = cfg.backend == config::TrafficBackend::Libsumo || cfg.backend == config::TrafficBackend::Traci;
  if (cfg.run_ahead == config::RunAheadMode::Off || !sumo || cfg.gui || !cfg.fcd_output.empty()) return false;
  return cfg.run_ahead == config::RunAheadMode::On || std::thread::hardware_concurrency() > localRanks();
}

RunAhead::RunAhead(Make make, std::size_t max_steps, const Started& started) : max_(max_steps) {
  if (max_ < 1) throw core::Error("traffic", "run-ahead needs room for at least 1 step, not 0");
  producer_ = std::thread([this, make = std::move(make), started] { produce(make, started); });
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return started_; });
  if (queue_.empty()) {
    const std::exception_ptr e = error_;
    lock.unlock();
    producer_.join();
    std::rethrow_exception(e);
  }
  current_ = std::move(queue_.front());
  queue_.pop_front();
  changed_.notify_all();
}

RunAhead::~RunAhead() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  producer_.join();
}

void RunAhead::produce(const Make& make, const Started& started) {
  std::unique_ptr<TrafficSource> inner;
  try {
    inner = make();
    if (started) started(*inner);
    std::lock_guard lock(mutex_);
    step_ = inner->stepLength();
    queue_.push_back({inner->time(), inner->footprints()});
  } catch (...) {
    inner.reset();
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
  }
  {
    std::lock_guard lock(mutex_);
    started_ = true;
  }
  changed_.notify_all();
  if (!inner) return;

  std::vector<Footprint> buffer;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || queue_.size() < max_; });
      if (stop_) break;
      if (!spare_.empty()) {
        buffer = std::move(spare_.back());
        spare_.pop_back();
      }
    }
    Snapshot s;
    const auto t0 = Clock::now();
    try {
      inner->advance(step_);
      s.time_s = inner->time();
      buffer.assign(inner->footprints().begin(), inner->footprints().end());
      s.footprints = std::move(buffer);
    } catch (...) {
      {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
      }
      changed_.notify_all();
      break;
    }
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(s));
      times_.produce_s += since(t0);
    }
    changed_.notify_all();
    buffer = {};
  }
  inner.reset();  // on this thread too: libsumo closes from the thread that ran it
}

void RunAhead::take() {
  std::unique_lock lock(mutex_);
  if (queue_.empty() && !error_) {
    const auto t0 = Clock::now();
    changed_.wait(lock, [&] { return !queue_.empty() || error_; });
    times_.wait_s += since(t0);
  }
  if (queue_.empty()) std::rethrow_exception(error_);
  spare_.push_back(std::move(current_.footprints));
  current_ = std::move(queue_.front());
  queue_.pop_front();
  lock.unlock();
  changed_.notify_all();
}

void RunAhead::advance(double seconds) {
  for (long n = stepsFor(seconds, step_); n > 0; --n) take();
}

RunAhead::Times RunAhead::times() const {
  std::lock_guard lock(mutex_);
  return times_;
}

std::size_t RunAhead::queued() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

}  // namespace shm::traffic
