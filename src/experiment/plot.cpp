#include "experiment/plot.hpp"

#include "core/number_text.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace shm::experiment {

namespace {

const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kBar(70, 130, 180);  // RGB
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string number(double v) { return std::fabs(v) >= 100 ? core::fixed(v, 0) : core::significant(v, 2); }

/// Draws `text` rotated a quarter turn counter-clockwise (read bottom to top), centred on column
/// x with its top at row y_top, clipped to the image.
void upwardText(cv::Mat& img, const std::string& text, int x, int y_top, double scale) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(text, kFont, scale, 1, &base);
  cv::Mat strip(sz.height + base + 2, sz.width + 2, img.type(), cv::Scalar(255, 255, 255));
  cv::putText(strip, text, {1, sz.height + 1}, kFont, scale, kInk, 1, cv::LINE_AA);
  cv::Mat up;
  cv::rotate(strip, up, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = std::clamp(x - up.cols / 2, 0, img.cols - 1), y0 = std::clamp(y_top, 0, img.rows - 1);
  const cv::Rect r(x0, y0, std::min(up.cols, img.cols - x0), std::min(up.rows, img.rows - y0));
  up(cv::Rect(0, 0, r.width, r.height)).copyTo(img(r));
}

int textWidth(const std::string& text, double scale) {
  int base = 0;
  return cv::getTextSize(text, kFont, scale, 1, &base).width;
}

}  // namespace

deck::Image barChart(const std::string& title, const std::string& axis_label, const std::vector<Bar>& bars) {
  constexpr double kTitle = 0.55, kSmall = 0.4;
  const int left = 70, right = 20, top = 40, plotH = 300;
  int labels = 20;
  for (const Bar& b : bars) labels = std::max(labels, textWidth(b.label, kSmall) + 12);
  const int slot = std::clamp(600 / std::max<int>(1, int(bars.size())), 28, 80);
  const int width = std::max(left + right + slot * std::max<int>(1, int(bars.size())), left + textWidth(title, kTitle) + 10);
  const int height = top + plotH + labels;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));

  double lo = 0.0, hi = 0.0;
  for (const Bar& b : bars) {
    lo = std::min(lo, b.value - b.half);
    hi = std::max(hi, b.value + b.half);
  }
  if (hi - lo <= 0.0) hi = lo + 1.0;
  hi += 0.05 * (hi - lo);
  const auto y = [&](double v) { return top + int(std::lround((hi - v) / (hi - lo) * plotH)); };

  for (int k = 0; k <= 4; ++k) {  // five grid lines with their values
    const double v = lo + (hi - lo) * k / 4.0;
    cv::line(img, {left, y(v)}, {width - right, y(v)}, kGrid, 1);
    cv::putText(img, number(v), {24, y(v) + 4}, kFont, 0.38, kInk, 1, cv::LINE_AA);
  }
  cv::putText(img, title, {left, 22}, kFont, kTitle, kInk, 1, cv::LINE_AA);
  upwardText(img, axis_label, 12, top + plotH / 2 - textWidth(axis_label, kSmall) / 2, kSmall);

  for (size_t i = 0; i < bars.size(); ++i) {
    const Bar& b = bars[i];
    const int x0 = left + int(i) * slot + slot / 6, x1 = left + int(i + 1) * slot - slot / 6, xc = (x0 + x1) / 2;
    cv::rectangle(img, {x0, std::min(y(0), y(b.value))}, {x1, std::max(y(0), y(b.value))}, kBar, cv::FILLED);
    if (b.half > 0) {
      cv::line(img, {xc, y(b.value - b.half)}, {xc, y(b.value + b.half)}, kInk, 1);
      for (double e : {b.value - b.half, b.value + b.half}) cv::line(img, {xc - 4, y(e)}, {xc + 4, y(e)}, kInk, 1);
    }
    upwardText(img, b.label, xc, top + plotH + 6, kSmall);
  }
  cv::line(img, {left, y(0)}, {width - right, y(0)}, kInk, 1);

  deck::Image out(width, height, 3);
  std::copy(img.data, img.data + out.data.size(), out.data.begin());
  return out;
}

std::string cellLabel(const nlohmann::json& run) {
  const int cars = run.at("cars").get<int>();
  const std::string traffic = cars >= 0 ? std::to_string(cars) + " cars" : run.at("density").get<std::string>();
  return traffic + " c" + std::to_string(run.at("cracks").get<int>()) + " f" +
         std::to_string(run.at("false_cracks").get<int>()) + " " + run.at("detector").get<std::string>() + " " +
         run.at("policy").get<std::string>();
}

void writePlots(core::OutputDir& dir, const nlohmann::json& runs) {
  std::vector<Bar> reward, time, found;
  for (const nlohmann::json& j : runs) {
    const std::string label = cellLabel(j);
    reward.push_back({label, j["mean_reward"].get<double>(), j["mean_reward_ci95"].get<double>()});
    time.push_back({label, j["mean_completion_time_s"].get<double>(), j["mean_completion_time_s_ci95"].get<double>()});
    const double total = j["cracks_total"].get<double>();
    found.push_back({label, total > 0 ? j["cracks_detected"].get<double>() / total : 0.0, 0.0});
  }
  deck::writePng(dir.stage("plots/reward.png").string(), barChart("Mean episode reward (95 % CI)", "reward", reward));
  deck::writePng(dir.stage("plots/completion_time.png").string(),
                 barChart("Mean task completion time (95 % CI)", "simulated s", time));
  deck::writePng(dir.stage("plots/cracks_detected.png").string(),
                 barChart("Share of real cracks detected", "fraction", found));
}

}  // namespace shm::experiment
