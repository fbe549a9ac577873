#include "core/progress.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

using shm::core::Progress;
using namespace std::chrono_literals;

namespace {

/// What a progress line wrote to a log, with the time it is told.
struct Log {
  std::chrono::steady_clock::time_point now{};
  std::FILE* file = std::tmpfile();
  ~Log() { std::fclose(file); }
  Progress::Clock clock() {
    return [this] { return now; };
  }
  std::string text() {
    std::fflush(file);
    std::string out;
    std::rewind(file);
    for (int c; (c = std::fgetc(file)) != EOF;) out += char(c);
    return out;
  }
  long lines() {
    const std::string t = text();
    return long(std::count(t.begin(), t.end(), '\n'));
  }
};

}  // namespace

TEST_CASE("in a log a line comes every 10 %, or after a minute without one", "[core]") {
  Log log;
  Progress p("survey", 100.0, false, log.file, false, log.clock());
  p.update(5.0);
  CHECK(log.lines() == 0);  // the first second is silent
  log.now += 2s;
  p.update(5.0);
  CHECK(log.lines() == 1);
  log.now += 30s;
  p.update(6.0);
  CHECK(log.lines() == 1);  // same decile, under a minute
  log.now += 31s;
  p.update(7.0);
  CHECK(log.lines() == 2);  // a minute since the last line: it is still moving
  CHECK(log.text().find("survey [#.......................]   7%") != std::string::npos);
  log.now += 1s;
  p.update(12.0);
  CHECK(log.lines() == 3);  // a new decile
  p.update(100.0);
  CHECK(log.lines() == 4);
}

TEST_CASE("quiet progress and work without a total write nothing", "[core]") {
  Log log;
  Progress quiet("x", 10.0, true, log.file, false, log.clock());
  Progress none("y", 0.0, false, log.file, false, log.clock());
  log.now += 5min;
  quiet.update(10.0);
  none.update(10.0);
  CHECK(log.text().empty());
}
