#include "experiment/recorder.hpp"

#include "core/error.hpp"
#include "deck/crack_map.hpp"
#include "geo/geo_reference.hpp"
#include "traffic/net_location.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdlib>
#include <cstdio>
#include <filesystem>

#include <fcntl.h>
#include <unistd.h>

namespace shm::experiment {

struct Recorder::Impl {
  cv::VideoWriter writer;
  cv::Mat backdrop;          ///< BGR deck map of the current episode
  double scale = 1.0;        ///< video pixels per deck metre
  std::uint64_t episode = ~0ULL;
  double fps;
  int width;
};

namespace {

cv::Point toPx(const core::Vec2& p, double scale) { return {int(std::lround(p.x() * scale)), int(std::lround(p.y() * scale))}; }

void drawPolygon(cv::Mat& img, const core::Polygon& poly, double scale, const cv::Scalar& colour, bool fill) {
  std::vector<cv::Point> pts;
  for (const auto& p : poly) pts.push_back(toPx(p, scale));
  if (pts.size() < 2) return;
  if (fill) cv::fillConvexPoly(img, pts, colour, cv::LINE_AA);
  else cv::polylines(img, pts, true, colour, 1, cv::LINE_AA);
}

}  // namespace

Recorder::Recorder(std::string path, double fps, int width_px)
    : impl_(std::make_unique<Impl>()), path_(std::move(path)) {
  // FFmpeg's own log lines (a cut file's "moov atom not found") stay out of the tool's one line;
  // OpenCV reads this once, at its first use of FFmpeg. A user's own setting is kept.
  setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);
  impl_->fps = fps;
  impl_->width = width_px;
  const std::filesystem::path p = std::filesystem::absolute(path_);
  const std::filesystem::path folder = p.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw core::Error("--record", "cannot write '" + path_ + "': folder '" + folder.string() + "' does not exist");
  partial_ = (folder / ("." + p.filename().string() + ".partial.mp4")).string();
  // Trying is the one sure test (access() says yes to root, even where no file can be made).
  const int probe = open(partial_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (probe < 0)
    throw core::Error("--record", "cannot write '" + path_ + "': folder '" + folder.string() + "' is not writable");
  close(probe);
  onSignal_ = std::make_unique<core::RemoveOnSignal>(partial_);
}

Recorder::~Recorder() {
  if (impl_->writer.isOpened()) impl_->writer.release();
  std::remove(partial_.c_str());
}

void Recorder::frame(const env::InspectionEnv& env) {
  Impl& m = *impl_;
  const deck::DeckModel& model = env.deck();
  if (env.episode().seed != m.episode || m.backdrop.empty()) {
    m.episode = env.episode().seed;
    deck::Image map = deck::crackMapImage(model, env.episode().texture, env.episode().truth, {}, {}, m.width);
    cv::Mat rgb(map.height, map.width, CV_8UC3, map.data.data());
    // Even sizes keep every mp4 encoder happy.
    cv::cvtColor(rgb(cv::Rect(0, 0, map.width & ~1, map.height & ~1)), m.backdrop, cv::COLOR_RGB2BGR);
    m.scale = double(map.width) / model.length();
    if (!m.writer.isOpened()) {
      // FFmpeg only: when it cannot open the file, OpenCV's next backends print their own noise.
      m.writer.open(partial_, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), m.fps, m.backdrop.size());
      if (!m.writer.isOpened()) throw core::Error("record", "cannot write video '" + path_ + "'");
    }
  }
  cv::Mat img = m.backdrop.clone();
  for (const auto& f : env.traffic().footprints()) {
    const auto c = f.box.corners();
    drawPolygon(img, core::Polygon(c.begin(), c.end()), m.scale, {40, 40, 220}, true);
  }
  const env::EpisodeState& st = env.state();
  std::vector<cv::Point> trail;
  for (const auto& cell : st.path) trail.push_back(toPx(model.grid.centre(cell), m.scale));
  if (trail.size() > 1) cv::polylines(img, trail, false, {255, 160, 0}, 2, cv::LINE_AA);
  const auto fp = deck::footprintAt(env.camera(), model.grid.centre(st.uav)).corners();
  drawPolygon(img, core::Polygon(fp.begin(), fp.end()), m.scale, {0, 255, 255}, false);
  for (const auto& d : st.detections.all()) {
    const cv::Point c = toPx(d.detection.region.center, m.scale);
    cv::circle(img, c, 6, {0, 0, 255}, 2, cv::LINE_AA);
  }
  const env::EpisodeMetrics em = env.metrics();
  char text[160];
  std::snprintf(text, sizeof text, "t %.1f s   coverage %.1f %%   reward %.0f   detections %zu   vehicles %zu",
                st.time_s, 100.0 * em.coverage, em.total_reward, st.detections.size(), env.traffic().footprints().size());
  cv::rectangle(img, {0, 0}, {img.cols, 22}, {0, 0, 0}, cv::FILLED);
  cv::putText(img, text, {6, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1, cv::LINE_AA);
  m.writer.write(img);
  ++frames_;
}

void Recorder::finish() {
  if (finished_) return;
  if (!impl_->writer.isOpened()) throw core::Error("record", "no frames were recorded for '" + path_ + "'");
  impl_->writer.release();
  // The encoder reports no failed write (a full disk cuts the file short, without its index): the
  // finished file is opened again and must hold every frame.
  cv::VideoCapture check(partial_, cv::CAP_FFMPEG);
  const double stored = check.isOpened() ? check.get(cv::CAP_PROP_FRAME_COUNT) : 0.0;
  check.release();
  if (std::lround(stored) != frames_)
    throw core::Error("record", "cannot write '" + path_ + "': the video holds " + std::to_string(std::lround(stored)) +
                                    " of its " + std::to_string(frames_) + " frames (is the disk full?)");
  finished_ = true;
}

void Recorder::commit() {
  finish();
  std::error_code ec;
  std::filesystem::rename(partial_, path_, ec);
  if (ec) throw core::Error("record", "cannot write '" + path_ + "': " + ec.message());
}

void writeCrackMap(core::OutputDir& dir, const std::string& name, const env::InspectionEnv& env,
                   const env::EpisodeResult& result, const std::string& net, const config::GeoConfig& geo) {
  const traffic::NetLocation loc = traffic::readNetLocation(net);
  const env::EpisodeState& st = env.state();
  deck::writeCrackMap(dir.stageDir(name).string(), env.deck(), env.episode().texture, env.episode().truth,
                      env::crackMapDetections(result.detections), result.path,
                      deck::surveyCells(env.deck(), st.complete, st.queued, result.cells, st.given_up, st.revisited),
                      geo::GeoReference::forNet(loc.proj_parameter, loc.net_offset_m, geo), env.misses());
}

}  // namespace shm::experiment
