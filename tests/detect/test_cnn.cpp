#include "core/error.hpp"
#include "detect/canny.hpp"
#include "detect/cnn.hpp"
#include "detect/dnn_forward.hpp"
#include "detect/matching.hpp"
#include "detect/measure.hpp"
#include "detect/sim_frames.hpp"
#include "detect/train_cnn.hpp"
#include "nn/param_file.hpp"
#include "scene.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace shm;

namespace {

config::CnnConfig tiles32() {
  config::CnnConfig c;
  c.tile_px = 32;
  return c;
}

}  // namespace

TEST_CASE("tile input removes the mean and blanks hidden pixels", "[detect]") {
  deck::Image t(4, 4, 1, 100);
  t.at(1, 1) = 164;
  std::vector<std::uint8_t> hidden(16, 0);
  hidden[15] = 1;
  t.at(3, 3) = 255;  // hidden: ignored by the mean
  std::vector<float> col(16);
  detect::tileInput(t, col.data(), hidden.data());
  const float mean = (100.0f * 14 + 164.0f) / 15;
  CHECK(col[0] == Approx((100 - mean) / 64));
  CHECK(col[5] == Approx((164 - mean) / 64));
  CHECK(col[15] == 0.0f);
}

TEST_CASE("the CNN detector maps tile probabilities to merged detections in deck coordinates", "[detect]") {
  // A net whose head says "crack" exactly for tiles darker in the middle is hard to build by
  // hand; instead check the geometry with the frame threshold: at 0 every tile is a crack, so the whole
  // frame is one detection, and above 1 there is none.
  core::Rng rng(1);
  config::CnnConfig cfg = tiles32();
  cfg.frame_threshold = 0.0;
  const detect::CnnDetector all(cfg, nn::makeCrackNet(detect::crackNetConfig(32), rng));
  const deck::Image frame(96, 64, 1, 120);
  const detect::FrameGeometry where{core::Vec2(10, 20), 0.5};
  const auto d = all.detect(frame, nullptr, where);
  REQUIRE(d.size() == 1);
  CHECK(d[0].region.center.x() == Approx(10 + 24));
  CHECK(d[0].region.center.y() == Approx(20 + 16));
  CHECK(d[0].region.length == Approx(48));
  CHECK(d[0].region.width == Approx(32));
  CHECK(all.tileProbabilities(frame, nullptr).size() == 6);
  cfg.frame_threshold = 1.01;
  const detect::CnnDetector none(cfg, nn::makeCrackNet(detect::crackNetConfig(32), rng));
  CHECK(none.detect(frame, nullptr, where).empty());
  // A tile mostly hidden by a vehicle is never reported.
  core::Mask occ(96, 64, 0.5);
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 96; ++c) occ.at(r, c) = 1;
  cfg.frame_threshold = 0.0;
  const detect::CnnDetector hidden(cfg, nn::makeCrackNet(detect::crackNetConfig(32), rng));
  for (float p : hidden.tileProbabilities(frame, &occ)) CHECK(p == 0.0f);
  // Frames report by frame_threshold, whole images are called by threshold.
  cfg.frame_threshold = 0.0;
  cfg.threshold = 1.01;
  const detect::CnnDetector split(cfg, nn::makeCrackNet(detect::crackNetConfig(32), rng));
  CHECK(split.detect(frame, nullptr, where).size() == 1);
  CHECK_FALSE(split.classify(frame).crack);
}

TEST_CASE("a tile group holding two cracks reports each of them", "[detect]") {
  // At frame threshold 0 every tile is a crack: a 2 x 2 tile crop is one group. Two cracks, one
  // along each row of tiles, touch every tile, so each is its own report; a plain crop stays one.
  core::Rng rng(1);
  config::CnnConfig cfg = tiles32();
  cfg.frame_threshold = 0.0;
  const detect::CnnDetector all(cfg, nn::makeCrackNet(detect::crackNetConfig(32), rng));
  deck::GroundTruth truth;
  truth.cracks.push_back(detect::test::straightCrack(core::Vec2(50, 46.5), 0.05, 16.0, 0.3, 7));
  truth.cracks.push_back(detect::test::straightCrack(core::Vec2(50, 53.5), -0.05, 16.0, 0.25, 8));
  const auto scene = detect::test::renderScene(truth, 3);
  const double gsd = scene.frame.gsd_m;
  const int r0 = int(std::lround(43.75 / gsd)), c0 = r0;  // the crop spans deck 43.75 - 56.25 m
  const detect::FrameGeometry where{scene.frame.origin + core::Vec2(c0 * gsd, r0 * gsd), gsd};
  const deck::Image crop = detect::cropImage(scene.frame.image, r0, c0, r0 + 64, c0 + 64);
  const auto found = all.detect(crop, nullptr, where);
  REQUIRE(found.size() == 2);
  const auto m = detect::matchDetections(found, scene.truth, {}, 2.0);
  CHECK(m.cracks_detected == 2);
  CHECK(m.false_detections == 0);
  for (const detect::Detection& d : found) {
    CHECK(d.region.width < 3.0);
    CHECK(d.width_m > 0.0);
    CHECK(!d.crop.data.empty());
  }
  const auto plain = detect::test::renderScene(deck::GroundTruth{}, 3);
  const auto one = all.detect(detect::cropImage(plain.frame.image, r0, c0, r0 + 64, c0 + 64), nullptr, where);
  REQUIRE(one.size() == 1);
  CHECK(one[0].region.length == Approx(64 * gsd));
  // Two cracks in the top tiles only leave the bottom ones unaccounted for: the group is one report.
  deck::GroundTruth top;
  top.cracks.push_back(detect::test::straightCrack(core::Vec2(46.5, 46.5), 0.0, 4.0, 0.3, 7));
  top.cracks.push_back(detect::test::straightCrack(core::Vec2(53.5, 46.5), 0.0, 4.0, 0.3, 8));
  const auto upper = detect::test::renderScene(top, 3);
  const std::vector<deck::PixelBox> box{{r0, c0, r0 + 64, c0 + 64}};
  REQUIRE(detect::crackPieces(upper.frame.image, nullptr, detect::FrameGeometry::of(upper.frame), box, 2.0).size() == 2);
  CHECK(all.detect(detect::cropImage(upper.frame.image, r0, c0, r0 + 64, c0 + 64), nullptr, where).size() == 1);
}

TEST_CASE("the CNN detector rejects bad model files naming them", "[detect]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "shm_detect_cnn_model";
  std::filesystem::create_directories(dir);
  const std::string junk = (dir / "junk.shmnn").string(), other = (dir / "other.shmnn").string();
  std::ofstream(junk) << "not a model";
  core::Rng rng(2);
  nn::saveParams(other, nn::makeCrackNet(detect::crackNetConfig(48), rng));  // another tile size
  for (const std::string& path : {junk, other, (dir / "missing.shmnn").string()}) {
    config::CnnConfig cfg = tiles32();
    cfg.model = path;
    try {
      detect::CnnDetector det(cfg);
      FAIL("loaded " << path);
    } catch (const core::Error& e) {
      CHECK(std::string(e.what()).find(path) != std::string::npos);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("the shipped model loads and beats Canny on rendered frames", "[detect]") {
  const detect::CnnDetector cnn{config::CnnConfig{}};  // models/crack_cnn.shmnn
  const detect::CannyDetector canny{config::CannyConfig{}};
  // F1 of the detections: precision over detections, recall over the real cracks in view.
  auto f1 = [](const detect::Detector& det) {
    int cracks = 0, found = 0, tp = 0, all = 0;
    for (std::uint64_t s = 0; s < 6; ++s) {
      const auto f = detect::renderSimFrame(777 + s, 3, 3, 2);
      const auto d = det.detect(f.frame.image, &f.frame.occlusion, detect::FrameGeometry::of(f.frame));
      const auto m = detect::matchDetections(d, f.truth, deck::footprints(f.vehicles), 2.0);
      cracks += int(f.truth.cracks.size()), found += m.cracks_detected, tp += m.true_positives, all += int(d.size());
    }
    const double p = all ? double(tp) / all : 0.0, r = double(found) / cracks;
    return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
  };
  const double fc = f1(cnn), fk = f1(canny);
  INFO("cnn f1 " << fc << ", canny f1 " << fk);
  CHECK(fc > fk);
}

TEST_CASE("the OpenCV dnn forward pass gives the nn module's logits", "[detect]") {
  core::Rng rng(5);
  const nn::Sequential<float> net = nn::makeCrackNet(detect::crackNetConfig(64), rng);
  const detect::DnnForward dnn(net);
  const nn::Mat<float> x = nn::Mat<float>::Random(64 * 64, 7);
  const nn::Mat<float> want = net.predict(x), got = dnn.predict(x);
  REQUIRE(got.rows() == 2);
  REQUIRE(got.cols() == 7);
  CHECK((got - want).cwiseAbs().maxCoeff() < 1e-4f * (1.0f + want.cwiseAbs().maxCoeff()));
  // Both detector backends see the same tile probabilities on a frame.
  config::CnnConfig own;
  own.backend = config::CnnBackend::Eigen;
  const detect::CnnDetector a(config::CnnConfig{}, net), b(own, net);
  deck::Image frame(128, 96, 1, 120);
  for (int c = 0; c < 128; ++c) frame.at(40 + c / 8, c) = 30;
  const auto pa = a.tileProbabilities(frame, nullptr), pb = b.tileProbabilities(frame, nullptr);
  REQUIRE(pa.size() == pb.size());
  for (size_t k = 0; k < pa.size(); ++k) CHECK(pa[k] == Approx(pb[k]).margin(1e-5));
}

TEST_CASE("CNN tiles in the doubt band are the doubtful regions; a close-up confirms at the whole-image threshold", "[detect]") {
  core::Rng rng(1);
  const nn::Sequential<float> net = nn::makeCrackNet(detect::crackNetConfig(32), rng);
  const deck::Image frame(96, 64, 1, 120);
  const detect::FrameGeometry where{core::Vec2(10, 20), 0.5};
  config::CnnConfig cfg = tiles32();
  const std::vector<float> p = detect::CnnDetector(cfg, net).tileProbabilities(frame, nullptr);
  const float lo = *std::min_element(p.begin(), p.end()), hi = *std::max_element(p.begin(), p.end());
  // Report above every tile, the band reaching below every tile: the whole frame is one doubtful region.
  cfg.frame_threshold = std::min(1.0, hi + 0.01);
  cfg.doubt_band = cfg.frame_threshold;
  const detect::CnnDetector doubting(cfg, net);
  CHECK(doubting.secondLook());
  CHECK(doubting.detect(frame, nullptr, where).empty());
  const auto d = doubting.doubtful(frame, nullptr, where);
  REQUIRE(d.size() == 1);
  CHECK(d[0].region.length == Approx(48));
  CHECK(d[0].confidence == Approx(hi));
  CHECK(lo <= hi);
  // A band starting over every tile's score holds none; an empty band none either.
  cfg.doubt_band = 0.005;
  CHECK(detect::CnnDetector(cfg, net).doubtful(frame, nullptr, where).empty());
  cfg.doubt_band = 0.0;
  CHECK_FALSE(detect::CnnDetector(cfg, net).secondLook());
  CHECK(detect::CnnDetector(cfg, net).doubtful(frame, nullptr, where).empty());
  // The close-up detector keeps tiles at cfg.threshold, not cfg.frame_threshold.
  cfg.threshold = 0.0;
  const auto c = detect::CnnDetector(cfg, net).confirm(frame, nullptr, detect::FrameGeometry{core::Vec2(10, 20), 0.1});
  REQUIRE(c.size() == 1);
  CHECK(c[0].m_per_px == 0.1);
  cfg.threshold = 1.0;
  CHECK(detect::CnnDetector(cfg, net).confirm(frame, nullptr, where).empty());
}

TEST_CASE("a score is in doubt in [threshold - band, threshold)", "[detect]") {
  CHECK(detect::inDoubt(0.5, 0.8, 0.3));
  CHECK(detect::inDoubt(0.79, 0.8, 0.3));
  CHECK_FALSE(detect::inDoubt(0.8, 0.8, 0.3));   // reported
  CHECK_FALSE(detect::inDoubt(0.49, 0.8, 0.3));  // plainly no crack
  CHECK_FALSE(detect::inDoubt(0.8, 0.8, 0.0));   // an empty band holds nothing
  CHECK_FALSE(detect::inDoubt(0.7, 0.8, 0.0));
}
