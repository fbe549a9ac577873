// What every tool does with its failures (apps/cli.hpp): the exit code and one line per kind.

#include <catch2/catch.hpp>

#include "cli.hpp"
#include "core/error.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace {

struct Ended {
  int code;
  std::string err;  ///< what the tool printed on stderr
};

/// Runs apps::guard around `body` with stderr captured in a file.
Ended guarded(const std::function<int()>& body, bool speak = true) {
  const std::string path = "/tmp/shm_test_cli_" + std::to_string(getpid());
  std::fflush(stderr);
  const int saved = dup(2);
  FILE* f = std::fopen(path.c_str(), "w");
  dup2(fileno(f), 2);
  const int code = shm::apps::guard("tool", body, speak);
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  std::fclose(f);
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  std::remove(path.c_str());
  return {code, text.str()};
}

}  // namespace

TEST_CASE("bad input and failed backends end as one line and exit 2", "[apps]") {
  Ended e = guarded([]() -> int { throw shm::core::Error("--net", "cannot read 'x'"); });
  CHECK(e.code == 2);
  CHECK(e.err == "tool: --net: cannot read 'x'\n");
  e = guarded([]() -> int { throw std::runtime_error("connection closed by SUMO\nat step 12\n"); });
  CHECK(e.code == 2);
  CHECK(e.err == "tool: connection closed by SUMO at step 12\n");
  e = guarded([]() -> int { throw std::bad_alloc(); });
  CHECK(e.code == 2);
  CHECK_THAT(e.err, Catch::Matchers::StartsWith("tool: out of memory"));
  CHECK(guarded([] { return 0; }).code == 0);
}

TEST_CASE("internal faults end as one line asking for a report and exit 3", "[apps]") {
  Ended e = guarded([]() -> int { throw std::out_of_range("vector index 7"); });
  CHECK(e.code == 3);
  CHECK_THAT(e.err, Catch::Matchers::StartsWith("tool: internal fault: vector index 7 (please report it"));
  e = guarded([]() -> int { throw 42; });
  CHECK(e.code == 3);
  CHECK_THAT(e.err, Catch::Matchers::Contains("internal fault"));
}

TEST_CASE("a rank that does not speak keeps the exit code and prints nothing", "[apps]") {
  Ended e = guarded([]() -> int { throw shm::core::Error("config", "bad"); }, false);
  CHECK(e.code == 2);
  CHECK(e.err.empty());
}

TEST_CASE("under mpirun rank 0 alone says a bad flag; a rank that fails alone still says its failure", "[apps]") {
  const auto parsed = [] {
    CLI::App app{"tool"};
    char name[] = "tool", flag[] = "--no-such-flag";
    char* argv[] = {name, flag};
    return guarded([&] { return shm::apps::parse(app, 2, argv, "tool").value_or(0); });
  };
  for (const char* var : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    ::setenv(var, "1", 1);
    Ended e = parsed();
    CHECK(e.code == 2);
    CHECK(e.err.empty());
    // Past the command line the tool decides (shm_train: a rank failing alone speaks for itself).
    CHECK(guarded([]() -> int { throw shm::core::Error("traffic", "SUMO died"); }).err == "tool: traffic: SUMO died\n");
    ::setenv(var, "0", 1);
    e = parsed();
    CHECK(e.code == 2);
    CHECK_THAT(e.err, Catch::Matchers::StartsWith("tool: "));
    CHECK_THAT(e.err, Catch::Matchers::Contains("--no-such-flag"));
    ::unsetenv(var);
  }
}

TEST_CASE("a message past 2000 bytes is cut, with its size", "[apps]") {
  const Ended e = guarded([]() -> int { throw shm::core::Error("config", std::string(50000, 'x')); });
  CHECK(e.code == 2);
  CHECK(e.err.size() < 2100);
  CHECK_THAT(e.err, Catch::Matchers::EndsWith("... (50008 bytes)\n"));
}
