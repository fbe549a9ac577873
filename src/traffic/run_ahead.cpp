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

std::size_t snapshotBytes(std::size_t vehicles) {
  return sizeof(long) + sizeof(double) + sizeof(std::vector<Footprint>) + vehicles * sizeof(Footprint);
}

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
    queue_.push_back({0, inner->time(), inner->footprints()});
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
  long produced = 0;  // steps of the inner source since it was made
  while (true) {
    long steps = 1;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || queue_.size() < max_; });
      if (stop_) break;
      // The env waits for step want_ and drops the steps before it unseen: go there in one advance.
      if (want_ > produced + 1) steps = want_ - produced;
      if (!spare_.empty()) {
        buffer = std::move(spare_.back());
        spare_.pop_back();
      }
    }
    Snapshot s;
    const auto t0 = Clock::now();
    try {
      inner->advance(double(steps) * step_);
      produced += steps;
      s.step = produced;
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

void RunAhead::advance(double seconds) {
  const long target = current_.step + stepsFor(seconds, step_);
  std::unique_lock lock(mutex_);
  want_ = target;
  changed_.notify_all();
  const auto t0 = Clock::now();
  bool waited = false;
  while (true) {
    // Snapshots before the target are dropped as they come, which also makes room for the producer.
    bool dropped = false;
    while (!queue_.empty() && queue_.front().step < target) {
      spare_.push_back(std::move(queue_.front().footprints));
      queue_.pop_front();
      dropped = true;
    }
    if (!queue_.empty()) break;
    if (error_) std::rethrow_exception(error_);
    if (dropped) changed_.notify_all();
    waited = true;
    changed_.wait(lock);
  }
  if (waited) times_.wait_s += since(t0);
  spare_.push_back(std::move(current_.footprints));
  current_ = std::move(queue_.front());
  queue_.pop_front();
  lock.unlock();
  changed_.notify_all();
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
