#pragma once
// A SUMO that stops answering (a hung sumo process behind TraCI, a libsumo step that never
// returns) cannot be unwound: the call blocks inside SUMO's library. The watchdog times each call
// the SUMO source makes from another thread; a call that takes longer than traffic.step_timeout_s
// (seconds per step asked) ends the process with one line naming the client and the step, and exit
// code 2, after std::at_quick_exit's handlers ran (those remove the run's staging folder).

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace shm::traffic::sumo {

/// What the watchdog prints for a call that gave no answer in `allowed_s`: "<client>: SUMO step
/// <step> (t = <t> s) gave no answer within <allowed> s (traffic.step_timeout_s: <limit> s per
/// step)", "while starting" / "while loading the routes" in place of the step for kStart / kLoad.
std::string hangMessage(const char* client, long step, double t_s, double allowed_s, double limit_s);

class StepWatchdog {
public:
  static constexpr long kStart = -1;  ///< `step` of the call that starts SUMO
  static constexpr long kLoad = -2;   ///< `step` of the call that loads the routes
  /// Steps' worth of time starting SUMO or loading the routes may take: SUMO reads the whole net
  /// then, tens of seconds for a large city.
  static constexpr long kLoadSteps = 10;

  /// `step_timeout_s` <= 0 or infinite: no limit, and no thread.
  explicit StepWatchdog(double step_timeout_s);
  ~StepWatchdog();
  StepWatchdog(const StepWatchdog&) = delete;
  StepWatchdog& operator=(const StepWatchdog&) = delete;

  /// Runs `fn`, a call of `client` ("libsumo", "TraCI") that asks SUMO for `steps` >= 1 steps
  /// ending at step `step` (time `t_s`), allowed `steps` times the step timeout.
  template <class Fn>
  void guard(const char* client, long step, double t_s, long steps, Fn&& fn) {
    arm(client, step, t_s, steps);
    struct Disarm {
      StepWatchdog& w;
      ~Disarm() { w.disarm(); }
    } disarm{*this};
    fn();
  }

private:
  void arm(const char* client, long step, double t_s, long steps);
  void disarm();
  void watch();

  double limit_s_;
  std::atomic<const char*> client_{nullptr};  ///< nullptr while no call is out
  std::atomic<long> step_{0};
  std::atomic<double> t_s_{0.0};
  std::atomic<double> allowed_s_{0.0};        ///< s the current call may take
  std::atomic<long long> started_ns_{0};      ///< steady clock at the call's start
  std::mutex mutex_;
  std::condition_variable stop_cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace shm::traffic::sumo
