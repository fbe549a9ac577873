#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "nn/models.hpp"
#include "nn/param_file.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace shm::nn;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("shm_nn_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// Expects loading `file` into `net` to fail with a one-line "model" error naming the file and
// containing `what`, and the network to keep its weights.
void expectLoadError(const fs::path& file, Sequential<float>& net, const std::string& what) {
  const Vec<float> before = net.flatParams();
  try {
    loadParams(file.string(), net);
    FAIL("no error for " << what);
  } catch (const shm::core::Error& e) {
    const std::string msg = e.what();
    CHECK(e.where() == "model");
    CHECK(msg.find("'" + file.string() + "'") != std::string::npos);
    CHECK(msg.find(what) != std::string::npos);
    CHECK(msg.find('\n') == std::string::npos);
  }
  CHECK(net.flatParams() == before);
}

Sequential<float> mlp(int seed, int hidden = 16) {
  shm::core::Rng rng{std::uint64_t(seed)};
  return makeMlp<float>(6, {hidden, hidden}, 3, 0.01, rng);
}

}  // namespace

TEST_CASE("parameter file round trip restores weights bitwise and leaves no temporary files", "[nn]") {
  const fs::path dir = tempDir("roundtrip");
  shm::core::Rng rng(71), rng2(72);
  Sequential<float> a = makeCrackNet(32, 1, rng), b = makeCrackNet(32, 1, rng2);
  REQUIRE(a.flatParams() != b.flatParams());
  const std::string file = (dir / "crack.shmnn").string();
  saveParams(file, a);
  saveParams(file, a);  // overwriting an existing file goes through the same rename
  loadParams(file, b);
  CHECK(b.flatParams() == a.flatParams());
  const Mat<float> x = Mat<float>::Random(32 * 32, 3);
  CHECK(b.predict(x) == a.predict(x));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.is_regular_file();
  CHECK(entries == 1);
  fs::remove_all(dir);
}

TEST_CASE("checkpoints carry Adam state, several networks and caller bytes", "[nn]") {
  const fs::path dir = tempDir("ckpt");
  Sequential<float> actor = mlp(1), critic = mlp(2);
  AdamState<float> s;
  s.step = 42;
  s.m = Vec<float>::LinSpaced(actor.numParams() + critic.numParams(), -1, 1);
  s.v = s.m.cwiseAbs();
  const std::string file = (dir / "ckpt.shmnn").string();
  saveModel<float>(file, {&actor, &critic}, &s, std::string("rng\0state", 9));
  Sequential<float> a2 = mlp(3), c2 = mlp(4);
  AdamState<float> s2;
  std::string extra;
  loadModel<float>(file, {&a2, &c2}, &s2, &extra);
  CHECK(a2.flatParams() == actor.flatParams());
  CHECK(c2.flatParams() == critic.flatParams());
  CHECK(s2.step == 42);
  CHECK(s2.m == s.m);
  CHECK(s2.v == s.v);
  CHECK(extra == std::string("rng\0state", 9));
  // A checkpoint also serves as a model file for the same networks...
  Sequential<float> a3 = mlp(5), c3 = mlp(6);
  loadModel<float>(file, {&a3, &c3});
  CHECK(a3.flatParams() == actor.flatParams());
  // ...but a model file is no checkpoint.
  const std::string model = (dir / "model.shmnn").string();
  saveParams(model, actor);
  Adam<float> opt;
  CHECK_THROWS_WITH(loadCheckpoint(model, a3, opt), Catch::Contains("no optimiser state"));
  // The single-network helpers round trip too.
  Adam<float> o1;
  o1.setState(AdamState<float>{7, Vec<float>::Ones(actor.numParams()), Vec<float>::Ones(actor.numParams())});
  saveCheckpoint(model, actor, o1);
  loadCheckpoint(model, a3, opt);
  CHECK(opt.state().step == 7);
  fs::remove_all(dir);
}

TEST_CASE("a double network's file loads into a float network", "[nn]") {
  const fs::path dir = tempDir("scalar");
  shm::core::Rng rng(73);
  Sequential<double> d = makeMlp<double>(6, {16, 16}, 3, 0.01, rng);
  const std::string file = (dir / "d.shmnn").string();
  saveParams(file, d);
  Sequential<float> f = mlp(9);
  loadParams(file, f);
  CHECK(f.flatParams() == d.flatParams().cast<float>());
  fs::remove_all(dir);
}

TEST_CASE("every kind of bad parameter file gives a one-line model error naming it", "[nn]") {
  const fs::path dir = tempDir("corrupt");
  Sequential<float> net = mlp(10), other = mlp(11);
  const fs::path good = dir / "good.shmnn";
  saveParams(good.string(), net);
  const std::string bytes = slurp(good);

  expectLoadError(dir / "missing.shmnn", other, "No such file or directory");

  std::string b = bytes;
  b[0] = 'X';
  spit(dir / "magic.shmnn", b);
  expectLoadError(dir / "magic.shmnn", other, "bad magic");
  spit(dir / "short.shmnn", "SHM");
  expectLoadError(dir / "short.shmnn", other, "bad magic");

  b = bytes;
  b[5] = 9;  // version field follows the 5-byte magic
  spit(dir / "version.shmnn", b);
  expectLoadError(dir / "version.shmnn", other, "unsupported version 9");

  for (std::size_t cut : {std::size_t(12), std::size_t(60), bytes.size() / 2, bytes.size() - 3}) {
    spit(dir / "trunc.shmnn", bytes.substr(0, cut));
    expectLoadError(dir / "trunc.shmnn", other, "truncated");
  }

  b = bytes;
  b[b.size() - 20] ^= 0x10;  // a payload bit
  spit(dir / "flip.shmnn", b);
  expectLoadError(dir / "flip.shmnn", other, "checksum mismatch");

  spit(dir / "trailing.shmnn", bytes + "junk");
  expectLoadError(dir / "trailing.shmnn", other, "unexpected bytes");

  Sequential<float> wider = mlp(12, 32);
  expectLoadError(good, wider, "architecture mismatch: network 0: layer 0 is dense(16) 6x1x1 -> 16x1x1 in the file");
  shm::core::Rng rng(74);
  Sequential<float> cnn = makeCrackNet(32, 1, rng);
  expectLoadError(good, cnn, "input 6x1x1 in the file, 1x32x32 expected");
  fs::remove_all(dir);
}

TEST_CASE("fnv1a matches the published test vectors", "[nn]") {
  CHECK(fnv1a("", 0) == 0xcbf29ce484222325ULL);
  CHECK(fnv1a("a", 1) == 0xaf63dc4c8601ec8cULL);
  CHECK(fnv1a("foobar", 6) == 0x85944171f73967e8ULL);
}
