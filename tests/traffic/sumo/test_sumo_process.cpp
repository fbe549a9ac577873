#include "traffic/sumo/sumo_process.hpp"

#include "core/error.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

using shm::traffic::sumo::freeLoopbackPort;
using shm::traffic::sumo::SumoProcess;

namespace {

bool alive(pid_t pid) { return kill(pid, 0) == 0; }

std::optional<std::string> endedWithin(SumoProcess& p, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (auto how = p.ended()) return how;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("a child that ends is seen with its status and its last error line", "[traffic]") {
  // The port argument arrives last, as SUMO gets it.
  SumoProcess p({"/bin/sh", "-c", "echo 'Loading net... '; echo 'Error: Could not open net.' >&2; "
                                  "echo 'Quitting (on error).'; exit 3", "sh"},
                4242);
  const auto how = endedWithin(p, 10.0);
  REQUIRE(how);
  CHECK(*how == "exit status 3");
  CHECK(p.lastError() == "Could not open net.");
}

TEST_CASE("without an Error line the last line of output explains the end", "[traffic]") {
  SumoProcess p({"/bin/sh", "-c", "echo \"port $1 $2\"; kill -9 $$", "sh"}, 4243);
  const auto how = endedWithin(p, 10.0);
  REQUIRE(how);
  CHECK(*how == "signal 9");
  CHECK(p.lastError() == "port --remote-port 4243");
}

TEST_CASE("a child that does not end is killed: by stop, by the destructor", "[traffic]") {
  pid_t pid = -1;
  {
    SumoProcess p({"/bin/sh", "-c", "trap '' TERM INT HUP; while :; do sleep 1; done", "sh"}, 4244);
    pid = p.pid();
    CHECK_FALSE(p.ended());
    p.stop(0.1);
    CHECK(*p.ended() == "signal 9");
    CHECK_FALSE(alive(pid));
  }
  {
    SumoProcess p({"/bin/sh", "-c", "while :; do sleep 1; done", "sh"}, 4245);
    pid = p.pid();
    CHECK(alive(pid));
  }
  CHECK_FALSE(alive(pid));  // reaped, not a zombie
}

TEST_CASE("a binary that is not there is one error naming it", "[traffic]") {
  CHECK_THROWS_WITH(SumoProcess({"no-such-sumo-binary"}, 4246),
                    Catch::Contains("cannot start no-such-sumo-binary: No such file or directory"));
}

TEST_CASE("the free loopback port is a usable port number", "[traffic]") {
  const int port = freeLoopbackPort();
  CHECK(port > 0);
  CHECK(port < 65536);
}
