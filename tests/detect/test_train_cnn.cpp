#include "core/error.hpp"
#include "detect/cnn.hpp"
#include "detect/train_cnn.hpp"
#include "nn/param_file.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

using namespace shm;

namespace {

// 32 tiles of 32 px: half carry a dark line at a random place and angle, half are plain noise.
detect::TileSet tinySet(std::uint64_t seed) {
  detect::TileSet t;
  t.tile_px = 32;
  core::Rng rng(seed);
  for (int i = 0; i < 32; ++i) {
    const bool crack = i % 2 == 0;
    std::vector<std::uint8_t> px(32 * 32);
    for (auto& v : px) v = std::uint8_t(140 + rng.index(20));
    if (crack) {
      const double a = rng.uniform(0, M_PI), cx = rng.uniform(10, 22), cy = rng.uniform(10, 22);
      for (double s = -14; s <= 14; s += 0.25) {
        const int c = int(cx + s * std::cos(a)), r = int(cy + s * std::sin(a));
        if (r >= 0 && r < 32 && c >= 0 && c < 32) px[size_t(r) * 32 + c] = 40;
      }
    }
    t.pixels.insert(t.pixels.end(), px.begin(), px.end());
    t.labels.push_back(crack ? 1 : 0);
  }
  return t;
}

}  // namespace

TEST_CASE("the crack net learns a tiny tile set to 100 %", "[detect]") {
  const detect::TileSet tiles = tinySet(3);
  detect::CnnTrainOptions o;
  o.tile_px = 32;
  o.epochs = 30;
  o.batch_size = 8;
  o.seed = 4;
  const auto net = detect::trainCrackNet(tiles, o);
  CHECK(detect::tileAccuracy(net, tiles) == 1.0);
  // Per class: every crack tile found, every clean tile called clean.
  const detect::Evaluation e = detect::tileEvaluation(net, tiles);
  const int cracks = int(std::count(tiles.labels.begin(), tiles.labels.end(), 1));
  CHECK(e.images == int(tiles.size()));
  CHECK(e.tp == cracks);
  CHECK(e.tn == int(tiles.size()) - cracks);
  CHECK(e.negative_recall == 1.0);
}

TEST_CASE("tile scores count an untrained net's calls per class", "[detect]") {
  const detect::TileSet tiles = tinySet(3);
  core::Rng rng(9);
  const auto net = nn::makeCrackNet(detect::crackNetConfig(32), rng);
  const detect::Evaluation e = detect::tileEvaluation(net, tiles);
  CHECK(e.tp + e.fn == int(std::count(tiles.labels.begin(), tiles.labels.end(), 1)));
  CHECK(e.tn + e.fp == int(std::count(tiles.labels.begin(), tiles.labels.end(), 0)));
  CHECK(e.accuracy == Approx(detect::tileAccuracy(net, tiles)));
}

TEST_CASE("the same seed trains the same weights", "[detect]") {
  const detect::TileSet tiles = tinySet(5);
  detect::CnnTrainOptions o;
  o.tile_px = 32;
  o.epochs = 2;
  o.batch_size = 8;
  o.seed = 9;
  const auto a = detect::trainCrackNet(tiles, o), b = detect::trainCrackNet(tiles, o);
  CHECK(a.flatParams() == b.flatParams());
  o.seed = 10;
  CHECK(detect::trainCrackNet(tiles, o).flatParams() != a.flatParams());
}

TEST_CASE("a bad --init model fails naming the file", "[detect]") {
  detect::CnnTrainOptions o;
  o.tile_px = 32;
  o.init = "/nonexistent/model.shmnn";
  try {
    detect::trainCrackNet(tinySet(1), o);
    FAIL("no error");
  } catch (const core::Error& e) {
    CHECK(std::string(e.what()).find("/nonexistent/model.shmnn") != std::string::npos);
  }
}

TEST_CASE("fine-tuning keeps the frozen convolutions and trains the last block only when asked", "[detect]") {
  const detect::TileSet tiles = tinySet(6);
  detect::CnnTrainOptions o;
  o.tile_px = 32;
  o.epochs = 2;
  o.batch_size = 8;
  const auto pre = detect::trainCrackNet(tiles, o);
  const std::string path = (std::filesystem::temp_directory_path() / "shm_detect_pre32.shmnn").string();
  nn::saveParams(path, pre);
  o.init = path;
  o.freeze_conv = true;
  o.seed = 3;
  const auto frozen = detect::trainCrackNet(detect::concat(tiles, tinySet(7)), o);
  o.train_last_conv = true;
  const auto last = detect::trainCrackNet(tiles, o);
  o.last_conv_lr_scale = 0.0;  // the block is unfrozen but its learning rate is zero: it must not move
  const auto still = detect::trainCrackNet(tiles, o);
  int convs = 0;
  for (int i = 0; i < pre.size(); ++i) {
    if (pre.layer(i).kind() != "conv2d") continue;
    const bool isLast = ++convs == 6;
    const auto& w0 = pre.layer(i).params()[0]->value;
    CHECK(frozen.layer(i).params()[0]->value == w0);
    CHECK((last.layer(i).params()[0]->value == w0) == !isLast);
    CHECK(still.layer(i).params()[0]->value == w0);
  }
  CHECK(convs == 6);
  CHECK(detect::concat(tiles, tinySet(7)).size() == 2 * tiles.size());
}

TEST_CASE("the default fine-tune from --init improves held-out accuracy on a small set", "[detect]") {
  // A net pre-trained briefly on other tiles, then the recipe shm_train_cnn runs for --init alone:
  // the whole net, the default rate, kFineTuneEpochs epochs.
  detect::CnnTrainOptions o;
  o.tile_px = 32;
  o.epochs = 1;
  o.batch_size = 8;
  const auto pre = detect::trainCrackNet(tinySet(11), o);
  const std::string path = (std::filesystem::temp_directory_path() / "shm_detect_finetune32.shmnn").string();
  nn::saveParams(path, pre);
  detect::CnnTrainOptions ft;
  ft.tile_px = 32;
  ft.init = path;
  ft.epochs = detect::kFineTuneEpochs;
  ft.batch_size = 8;
  const detect::TileSet train = detect::concat(tinySet(12), tinySet(13)), held = tinySet(14);
  const double before = detect::tileAccuracy(pre, held);
  const double after = detect::tileAccuracy(detect::trainCrackNet(train, ft), held);
  INFO("held-out accuracy " << before << " -> " << after);
  CHECK(after > before);
  CHECK(after >= 0.9);
  std::filesystem::remove(path);
}
