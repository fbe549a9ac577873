// shm_detect: a crack detector used as an image classifier. With --dataset it scores a labelled
// set (DIR/Positive, DIR/Negative) and prints one JSON line; with image paths it prints one
// verdict line per image. --tile N [--stride S] cuts images larger than N px into N px tiles
// (each resized to the net input), crack when any tile is; without it an image is resized whole.

#include "config/settings.hpp"
#include "core/error.hpp"
#include "detect/detector.hpp"
#include "detect/dataset.hpp"
#include "detect/evaluate.hpp"
#include "rl/ppo_config.hpp"
#include "twin/growth.hpp"
#include "twin/tracking.hpp"

#include "cli.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

using namespace shm;

namespace {

int fail(const std::string& msg) { return apps::fail("shm_detect", msg); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shm_detect: the Canny or CNN crack detector as an image classifier (paper Table III)"};
  app.set_version_flag("--version", "shm_detect " SHM_VERSION);
  std::string detector = "canny", dataset, configPath, model;
  std::vector<std::string> images;
  bool quiet = false;
  detect::ClassifyOptions how;
  app.add_option("--detector", detector, "detector (default canny)")->check(CLI::IsMember(config::detectorNames()));
  app.add_option("--model", model, "CNN weights (default: the shipped models/crack_cnn.shmnn)");
  app.add_option("--dataset", dataset, "folder with Positive/ and Negative/ images (any size, png or jpg)");
  app.add_option("--config", configPath, "YAML config for the detector settings (default: paper defaults)")
      ->check(apps::kNotADirectory);
  app.add_option("--tile", how.tile_px, "cut images larger than this into tiles of this side, px (0 = classify whole)")
      ->check(CLI::Range(0, 1 << 20));
  app.add_option("--stride", how.stride_px, "with --tile: step between tiles, px (0 = the tile side)")->check(CLI::Range(0, 1 << 20));
  app.add_flag("--quiet", quiet, "no progress line");
  app.add_option("images", images, "images to classify, one verdict line each");
  if (auto code = apps::parse(app, argc, argv, "shm_detect")) return *code;
  if (dataset.empty() == images.empty()) return fail("give either --dataset DIR or one or more IMAGE paths");
  if (how.stride_px > 0 && how.tile_px == 0) return fail("--stride needs --tile N");

  return apps::guard("shm_detect", [&] {
    // A run's file has ppo and twin sections: checked here as anywhere, then unused.
    rl::PpoConfig ppo;
    twin::GrowthLaw growth;
    twin::TrackerConfig tracker;
    config::Settings settings = config::loadSettings(
        configPath, {},
        {{"ppo", [&ppo](config::SectionReader& r) { rl::visitFields(r, ppo); }},
         {"twin", [&](config::SectionReader& r) {
            twin::visitFields(r, growth);
            twin::visitFields(r, tracker);
          }}});
    settings.detect.kind = detector == "cnn" ? config::DetectorKind::Cnn : config::DetectorKind::Canny;
    if (!model.empty()) settings.detect.cnn.model = model;
    const std::unique_ptr<detect::Detector> made = detect::makeDetector(settings.detect);
    const detect::Detector& det = *made;
    how.max_image_mb = settings.limits.max_image_mb;
    if (!dataset.empty()) {
      const detect::Evaluation e = detect::evaluate(det, detect::listDataset(dataset), quiet, how);
      nlohmann::json j = nlohmann::json::parse(detect::toJson(e));
      j["detector"] = det.name();
      j["dataset"] = dataset;
      if (how.tile_px > 0) j["tile_px"] = how.tile_px, j["stride_px"] = how.stride_px > 0 ? how.stride_px : how.tile_px;
      std::cout << j.dump() << std::endl;
      return 0;
    }
    // Every path is read before anything is printed, so a bad file fails the run cleanly.
    std::vector<deck::Image> loaded;
    for (const std::string& p : images) loaded.push_back(detect::loadSample(p, 0, settings.limits.max_image_mb));
    for (size_t i = 0; i < images.size(); ++i) {
      const detect::Verdict v = detect::classifyTiled(det, loaded[i], how);
      nlohmann::json j{{"image", images[i]}, {"crack", v.crack}, {"confidence", v.confidence}, {"detector", det.name()}};
      std::cout << j.dump() << '\n';
    }
    return 0;
  });
}
