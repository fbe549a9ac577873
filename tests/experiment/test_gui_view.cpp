// The live sumo-gui view, run under a virtual X display (xvfb-run, see CMakeLists.txt): a short
// episode over TraCI is drawn into sumo-gui, and sumo-gui's own screenshot must show the drawn
// survey cells and the camera footprint in their colours.
#include <catch2/catch.hpp>

#include "experiment/env_factory.hpp"
#include "experiment/gui_view.hpp"

#include "env/lawnmower.hpp"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>

using namespace shm;
using experiment::CellLook;

namespace {
const std::string kBridge = std::string(SHM_SOURCE_DIR) + "/sumo_scenarios/bridge/bridge.net.xml";

// Pixels of the screenshot (BGR) that `keep` accepts.
template <typename Keep>
int countPixels(const cv::Mat& img, Keep&& keep) {
  int n = 0;
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) {
      const cv::Vec3b p = img.at<cv::Vec3b>(r, c);
      n += keep(int(p[2]), int(p[1]), int(p[0])) ? 1 : 0;
    }
  return n;
}
}  // namespace

TEST_CASE("a cell looks complete before occupied, queued and visited", "[experiment]") {
  env::EpisodeState s;
  s.complete = {1, 0, 0, 0, 0};
  s.traffic = {1, 1, 0, 0, 0};
  s.queued = {0, 1, 1, 0, 0};
  s.visited = {1, 1, 1, 1, 0};
  CHECK(experiment::cellLook(s, 0) == CellLook::Complete);
  CHECK(experiment::cellLook(s, 1) == CellLook::Occupied);
  CHECK(experiment::cellLook(s, 2) == CellLook::Queued);
  CHECK(experiment::cellLook(s, 3) == CellLook::Visited);
  CHECK(experiment::cellLook(s, 4) == CellLook::Pending);
}

TEST_CASE("sumo-gui's screenshot shows the completed cells and the camera footprint", "[experiment][gui]") {
  const config::Settings settings = config::loadSettings(
      "", {{"traffic.backend", "traci", "test"}, {"traffic.gui", "true", "test"}, {"traffic.density", "low", "test"},
           {"traffic.warmup_s", "10", "test"}, {"camera.frame_px", "64", "test"}, {"env.max_steps", "6", "test"}});
  const std::string shot = (std::filesystem::temp_directory_path() / "shm_test_gui_view.png").string();
  std::filesystem::remove(shot);
  {
    experiment::EnvBundle bundle = experiment::makeEnv(settings, kBridge);
    env::LawnmowerPolicy policy(*bundle.env);
    // sumo-gui writes the screenshot during the step after it is asked for.
    const env::FrameCallback draw = experiment::withGuiView(true, [&](const env::InspectionEnv& e) {
      if (e.state().steps == 4) experiment::guiScreenshot(shot, -1, -1);
    });
    const env::EpisodeResult r = env::runEpisode(*bundle.env, policy, 1, draw);
    REQUIRE(r.metrics.steps == 6);
  }
  const cv::Mat img = cv::imread(shot, cv::IMREAD_COLOR);
  REQUIRE(!img.empty());
  INFO("screenshot " << img.cols << " x " << img.rows);
  // Completed cells: half-transparent green over the white background and the grey roads.
  const int green = countPixels(img, [](int r, int g, int b) { return g > r + 60 && g > b + 60; });
  // The footprint's outline and the UAV marker: opaque blue.
  const experiment::Rgba f = experiment::kFootprintColour;
  const int blue = countPixels(img, [&](int r, int g, int b) {
    return std::abs(r - f.r) < 30 && std::abs(g - f.g) < 30 && std::abs(b - f.b) < 30;
  });
  INFO("green pixels " << green << ", footprint pixels " << blue << " of " << img.total());
  // Four or five completed cells and the footprint's outline around one, in any window size.
  const double pixels = double(img.total());
  CHECK(green / pixels > 0.01);
  CHECK(blue / pixels > 0.001);
  std::filesystem::remove(shot);
}
