#include "traffic/run_ahead.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

using namespace shm;
using namespace shm::traffic;

namespace {

/// Scripted traffic: at step k, k % 5 vehicles "v<k>.<i>" at x = k + i. Throws RecordingEnded at
/// step `end` and records which threads made, stepped and destroyed it.
class Scripted final : public TrafficSource {
public:
  struct Log {
    std::atomic<long> steps{0};
    std::atomic<long> calls{0};  ///< advance() calls
    std::atomic<int> destroyed{0};
    std::atomic<std::thread::id> made, stepped, gone;
  };

  Scripted(Log& log, long end = -1) : log_(log), end_(end) {
    log_.made = std::this_thread::get_id();
    fill();
  }
  ~Scripted() override {
    log_.gone = std::this_thread::get_id();
    ++log_.destroyed;
  }

  void advance(double seconds) override {
    log_.stepped = std::this_thread::get_id();
    ++log_.calls;
    const long n = stepsFor(seconds, 0.5);
    if (end_ >= 0 && steps_ + n >= end_) throw RecordingEnded("fcd", "the script ends at step " + std::to_string(end_));
    steps_ += n;
    log_.steps += n;
    fill();
  }
  double time() const override { return 0.5 * double(steps_); }
  const std::vector<Footprint>& footprints() const override { return fp_; }
  double stepLength() const override { return 0.5; }

private:
  void fill() {
    fp_.clear();
    for (long i = 0; i < steps_ % 5; ++i) {
      Footprint f;
      f.id = "v" + std::to_string(steps_) + "." + std::to_string(i);
      f.type = "passenger";
      f.box.center = {double(steps_ + i), 1.0};
      f.speed_mps = double(i);
      fp_.push_back(f);
    }
  }

  Log& log_;
  long end_;
  long steps_ = 0;
  std::vector<Footprint> fp_;
};

bool sameFootprints(const std::vector<Footprint>& a, const std::vector<Footprint>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].id != b[i].id || a[i].type != b[i].type || a[i].box.center != b[i].box.center || a[i].speed_mps != b[i].speed_mps)
      return false;
  return true;
}

/// Waits up to 5 s for `done`.
template <typename F>
bool eventually(F done) {
  for (int i = 0; i < 500 && !done(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return done();
}

}  // namespace

TEST_CASE("run-ahead traffic shows what the sequential source shows after the same advances", "[traffic]") {
  Scripted::Log seqLog, aheadLog;
  Scripted sequential(seqLog);
  RunAhead ahead([&] { return std::make_unique<Scripted>(aheadLog); }, 3);
  CHECK(ahead.stepLength() == 0.5);
  CHECK(ahead.time() == 0.0);
  // Moves of 8 steps, pauses of 1, and durations that round (0.3 s -> 1 step, 1.26 s -> 3).
  for (double dt : {4.0, 0.5, 0.5, 4.0, 0.3, 1.26, 4.0, 0.5, 4.0, 4.0}) {
    sequential.advance(dt);
    ahead.advance(dt);
    CHECK(ahead.time() == sequential.time());
    CHECK(sameFootprints(ahead.footprints(), sequential.footprints()));
  }
  CHECK(aheadLog.made.load() != std::this_thread::get_id());
  CHECK(aheadLog.stepped.load() == aheadLog.made.load());
}

TEST_CASE("run-ahead traffic holds at most run_ahead_steps snapshots", "[traffic]") {
  Scripted::Log log;
  RunAhead ahead([&] { return std::make_unique<Scripted>(log); }, 4);
  REQUIRE(eventually([&] { return ahead.queued() == 4; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK(ahead.queued() == 4);
  CHECK(log.steps == 4);
  ahead.advance(1.5);  // 3 steps taken: 3 more may be made
  CHECK(ahead.time() == 1.5);
  REQUIRE(eventually([&] { return log.steps == 7; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK(log.steps == 7);
  CHECK(ahead.queued() == 4);
  CHECK(snapshotBytes(428) > 428 * sizeof(Footprint));
  CHECK(snapshotBytes(428) < 428 * sizeof(Footprint) + 64);
}

TEST_CASE("run-ahead traffic rethrows the producer's exception at the step it happened", "[traffic]") {
  Scripted::Log log;
  RunAhead ahead([&] { return std::make_unique<Scripted>(log, 5); }, 16);
  ahead.advance(2.0);  // steps 1-4 exist
  CHECK(ahead.time() == 2.0);
  try {
    ahead.advance(0.5);
    FAIL("no exception at the script's end");
  } catch (const RecordingEnded& e) {
    CHECK(std::string(e.what()).find("the script ends at step 5") != std::string::npos);
  }
  CHECK_THROWS_AS(ahead.advance(0.5), RecordingEnded);  // and again: the source stays ended
  CHECK(eventually([&] { return log.destroyed == 1; }));  // the producer ended and let its source go
}

TEST_CASE("run-ahead traffic rethrows an error making the inner source", "[traffic]") {
  CHECK_THROWS_WITH(RunAhead([]() -> std::unique_ptr<TrafficSource> { throw core::Error("traffic", "no SUMO here"); }, 4),
                    Catch::Contains("no SUMO here"));
  Scripted::Log log;
  CHECK_THROWS_WITH(RunAhead([&] { return std::make_unique<Scripted>(log); }, 4,
                             [](TrafficSource&) { throw core::Error("traffic", "no deck"); }),
                    Catch::Contains("no deck"));
  CHECK(log.destroyed == 1);
  CHECK(log.gone.load() == log.made.load());
  CHECK_THROWS_WITH(RunAhead([&] { return std::make_unique<Scripted>(log); }, 0), Catch::Contains("at least 1 step"));
}

TEST_CASE("run-ahead traffic ends cleanly with a full queue, its source destroyed on the producer thread", "[traffic]") {
  Scripted::Log log;
  {
    RunAhead ahead([&] { return std::make_unique<Scripted>(log); }, 2);
    REQUIRE(eventually([&] { return ahead.queued() == 2; }));
    ahead.advance(0.5);
  }
  CHECK(log.destroyed == 1);
  CHECK(log.gone.load() == log.made.load());
  CHECK(log.gone.load() != std::this_thread::get_id());
  {
    RunAhead fresh([&] { return std::make_unique<Scripted>(log); }, 2);  // destroyed at once, mid-production
  }
  CHECK(log.destroyed == 2);
}

TEST_CASE("run-ahead is wanted for SUMO with a core free, never with SUMO in the loop", "[traffic]") {
  config::TrafficConfig cfg;
  cfg.run_ahead = config::RunAheadMode::On;
  CHECK(runAheadWanted(cfg));
  cfg.gui = true;
  CHECK_FALSE(runAheadWanted(cfg));
  cfg.gui = false;
  cfg.fcd_output = "out.fcd.xml";
  CHECK_FALSE(runAheadWanted(cfg));
  cfg.fcd_output.clear();
  for (auto b : {config::TrafficBackend::None, config::TrafficBackend::Fcd}) {
    cfg.backend = b;
    CHECK_FALSE(runAheadWanted(cfg));
  }
  cfg.backend = config::TrafficBackend::Traci;
  CHECK(runAheadWanted(cfg));
  cfg.run_ahead = config::RunAheadMode::Off;
  CHECK_FALSE(runAheadWanted(cfg));

  cfg.run_ahead = config::RunAheadMode::Auto;
  const unsigned cores = std::thread::hardware_concurrency();
  ::setenv("OMPI_COMM_WORLD_LOCAL_SIZE", std::to_string(cores).c_str(), 1);  // every core has its rank
  CHECK_FALSE(runAheadWanted(cfg));
  ::setenv("OMPI_COMM_WORLD_LOCAL_SIZE", "1", 1);
  CHECK(runAheadWanted(cfg) == (cores > 1));
  ::unsetenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  ::setenv("MPI_LOCALNRANKS", std::to_string(cores + 1).c_str(), 1);
  CHECK_FALSE(runAheadWanted(cfg));
  ::unsetenv("MPI_LOCALNRANKS");
}

TEST_CASE("run-ahead traffic reaches a step the env waits for in one advance, past a full queue", "[traffic]") {
  Scripted::Log seqLog, aheadLog;
  Scripted sequential(seqLog);
  RunAhead ahead([&] { return std::make_unique<Scripted>(aheadLog); }, 2);
  for (double dt : {4.0, 10.0, 0.5, 4.0}) {  // 20 steps: more than the queue holds
    sequential.advance(dt);
    ahead.advance(dt);
    CHECK(ahead.time() == sequential.time());
    CHECK(sameFootprints(ahead.footprints(), sequential.footprints()));
  }
  REQUIRE(eventually([&] { return ahead.queued() == 2; }));
  CHECK(aheadLog.steps == 37 + 2);
  CHECK(aheadLog.calls < aheadLog.steps);  // a wait for step 8 or 28 is one advance, not one a step
}
