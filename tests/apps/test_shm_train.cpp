// shm_train as a user runs it: a tiny training run on the shipped bridge without traffic writes the
// policy, the learning curve and a checkpoint; a run stopped half-way and resumed ends with the same
// policy bytes and curve as an uninterrupted one, whether it was stopped by --stop-after, by SIGTERM or
// killed before its first checkpoint; bad input exits 2 with one line naming it.

#include <catch2/catch.hpp>

#include "run_tool.hpp"

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using shm::test::Result;

Result run(const std::string& args) { return shm::test::runTool(SHM_TRAIN, args); }
fs::path scratch(const std::string& name) { return shm::test::scratch("shm_train", name); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// A curve row without its last column (steps per second, the one timing figure).
std::string withoutTiming(const std::string& row) { return row.substr(0, row.rfind(',')); }

/// A small, fast setting: no traffic, a coarse camera (small texture), a tiny network and buffer.
fs::path tinyConfig(const fs::path& dir) {
  const fs::path p = dir / "tiny.yaml";
  std::ofstream(p) << "traffic:\n  backend: none\n  density: none\n"
                      "camera:\n  frame_px: 64\n"
                      "cracks:\n  count: 2\n"
                      "env:\n  max_steps: 150\n"
                      "ppo:\n  hidden: [16, 16]\n  buffer: 64\n  minibatch: 32\n  epochs: 2\n";
  return p;
}

/// Starts `shm_train --quiet args` in the background, sends it SIGTERM once `curve` has `rows` lines
/// (the trainer is then past its setup), and returns its exit code and stderr.
Result terminateAfterRows(const std::string& args, const fs::path& curve, int rows) {
  const fs::path err = curve.parent_path().parent_path() / "term.err";
  const std::string script = std::string(SHM_TRAIN) + " --quiet " + args + " 2>" + err.string() + " >/dev/null & pid=$!; " +
                             "while [ \"$(cat " + curve.string() + " 2>/dev/null | wc -l)\" -lt " + std::to_string(rows) +
                             " ] && kill -0 $pid 2>/dev/null; do sleep 0.01; done; kill -TERM $pid; wait $pid; exit $?";
  const int status = std::system(("sh -c '" + script + "'").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

/// Checks that the runs in `a` and `b` ended with the same files (the curve's timing column aside).
void checkSameRun(const fs::path& a, const fs::path& b) {
  CHECK(slurp(a / "policy.shmnn") == slurp(b / "policy.shmnn"));
  CHECK(slurp(a / "checkpoint.shmnn") == slurp(b / "checkpoint.shmnn"));
  const std::vector<std::string> ca = lines(slurp(a / "learning_curve.csv"));
  const std::vector<std::string> cb = lines(slurp(b / "learning_curve.csv"));
  REQUIRE(cb.size() == ca.size());
  for (size_t i = 0; i < ca.size(); ++i) CHECK(withoutTiming(ca[i]) == withoutTiming(cb[i]));
  CHECK(slurp(a / "eval.csv") == slurp(b / "eval.csv"));
  CHECK(slurp(a / "train_args.txt") == slurp(b / "train_args.txt"));
}

}  // namespace

TEST_CASE("a tiny training run writes policy, learning curve, evaluations and a checkpoint", "[apps][train]") {
  const fs::path dir = scratch("fresh");
  const fs::path out = dir / "run";
  Result r = run("--config " + tinyConfig(dir).string() + " --steps 256 --eval-every 128 --eval-episodes 1 --out " +
                 out.string());
  INFO(r.err);
  REQUIRE(r.code == 0);
  for (const char* f : {"policy.shmnn", "checkpoint.shmnn", "learning_curve.csv", "eval.csv", "train_args.txt"})
    CHECK(fs::is_regular_file(out / f));
  const std::vector<std::string> curve = lines(slurp(out / "learning_curve.csv"));
  REQUIRE(curve.size() == 5);  // header + 256 / 64 updates
  CHECK(curve[0].rfind("update,steps,mean_reward,mean_length,mean_completion_time_s,", 0) == 0);
  CHECK(curve[4].rfind("4,256,", 0) == 0);
  CHECK(lines(slurp(out / "eval.csv")).size() == 3);  // header + evaluations at 128 and 256 steps
  CHECK(!fs::exists(out / "checkpoint.shmnn.tmp"));

  // The same directory again without --resume would overwrite a run: refused.
  Result again = run("--config " + tinyConfig(dir).string() + " --steps 256 --out " + out.string());
  CHECK(again.code == 2);
  CHECK(again.err.find("--resume") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a stopped and resumed run ends like an uninterrupted one", "[apps][train]") {
  const fs::path dir = scratch("resume");
  const std::string common = "--config " + tinyConfig(dir).string() + " --steps 320 --seed 7 --checkpoint-every 64 "
                             "--eval-every 192 --eval-episodes 1";
  const fs::path whole = dir / "whole", parts = dir / "parts";
  Result a = run(common + " --out " + whole.string());
  INFO(a.err);
  REQUIRE(a.code == 0);

  Result b1 = run(common + " --stop-after 128 --out " + parts.string());
  INFO(b1.err);
  REQUIRE(b1.code == 0);
  REQUIRE(fs::is_regular_file(parts / "checkpoint.shmnn"));
  CHECK(lines(slurp(parts / "learning_curve.csv")).size() == 3);  // stopped after 2 updates
  // A bare --resume takes the stored settings; a second stop and resume on top.
  Result b2 = run("--resume " + parts.string() + " --stop-after 64");
  INFO(b2.err);
  REQUIRE(b2.code == 0);
  Result b3 = run("--resume " + parts.string());
  INFO(b3.err);
  REQUIRE(b3.code == 0);

  CHECK(slurp(whole / "policy.shmnn") == slurp(parts / "policy.shmnn"));
  CHECK(slurp(whole / "checkpoint.shmnn") == slurp(parts / "checkpoint.shmnn"));
  const std::vector<std::string> ca = lines(slurp(whole / "learning_curve.csv"));
  const std::vector<std::string> cb = lines(slurp(parts / "learning_curve.csv"));
  REQUIRE(ca.size() == 6);
  REQUIRE(cb.size() == ca.size());
  for (size_t i = 0; i < ca.size(); ++i) CHECK(withoutTiming(ca[i]) == withoutTiming(cb[i]));
  CHECK(slurp(whole / "eval.csv") == slurp(parts / "eval.csv"));

  // Resuming with other settings is refused, naming the stored ones.
  Result other = run("--resume " + parts.string() + " --seed 8 --steps 320");
  CHECK(other.code == 2);
  CHECK(other.err.find("was trained with") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a run killed before its first checkpoint is started again by --resume", "[apps][train]") {
  const fs::path dir = scratch("restart");
  const std::string common = "--config " + tinyConfig(dir).string() + " --steps 192 --seed 3 --eval-episodes 1";
  const fs::path whole = dir / "whole", killed = dir / "killed";
  Result a = run(common + " --out " + whole.string());
  INFO(a.err);
  REQUIRE(a.code == 0);
  Result b = run(common + " --out " + killed.string());
  REQUIRE(b.code == 0);
  // What kill -9 after two updates leaves when the first checkpoint was not due yet.
  fs::remove(killed / "checkpoint.shmnn");
  fs::remove(killed / "policy.shmnn");
  const std::vector<std::string> curve = lines(slurp(killed / "learning_curve.csv"));
  std::ofstream(killed / "learning_curve.csv", std::ios::trunc) << curve[0] << "\n" << curve[1] << "\n" << curve[2] << "\n";

  Result again = run("--resume " + killed.string());
  INFO(again.err);
  REQUIRE(again.code == 0);
  CHECK(again.err.find("no checkpoint in '" + killed.string() + "' yet: starting the run again") != std::string::npos);
  checkSameRun(whole, killed);
  fs::remove_all(dir);
}

TEST_CASE("SIGTERM stops with a checkpoint the run resumes from, bit for bit", "[apps][train]") {
  const fs::path dir = scratch("sigterm");
  const std::string common = "--config " + tinyConfig(dir).string() + " --steps 640000 --seed 5 --eval-every 256 "
                             "--eval-episodes 1";
  const fs::path whole = dir / "whole", parts = dir / "parts";
  Result t = terminateAfterRows(common + " --out " + parts.string(), parts / "learning_curve.csv", 3);
  INFO(t.err);
  REQUIRE(t.code == 128 + SIGTERM);
  CHECK(t.err.find("stopped at step") != std::string::npos);
  REQUIRE(fs::is_regular_file(parts / "checkpoint.shmnn"));
  const long done = long(lines(slurp(parts / "learning_curve.csv")).size()) - 1;  // updates the checkpoint holds
  REQUIRE(done >= 2);

  // Three updates more after the resume, against a run stopped there without interruption.
  Result r = run("--resume " + parts.string() + " --stop-after 192");
  INFO(r.err);
  REQUIRE(r.code == 0);
  Result a = run(common + " --stop-after " + std::to_string(64 * (done + 3)) + " --out " + whole.string());
  INFO(a.err);
  REQUIRE(a.code == 0);
  checkSameRun(whole, parts);
  fs::remove_all(dir);
}

TEST_CASE("bad input fails with one line naming it, exit 2", "[apps][train]") {
  const fs::path dir = scratch("bad");
  const fs::path out = dir / "out";
  const std::string tiny = "--config " + tinyConfig(dir).string();
  std::ofstream(dir / "unknown.yaml") << "ppo:\n  epoch: 3\n";
  std::ofstream(dir / "not_a_net.xml") << "<routes><vehicle id='a'/></routes>\n";
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {tiny + " --out " + out.string(), "--steps"},
      {tiny + " --steps 0 --out " + out.string(), "--steps: '0' must be an integer >= 1"},
      {tiny + " --steps ten --out " + out.string(), "--steps: 'ten'"},
      {tiny + " --steps 64", "--out"},
      {tiny + " --steps 64 --density rush --out " + out.string(), "--density"},
      {tiny + " --steps 64 --detector sobel --out " + out.string(), "--detector"},
      {tiny + " --steps 64 --cars -3 --out " + out.string(), "--cars"},
      {tiny + " --steps 64 --traffic live --out " + out.string(), "--traffic: 'live'"},
      {tiny + " --steps 64 --traffic-record 0 --out " + out.string(), "--traffic-record"},
      {tiny + " --steps 64 --traffic continuing --out " + out.string(), "--eval-episodes 0"},
      {tiny + " --steps 64 --set ppo.epochs --out " + out.string(), "--set: 'ppo.epochs' must be KEY=VALUE"},
      {tiny + " --steps 64 --set ppo.clip=-1 --out " + out.string(), "ppo.clip"},
      {tiny + " --steps 64 --eval-episodes -1 --out " + out.string(), "--eval-episodes"},
      {tiny + " --steps 64 --checkpoint-every x --out " + out.string(), "--checkpoint-every"},
      {tiny + " --steps 64 --checkpoint-every-s -5 --out " + out.string(), "--checkpoint-every-s: '-5'"},
      {tiny + " --steps 64 --checkpoint-every-s inf --out " + out.string(), "--checkpoint-every-s: 'inf'"},
      // Past validation, an allocation the machine cannot make: still one line and exit 2.
      {tiny + " --steps 64 --set ppo.buffer=2000000000 --out " + out.string(), "out of memory"},
      {tiny + " --steps 64 --net " + (dir / "missing.net.xml").string() + " --out " + out.string(), "missing.net.xml"},
      {tiny + " --steps 64 --net " + (dir / "not_a_net.xml").string() + " --out " + out.string(), "not_a_net.xml"},
      {"--config " + (dir / "missing.yaml").string() + " --steps 64 --out " + out.string(), "--config: cannot read"},
      {"--config " + (dir / "unknown.yaml").string() + " --steps 64 --out " + out.string(), "unknown key"},
      {"--resume " + (dir / "nothing").string(), "--resume"},
      {tiny + " --steps 64 --out " + out.string() + " --resume " + (dir / "elsewhere").string(), "--out"},
      {tiny + " --steps 64 --no-such-flag --out " + out.string(), "--no-such-flag"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    Result r = run(c.args);
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.rfind("shm_train: ", 0) == 0);
  }
  CHECK(!fs::exists(out / "checkpoint.shmnn"));
  fs::remove_all(dir);
}
