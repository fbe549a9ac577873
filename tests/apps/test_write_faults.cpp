// A full disk at every output site, in turn: each tool runs once to count its writes to files
// (tests/apps/write_fault.cpp, loaded with LD_PRELOAD), then again with the k-th write and every one
// after it failing with ENOSPC, for a spread of k over all of them. Every such run must end with
// exit 2 and one line on stderr naming the file, and leave no partial output: no --out, no staging
// folder, no video.

#include <catch2/catch.hpp>

#include "run_tool.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using shm::test::Result;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string faulty(const std::string& tool, const std::string& env) {
  return "env LD_PRELOAD=" SHM_WRITE_FAULT " " + env + " " + tool;
}

/// The counted writes of a clean run of `tool args` (which must succeed).
long countWrites(const std::string& tool, const std::string& args, const fs::path& scratch) {
  const fs::path count = scratch / "count";
  const Result r = shm::test::runTool(faulty(tool, "SHM_FAULT_COUNT=" + count.string()), args);
  INFO(r.err);
  REQUIRE(r.code == 0);
  return std::stol(slurp(count));
}

/// The writes to fail: the first 8, then 8 spread evenly up to the last.
std::vector<long> faultPoints(long writes) {
  std::set<long> k;
  for (long i = 1; i <= std::min(writes, 8L); ++i) k.insert(i);
  for (long i = 1; i <= 8; ++i) k.insert(std::max(1L, writes * i / 8));
  return {k.begin(), k.end()};
}

/// What a failed run may leave: nothing, or (a training run) a folder with a checkpoint to resume from.
using Leftover = std::function<bool(const fs::path&)>;

/// Runs `tool args` failing each fault point in turn: `keep` names the test's own files in
/// `scratch`, and anything else there after a failed run must be an allowed `leftover`.
void failEachWrite(const std::string& tool, const std::string& args, const fs::path& scratch,
                   const std::set<std::string>& keep, const Leftover& leftover = [](const fs::path&) { return false; }) {
  const long writes = countWrites(tool, args, scratch);
  REQUIRE(writes > 0);
  auto clean = [&](bool check) {
    for (const fs::path& p : fs::directory_iterator(scratch)) {
      if (keep.count(p.filename().string())) continue;
      INFO(p);
      if (check) CHECK(leftover(p));
      fs::remove_all(p);
    }
  };
  clean(false);
  for (long k : faultPoints(writes)) {
    const Result r = shm::test::runTool(faulty(tool, "SHM_FAULT_AT=" + std::to_string(k)), args);
    INFO("write " << k << " of " << writes << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(scratch.string()) != std::string::npos);  // the line names the file that failed
    clean(true);
  }
}

fs::path noTraffic(const fs::path& dir) {
  const fs::path p = dir / "none.yaml";
  std::ofstream(p) << "traffic:\n  backend: none\n  density: none\n"
                      "camera:\n  frame_px: 64\n";
  return p;
}

}  // namespace

TEST_CASE("shm_cosim: a full disk at any write leaves no --out and says so in one line", "[apps]") {
  const fs::path dir = shm::test::scratch("faults", "cosim");
  const std::string cfg = noTraffic(dir).string();
  failEachWrite(SHM_COSIM, "--config " + cfg + " --policy lawnmower --cracks 2 --episodes 1 --out " + (dir / "out").string(),
                dir, {"none.yaml", "count"});
  fs::remove_all(dir);
}

TEST_CASE("shm_cosim --record: a full disk never leaves a video cut short", "[apps]") {
  const fs::path dir = shm::test::scratch("faults", "record");
  const std::string cfg = noTraffic(dir).string();
  failEachWrite(SHM_COSIM, "--config " + cfg + " --policy lawnmower --cracks 1 --episodes 1 --record " +
                               (dir / "v.mp4").string() + " --out " + (dir / "out").string(),
                dir, {"none.yaml", "count"});
  fs::remove_all(dir);
}

TEST_CASE("shm_report: a full disk at any write leaves no --out", "[apps]") {
  const fs::path dir = shm::test::scratch("faults", "report");
  const std::string cfg = noTraffic(dir).string();
  const Result cells = shm::test::runTool(SHM_COSIM, "--config " + cfg + " --policy lawnmower --cracks 1 --episodes 1 --out " +
                                                         (dir / "cells").string());
  REQUIRE(cells.code == 0);
  // shm_report prints no progress, so it has no --quiet: the shell drops the one runTool adds.
  failEachWrite("sh -c 'shift; exec " SHM_REPORT " \"$@\"' sh", "--cells " + (dir / "cells").string() + " --out " + (dir / "report").string(), dir,
                {"none.yaml", "count", "cells"});
  fs::remove_all(dir);
}

TEST_CASE("shm_train: a full disk leaves no half-written run folder", "[apps]") {
  const fs::path dir = shm::test::scratch("faults", "train");
  const fs::path cfg = dir / "tiny.yaml";
  std::ofstream(cfg) << "traffic:\n  backend: none\n  density: none\ncamera:\n  frame_px: 64\ncracks:\n  count: 2\n"
                        "env:\n  max_steps: 100\nppo:\n  hidden: [8, 8]\n  buffer: 32\n  minibatch: 16\n  epochs: 1\n";
  // A run that failed after a checkpoint keeps it: hours of training are not thrown away.
  failEachWrite(SHM_TRAIN, "--config " + cfg.string() + " --steps 32 --eval-episodes 0 --out " + (dir / "run").string(),
                dir, {"tiny.yaml", "count"}, [](const fs::path& p) { return fs::exists(p / "checkpoint.shmnn"); });
  fs::remove_all(dir);
}

TEST_CASE("shm_train_cnn --make-dataset: a full disk leaves no partial data set", "[apps]") {
  const fs::path dir = shm::test::scratch("faults", "dataset");
  failEachWrite(SHM_TRAIN_CNN, "--make-dataset " + (dir / "set").string() + " --images 4 --seed 3", dir, {"count"});
  fs::remove_all(dir);
}

TEST_CASE("shm_detect: results that cannot be written to stdout are exit 2, not silence", "[apps]") {
  const fs::path dir = shm::test::scratch("faults", "detect");
  REQUIRE(shm::test::runTool(SHM_TRAIN_CNN, "--make-dataset " + (dir / "set").string() + " --images 4 --seed 3").code == 0);
  // stdout to a file the injector fails, and to /dev/full: both a full disk.
  const std::string args = "--dataset " + (dir / "set").string();
  const Result full = shm::test::runTool("sh -c '" SHM_DETECT " \"$@\" >/dev/full' sh", args);
  CHECK(full.code == 2);
  CHECK(full.err.find("stdout: cannot write the results") != std::string::npos);
  const Result r = shm::test::runTool(
      "sh -c 'env LD_PRELOAD=" SHM_WRITE_FAULT " SHM_FAULT_AT=1 " SHM_DETECT " \"$@\" >" + (dir / "o.json").string() + "' sh", args);
  CHECK(r.code == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  fs::remove_all(dir);
}
