// shm_train_cnn: the CNN detector's data and training.
//   --make-dataset DIR --images N --seed S   synthetic close-ups in the public crack set layout
//   --make-tiles DIR --frames N --seed S     tiles cut from simulator frames (for fine-tuning)
//   --make-concrete DIR --images N --seed S  synthetic concrete patches (concrete_texture.hpp), same layout
//   --make-patches OUT --photos DIR [--patch P]  patches of real photos with crack masks (DIR/images,
//                                            DIR/masks), split by photo into OUT/train and OUT/heldout
//   --make-blocks OUT --numbered DIR [--validation-from N --test-from M]  a numbered set (concrete-metu)
//                                            copied into OUT/{train,validation,test} by blocks of file numbers
//   --dataset DIR [--dataset DIR2 ...] [--init MODEL] [--freeze-conv [--train-last-conv [--last-conv-lr-scale F]]]
//             --epochs N --out MODEL
// Training holds out every 5th image of each class of each data set (20 %, as the paper's
// 32,000 / 8,000 split), trains on the rest of all of them mixed, and prints one JSON line per
// epoch and a final line with the held-out accuracy, overall and per data set (with precision and
// recall of each class).

#include "core/error.hpp"
#include "core/output_dir.hpp"
#include "detect/cnn.hpp"
#include "detect/concrete_texture.hpp"
#include "detect/dataset.hpp"
#include "detect/photo_patches.hpp"
#include "detect/sim_frames.hpp"
#include "detect/synthetic.hpp"
#include "detect/train_cnn.hpp"
#include "nn/param_file.hpp"

#include "cli.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <vector>

using namespace shm;

namespace {

int fail(const std::string& msg) { return apps::fail("shm_train_cnn", msg); }

constexpr int kHoldoutStride = 5;  // every 5th image per class is held out: a 80 / 20 split

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shm_train_cnn: data sets and training for the CNN crack detector"};
  app.set_version_flag("--version", "shm_train_cnn " SHM_VERSION);
  std::string makeDataset, makeConcrete, makeTiles, makePatches, makeBlocks, numbered, photos, heldoutDir, out;
  std::vector<std::string> datasets;
  detect::CnnTrainOptions o;
  int images = 2000, frames = 100, patch = 128;
  long validationFrom = 12001, testFrom = 16001;
  std::uint64_t seed = 1;
  bool quiet = false;
  app.add_option("--make-dataset", makeDataset, "write synthetic close-ups to DIR/Positive and DIR/Negative");
  app.add_option("--make-concrete", makeConcrete, "write synthetic concrete patches to DIR/Positive and DIR/Negative");
  app.add_option("--images", images, "close-ups or concrete patches to write, half of them with cracks")->check(CLI::Range(2, 10000000));
  app.add_option("--make-tiles", makeTiles, "write tiles cut from simulator frames to DIR/Positive and DIR/Negative");
  app.add_option("--frames", frames, "simulator frames to cut tiles from")->check(CLI::Range(1, 1000000));
  app.add_option("--make-patches", makePatches, "write patches of the --photos to OUT/{train,heldout}/{Positive,Negative}");
  app.add_option("--photos", photos, "with --make-patches: folder with images/ and masks/ (255 = crack pixel)");
  app.add_option("--patch", patch, "with --make-patches: patch side, pixels")->check(CLI::Range(8, 4096));
  app.add_option("--make-blocks", makeBlocks, "copy the --numbered set into OUT/{train,validation,test} by file-number blocks");
  app.add_option("--numbered", numbered, "with --make-blocks: a Positive/Negative set whose file names start with numbers");
  app.add_option("--validation-from", validationFrom, "with --make-blocks: first file number of the validation block")
      ->check(CLI::Range(1L, 1000000000L));
  app.add_option("--test-from", testFrom, "with --make-blocks: first file number of the test block")->check(CLI::Range(1L, 1000000000L));
  app.add_option("--heldout", heldoutDir, "measure held-out accuracy on this Positive/Negative set and train on all of --dataset");
  app.add_option("--dataset", datasets, "train on DIR/Positive and DIR/Negative (any size, png or jpg); repeat to mix sets");
  app.add_option("--init", o.init, "start from these weights (fine-tuning)");
  app.add_flag("--freeze-conv", o.freeze_conv, "with --init: keep its convolutions frozen, train a new head");
  app.add_flag("--train-last-conv", o.train_last_conv, "with --freeze-conv: the last convolution block trains too");
  app.add_option("--last-conv-lr-scale", o.last_conv_lr_scale,
                 "with --train-last-conv: that block's learning rate as a fraction of the head's")
      ->check(CLI::Range(0.0, 1.0));
  CLI::Option* epochs = app.add_option("--epochs", o.epochs, "training epochs (with --init alone: the fine-tune's 20)")->check(CLI::Range(1, 10000));
  app.add_option("--lr", o.learning_rate, "Adam learning rate")->check(CLI::PositiveNumber);
  app.add_option("--tile", o.tile_px, "net input side, pixels")->check(CLI::Range(32, 512));
  app.add_option("--out", out, "where to write the trained weights");
  app.add_option("--seed", seed, "seed: data sets and training are reproducible from it")->check(apps::kNonNegativeInteger);
  app.add_flag("--quiet", quiet, "no progress line");
  if (auto code = apps::parse(app, argc, argv, "shm_train_cnn")) return *code;
  const int modes = !makeDataset.empty() + !makeConcrete.empty() + !makeTiles.empty() + !makePatches.empty() + !makeBlocks.empty() +
                    !datasets.empty();
  if (modes != 1)
    return fail("give exactly one of --make-dataset DIR, --make-concrete DIR, --make-tiles DIR, --make-patches DIR, "
                "--make-blocks DIR or --dataset DIR");
  if (makePatches.empty() != photos.empty()) return fail("--make-patches OUT and --photos DIR go together");
  if (makeBlocks.empty() != numbered.empty()) return fail("--make-blocks OUT and --numbered DIR go together");
  if (o.freeze_conv && o.init.empty()) return fail("--freeze-conv needs --init MODEL");
  if (o.train_last_conv && !o.freeze_conv) return fail("--train-last-conv needs --freeze-conv");
  o.seed = seed;
  if (!o.init.empty() && epochs->count() == 0) o.epochs = detect::kFineTuneEpochs;

  return apps::guard("shm_train_cnn", [&] {
    // Each data set is staged and replaces its folder whole (core/output_dir.hpp): never mixed with
    // an earlier set's files, never written into a user's folder.
    if (!makeDataset.empty()) {
      core::OutputDir dir(makeDataset, "shm_train_cnn --make-dataset", "--make-dataset");
      detect::writeSyntheticDataset(dir.staging().string(), images, seed, quiet);
      dir.commit();
      std::cout << nlohmann::json{{"dataset", makeDataset}, {"images", images}, {"seed", seed}}.dump() << std::endl;
      return 0;
    }
    if (!makeConcrete.empty()) {
      core::OutputDir dir(makeConcrete, "shm_train_cnn --make-concrete", "--make-concrete");
      detect::writeSyntheticDataset(dir.staging().string(), images, seed, quiet, detect::makeConcretePatch);
      dir.commit();
      std::cout << nlohmann::json{{"concrete", makeConcrete}, {"images", images}, {"seed", seed}}.dump() << std::endl;
      return 0;
    }
    if (!makeBlocks.empty()) {
      core::OutputDir dir(makeBlocks, "shm_train_cnn --make-blocks", "--make-blocks");
      const detect::NumberBlocks b = detect::writeNumberBlocks(numbered, dir.staging().string(), validationFrom, testFrom);
      dir.commit();
      auto counts = [](const std::vector<detect::Sample>& s) {
        const auto pos = std::count_if(s.begin(), s.end(), [](const detect::Sample& x) { return x.crack; });
        return nlohmann::json{{"positive", pos}, {"negative", long(s.size()) - pos}};
      };
      std::cout << nlohmann::json{{"blocks", makeBlocks},          {"numbered", numbered},
                                  {"validation_from", validationFrom}, {"test_from", testFrom},
                                  {"train", counts(b.train)},      {"validation", counts(b.validation)},
                                  {"test", counts(b.test)}}
                       .dump()
                << std::endl;
      return 0;
    }
    if (!makeTiles.empty()) {
      core::OutputDir dir(makeTiles, "shm_train_cnn --make-tiles", "--make-tiles");
      const auto [pos, neg] = detect::writeTileDataset(dir.staging().string(), frames, seed, o.tile_px, 12, quiet);
      dir.commit();
      std::cout << nlohmann::json{{"dataset", makeTiles}, {"frames", frames}, {"positive", pos}, {"negative", neg}, {"seed", seed}}.dump()
                << std::endl;
      return 0;
    }
    if (!makePatches.empty()) {
      core::OutputDir dir(makePatches, "shm_train_cnn --make-patches", "--make-patches");
      const detect::PatchCounts n = detect::writePhotoPatches(photos, dir.staging().string(), patch, kHoldoutStride,
                                                              config::LimitsConfig{}.max_image_mb, quiet);
      dir.commit();
      std::cout << nlohmann::json{{"dataset", makePatches},       {"photos", n.photos},
                                  {"patch_px", patch},            {"train_positive", n.train_positive},
                                  {"train_negative", n.train_negative}, {"heldout_positive", n.heldout_positive},
                                  {"heldout_negative", n.heldout_negative}}
                       .dump()
                << std::endl;
      return 0;
    }
    if (out.empty()) return fail("--dataset needs --out MODEL");
    const auto t0 = std::chrono::steady_clock::now();
    detect::TileSet train, held;
    std::vector<detect::TileSet> helds;
    for (const std::string& dir : datasets) {
      const auto all = detect::listDataset(dir);
      if (!heldoutDir.empty()) {
        train = detect::concat(train, detect::loadTiles(all, o.tile_px, quiet));
        continue;
      }
      train = detect::concat(train, detect::loadTiles(detect::splitRest(all, kHoldoutStride, 0), o.tile_px, quiet));
      helds.push_back(detect::loadTiles(detect::splitEvery(all, kHoldoutStride, 0), o.tile_px, quiet));
      held = detect::concat(held, helds.back());
    }
    if (!heldoutDir.empty()) held = detect::loadTiles(detect::listDataset(heldoutDir), o.tile_px, quiet);
    const nn::Sequential<float> net = detect::trainCrackNet(train, o, [&](const nn::EpochStats& e) {
      std::cout << nlohmann::json{{"epoch", e.epoch}, {"loss", e.loss}, {"train_accuracy", e.accuracy}, {"seconds", e.seconds}}.dump()
                << std::endl;
    });
    const double acc = detect::tileAccuracy(net, held);
    // Accuracy, both classes' precision and recall and the confusion counts of a held-out part.
    auto scored = [&net](const detect::TileSet& tiles) {
      nlohmann::json j = nlohmann::json::parse(detect::toJson(detect::tileEvaluation(net, tiles)));
      j.erase("ms_per_image");
      return j;
    };
    nlohmann::json perSet = nlohmann::json::object();
    for (size_t i = 0; i < helds.size(); ++i) perSet[datasets[i]] = scored(helds[i]);
    nn::saveParams(out, net);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json line{{"model", out},
                        {"dataset", datasets.size() == 1 ? nlohmann::json(datasets[0]) : nlohmann::json(datasets)},
                        {"train_images", train.size()},
                        {"heldout_images", held.size()},
                        {"heldout_accuracy", acc},
                        {"epochs", o.epochs},
                        {"learning_rate", o.learning_rate},
                        {"init", o.init},
                        {"freeze_conv", o.freeze_conv},
                        {"train_last_conv", o.train_last_conv},
                        {"last_conv_lr_scale", o.last_conv_lr_scale},
                        {"seconds", secs}};
    if (helds.size() > 1) line["heldout_by_dataset"] = perSet;
    if (!heldoutDir.empty()) line["heldout"] = heldoutDir, line["heldout_scores"] = scored(held);
    std::cout << line.dump() << std::endl;
    return 0;
  });
}
