#pragma once
// Traffic that runs ahead of the co-simulation: the traffic never depends on what the UAV does, so
// a producer thread steps the inner source one simulation step at a time while the env renders and
// detects, and hands over a snapshot (time, footprints) per step through a bounded queue. The
// env's advance(seconds) takes the snapshot stepsFor(seconds) steps on, so it sees what the inner
// source shows after as many single steps. A step the env waits for and the producer has not
// reached yet is reached in one advance of the inner source, reading its vehicles once: the inner
// source must show the same after advance(n steps) as after n advances of one step (the SUMO
// sources do: fixed-count keeping, incidents and the count check act per SUMO step).
//
// The producer thread owns the inner source for its whole life: it makes it (a SUMO start and
// warm-up included), steps it and destroys it, so every libsumo or TraCI call comes from that one
// thread (libsumo is not thread-safe). An exception the producer meets (a SUMO that died, the end
// of an FCD recording) is kept in the queue at the step it happened and rethrown, as it was, from
// the advance() that reaches that step; steps never asked for never raise.
//
// Memory: at most `max_steps` snapshots wait (with the env's current one and the one being filled,
// max_steps + 2 exist; their vectors are reused), each snapshotBytes: sizeof(Footprint) per vehicle
// on the deck plus the heap of ids longer than the short-string buffer. SUMO in the loop
// (sumo-gui, FCD output that must end where the survey ends) needs the sequential loop:
// runAheadWanted says when.

#include "config/traffic.hpp"
#include "traffic/traffic_source.hpp"

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace shm::traffic {

/// Bytes a snapshot of `vehicles` footprints holds, short-string ids and types assumed.
std::size_t snapshotBytes(std::size_t vehicles);

/// Whether the config runs traffic ahead: run_ahead on, or auto with a core free for the producer
/// (std::thread::hardware_concurrency() greater than the ranks of this job on this machine, read
/// from Open MPI's OMPI_COMM_WORLD_LOCAL_SIZE or MPICH's MPI_LOCALNRANKS, 1 without them), for
/// the SUMO backends only, and never with sumo-gui or FCD output. An FCD replay decodes its whole
/// file when made and a recording is in memory: their steps have nothing left to overlap.
bool runAheadWanted(const config::TrafficConfig& cfg);

class RunAhead final : public TrafficSource {
public:
  /// Makes the inner source (called on the producer thread).
  using Make = std::function<std::unique_ptr<TrafficSource>()>;
  /// Called on the producer thread with the new inner source before its first step, to read what
  /// the caller needs of it (its deck geometry).
  using Started = std::function<void(TrafficSource&)>;

  /// Starts the producer and waits until the inner source is made; its construction error is
  /// rethrown here. `max_steps` >= 1 snapshots wait at most.
  RunAhead(Make make, std::size_t max_steps, const Started& started = {});
  /// Stops the producer, which destroys the inner source, and joins it.
  ~RunAhead() override;
  RunAhead(const RunAhead&) = delete;
  RunAhead& operator=(const RunAhead&) = delete;

  void advance(double seconds) override;
  double time() const override { return current_.time_s; }
  const std::vector<Footprint>& footprints() const override { return current_.footprints; }
  double stepLength() const override { return step_; }

  /// Snapshots waiting now (for tests of the bound).
  std::size_t queued() const;

  /// Wall time so far, s: the consumer waiting for a snapshot, and the producer stepping the inner
  /// source and copying its footprints (warm-up left out).
  struct Times {
    double wait_s = 0.0;     ///< advance() blocked on an empty queue
    double produce_s = 0.0;  ///< producer's advance(one step) and snapshot copy
  };
  Times times() const;

private:
  struct Snapshot {
    long step = 0;                     ///< inner source's steps since it was made
    double time_s = 0.0;               ///< inner source's time(), s
    std::vector<Footprint> footprints; ///< inner source's footprints()
  };

  void produce(const Make& make, const Started& started);

  std::size_t max_;
  double step_ = 0.0;
  Snapshot current_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;  ///< a snapshot was pushed or taken, a step is wanted, or the producer stopped
  std::deque<Snapshot> queue_;
  std::vector<std::vector<Footprint>> spare_;  ///< taken snapshots' vectors, reused by the producer
  bool started_ = false;             ///< the inner source is made (or failed)
  bool stop_ = false;                ///< the consumer is going
  long want_ = 0;                    ///< the step advance() waits for
  std::exception_ptr error_;         ///< the producer's exception, after the queued snapshots
  Times times_;
  std::thread producer_;
};

}  // namespace shm::traffic
