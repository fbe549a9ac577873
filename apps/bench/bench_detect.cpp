// Detector benchmarks (issue 4): per 512 x 512 simulator frame on one core (targets: Canny
// <= 2 ms, paper 22 ms; CNN <= 10 ms, paper 60 ms), and both detectors as classifiers on a
// held-out synthetic close-up set with false cracks among the negatives (paper Table III:
// Canny 87 %, CNN 99.6 % accuracy), plus frame-level crack recall and false detections. The CNN's
// forward pass is timed both ways the issue allows, OpenCV's dnn module built from the trained
// weights and the nn module's own Eigen code; the detector keeps the faster (config::CnnBackend).
// canny_frame_vs_paper and cnn_frame_vs_paper are the per-frame times over the paper's 22 ms and 60 ms
// (Table III): below 1 is faster than the paper's detector.

#include "bench.hpp"

#include "detect/canny.hpp"
#include "detect/cnn.hpp"
#include "detect/dnn_forward.hpp"
#include "detect/evaluate.hpp"
#include "detect/matching.hpp"
#include "detect/sim_frames.hpp"
#include "detect/synthetic.hpp"

#include <ctime>
#include <filesystem>
#include <string>

namespace {

using namespace shm;
constexpr std::uint64_t kHeldOutSeed = 987654321;  // never used for training (scripts/train_cnn.sh uses 1 and 2)

// CPU time of this thread, ms: "per frame on one core" even when other jobs share the machine
// (the detectors run on the calling thread with setImageThreads(1)).
double threadMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

// Best of `reps` mean CPU times over `inner` calls: the least disturbed by cache-sharing neighbours.
template <typename Fn>
double bestMs(int reps, int inner, Fn&& fn) {
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const double t0 = threadMs();
    for (int i = 0; i < inner; ++i) fn();
    best = std::min(best, (threadMs() - t0) / inner);
  }
  return best;
}

std::vector<detect::SimFrame> frames(int n) {
  std::vector<detect::SimFrame> out;
  for (int i = 0; i < n; ++i) out.push_back(detect::renderSimFrame(5000 + std::uint64_t(i), 3, 2, 2));
  return out;
}

// Classifier scores on `n` held-out close-ups generated in memory (half positive).
detect::Evaluation closeUps(const detect::Detector& det, int n) {
  int tp = 0, fp = 0, tn = 0, fn = 0;
  double ms = 0.0;
  for (int i = 0; i < n; ++i) {
    const bool crack = i % 2 == 0;
    const deck::Image img = detect::makeCloseUp(crack, kHeldOutSeed, std::uint64_t(i / 2));
    const double t0 = threadMs();
    const bool said = det.classify(img).crack;
    ms += threadMs() - t0;
    if (crack) (said ? tp : fn)++;
    else (said ? fp : tn)++;
  }
  return detect::scores(tp, fp, tn, fn, ms / n);
}

void reportClassifier(bench::Report& rep, const std::string& name, const detect::Evaluation& e, double paperAccuracy) {
  const std::string extra = "\"images\":" + std::to_string(e.images) + ",\"precision\":" + std::to_string(e.precision) +
                            ",\"recall\":" + std::to_string(e.recall) + ",\"f1\":" + std::to_string(e.f1) +
                            ",\"paper_accuracy\":" + std::to_string(paperAccuracy);
  rep.figure(name + "_closeup_accuracy", e.accuracy, "fraction", extra);
  rep.figure(name + "_closeup_ms_per_image", e.ms_per_image, "ms", "\"side_px\":227");
}

// Frame-level: share of the real cracks in view found, and false detections per frame.
void reportFrames(bench::Report& rep, const std::string& name, const detect::Detector& det,
                  const std::vector<detect::SimFrame>& fs) {
  int cracks = 0, found = 0, falses = 0;
  for (const auto& f : fs) {
    const auto d = det.detect(f.frame.image, &f.frame.occlusion, detect::FrameGeometry::of(f.frame));
    const auto m = detect::matchDetections(d, f.truth, deck::footprints(f.vehicles), config::DetectConfig{}.match_tolerance_m);
    cracks += int(f.truth.cracks.size()), found += m.cracks_detected, falses += m.false_detections;
  }
  rep.figure(name + "_frame_crack_recall", cracks ? double(found) / cracks : 0.0, "fraction",
             "\"frames\":" + std::to_string(fs.size()) + ",\"cracks\":" + std::to_string(cracks));
  rep.figure(name + "_frame_false_detections", double(falses) / double(fs.size()), "per frame",
             "\"false_cracks_per_frame\":2,\"vehicles_per_frame\":2");
}

// A close-up's side at the defaults (closeup.zoom 3, margin 1 m): one doubtful CNN tile
// (64 px at 100 m / 512 px, 12.5 m) and the margin at a third of the frame's pixel, 223 px; a
// Canny region a few metres long gets the least side, 128 px. Scoring time per close-up on one
// core (target 2 ms), a crop of a rendered frame standing in for the close-up.
template <typename Detector>
void reportCloseUpScoring(bench::Report& rep, const std::string& name, const Detector& det, int side_px) {
  const auto fs = frames(4);
  std::vector<deck::Image> crops;
  for (const auto& f : fs) crops.push_back(detect::cropImage(f.frame.image, 100, 100, 100 + side_px, 100 + side_px));
  const detect::FrameGeometry where{core::Vec2::Zero(), 100.0 / 512 / 3};
  size_t k = 0;
  const double ms = bestMs(5, 20, [&] { (void)det.confirm(crops[k++ % crops.size()], nullptr, where); });
  rep.figure(name + "_closeup_score_ms", ms, "ms", "\"side_px\":" + std::to_string(side_px) + ",\"threads\":1,\"target_ms\":2");
}

static bench::Register canny("detect_canny", [](bench::Report& rep) {
  detect::setImageThreads(1);
  const detect::CannyDetector det(config::CannyConfig{});
  const auto fs = frames(8);
  size_t k = 0;
  const double ms = bestMs(5, 40, [&] {
    const auto& f = fs[k++ % fs.size()];
    (void)det.detect(f.frame.image, &f.frame.occlusion, detect::FrameGeometry::of(f.frame));
  });
  rep.figure("canny_frame_ms", ms, "ms", "\"frame_px\":512,\"threads\":1,\"target_ms\":2,\"paper_ms\":22");
  rep.figure("canny_frame_vs_paper", ms / 22.0, "ratio", "\"what\":\"canny_frame_ms / the paper's 22 ms\"");
  reportCloseUpScoring(rep, "canny", det, 128);
  reportFrames(rep, "canny", det, frames(40));
  reportClassifier(rep, "canny", closeUps(det, 1000), 0.87);
  detect::setImageThreads(0);
});

static bench::Register cnn("detect_cnn", [](bench::Report& rep) {
  if (!std::filesystem::exists(detect::shippedModelPath())) {
    rep.figure("cnn_model_missing", 1, "flag", "\"path\":\"" + detect::shippedModelPath() + "\"");
    return;
  }
  detect::setImageThreads(1);
  const detect::CnnDetector det{config::CnnConfig{}};
  config::CnnConfig eigenCfg;
  eigenCfg.backend = config::CnnBackend::Eigen;
  const detect::CnnDetector eigenDet{eigenCfg};
  const auto fs = frames(8);
  auto frameMs = [&](const detect::CnnDetector& d) {
    size_t k = 0;
    return bestMs(5, 10, [&] {
      const auto& f = fs[k++ % fs.size()];
      (void)d.detect(f.frame.image, &f.frame.occlusion, detect::FrameGeometry::of(f.frame));
    });
  };
  const std::string frame = "\"frame_px\":512,\"tiles\":64,\"threads\":1";
  const double cnnMs = frameMs(det);
  rep.figure("cnn_frame_ms", cnnMs, "ms", frame + ",\"backend\":\"opencv_dnn\",\"target_ms\":10,\"paper_ms\":60");
  rep.figure("cnn_frame_vs_paper", cnnMs / 60.0, "ratio", "\"what\":\"cnn_frame_ms / the paper's 60 ms\"");
  rep.figure("cnn_frame_ms_eigen", frameMs(eigenDet), "ms", frame + ",\"backend\":\"eigen\"");
  // The forward pass alone on one frame's 64 tiles: dnn against the own Eigen code, same weights.
  const nn::Mat<float> tiles = nn::Mat<float>::Random(64 * 64, 64);
  const detect::DnnForward dnn(det.net());
  nn::Mat<float> out;
  const double dnnMs = bestMs(5, 20, [&] { out = dnn.predict(tiles); });
  const double eigenMs = bestMs(5, 20, [&] { out = det.net().predict(tiles); });
  const float diff = (dnn.predict(tiles) - det.net().predict(tiles)).cwiseAbs().maxCoeff();
  rep.figure("cnn_forward_ms_opencv_dnn", dnnMs, "ms", "\"tiles\":64,\"threads\":1,\"max_logit_difference\":" + std::to_string(diff));
  rep.figure("cnn_forward_ms_eigen", eigenMs, "ms", "\"tiles\":64,\"threads\":1,\"dnn_speedup\":" + std::to_string(eigenMs / dnnMs));
  reportCloseUpScoring(rep, "cnn", det, 223);
  reportFrames(rep, "cnn", det, frames(40));
  // Close-ups are what the pre-trained net was made for; the shipped net's head was re-trained
  // on simulator tiles, so both are reported.
  reportClassifier(rep, "cnn", closeUps(det, 1000), 0.996);
  config::CnnConfig pre;
  pre.model = std::string(SHM_SOURCE_DIR) + "/models/crack_cnn_pretrained.shmnn";
  if (std::filesystem::exists(pre.model)) reportClassifier(rep, "cnn_pretrained", closeUps(detect::CnnDetector(pre), 1000), 0.996);
  detect::setImageThreads(0);
});

}  // namespace
