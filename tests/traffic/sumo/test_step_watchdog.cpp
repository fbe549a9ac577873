#include "traffic/sumo/step_watchdog.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

using shm::traffic::sumo::hangMessage;
using shm::traffic::sumo::StepWatchdog;

namespace {

int g_marker = -1;  ///< write end of a pipe the child's at_quick_exit handler writes to

extern "C" void markQuickExit() {
  const char m = 'q';
  (void)!write(g_marker, &m, 1);
}

struct Ended {
  int code = -1;    ///< exit code, -1 when ended by a signal
  std::string err;  ///< what it wrote on stderr
  bool handlers = false;  ///< whether the at_quick_exit handlers ran
};

/// Runs `call` under a watchdog of `limit_s` in a child process (the watchdog ends the process).
template <class Fn>
Ended inChild(double limit_s, long steps, Fn call) {
  int err[2], mark[2];
  REQUIRE(pipe(err) == 0);
  REQUIRE(pipe(mark) == 0);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(err[1], STDERR_FILENO);
    close(err[0]);
    close(mark[0]);
    g_marker = mark[1];
    std::at_quick_exit(markQuickExit);
    {
      StepWatchdog w(limit_s);
      w.guard("libsumo", 7, 3.5, steps, call);
    }
    _exit(0);
  }
  close(err[1]);
  close(mark[1]);
  Ended e;
  char buf[512];
  for (ssize_t n; (n = read(err[0], buf, sizeof buf)) > 0;) e.err.append(buf, size_t(n));
  e.handlers = read(mark[0], buf, 1) == 1;
  close(err[0]);
  close(mark[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status)) e.code = WEXITSTATUS(status);
  return e;
}

}  // namespace

TEST_CASE("a hung SUMO call is named by client and step, or by start and route loading", "[traffic]") {
  CHECK(hangMessage("TraCI", 12, 6.0, 2.0, 2.0) ==
        "TraCI: SUMO step 12 (t = 6 s) gave no answer within 2 s (traffic.step_timeout_s: 2 s per step)");
  CHECK(hangMessage("libsumo", StepWatchdog::kStart, 0.0, 60.0, 60.0) ==
        "libsumo: SUMO gave no answer while starting within 60 s (traffic.step_timeout_s: 60 s per step)");
  CHECK(hangMessage("TraCI", StepWatchdog::kLoad, 0.0, 1.5, 1.5) ==
        "TraCI: SUMO gave no answer while loading the routes within 1.5 s (traffic.step_timeout_s: 1.5 s per step)");
}

TEST_CASE("the step watchdog ends a call past its limit with one line and exit 2, after at_quick_exit", "[traffic]") {
  const Ended hung = inChild(0.2, 1, [] { sleep(30); });
  CHECK(hung.code == 2);
  CHECK(hung.handlers);
  CHECK_THAT(hung.err, Catch::Matchers::Contains(
                           "traffic: libsumo: SUMO step 7 (t = 3.5 s) gave no answer within 0.2 s (traffic.step_timeout_s"));
  CHECK(std::count(hung.err.begin(), hung.err.end(), '\n') == 1);

  // A call of n steps may take n times the limit; one within it, or with no limit, returns.
  const Ended slow = inChild(0.2, 10, [] { usleep(600000); });
  CHECK(slow.code == 0);
  CHECK(slow.err.empty());
  const Ended unlimited = inChild(0.0, 1, [] { usleep(600000); });
  CHECK(unlimited.code == 0);
  CHECK_FALSE(unlimited.handlers);
}
