#include "detect/dataset.hpp"

#include "core/error.hpp"
#include "detect/cv_view.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace shm::detect {

namespace fs = std::filesystem;

namespace {

bool isImage(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

std::string contents(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename().string() + (e.is_directory() ? "/" : ""));
  std::sort(names.begin(), names.end());
  if (names.empty()) return "it is empty";
  std::string out = "it holds ";
  for (size_t i = 0; i < names.size() && i < 6; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > 6) out += ", ...";
  return out;
}

void addClass(const fs::path& root, const char* cls, bool crack, std::vector<Sample>& out) {
  const fs::path dir = root / cls;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw core::Error("dataset", "no " + std::string(cls) + "/ folder in " + root.string() + " (" + contents(root) + ")");
  std::vector<std::string> paths;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && isImage(e.path())) paths.push_back(e.path().string());
  if (ec) throw core::Error("dataset", "cannot list " + dir.string() + ": " + ec.message());
  if (paths.empty()) throw core::Error("dataset", "no png or jpg images in " + dir.string());
  std::sort(paths.begin(), paths.end());
  for (std::string& p : paths) out.push_back({std::move(p), crack});
}

}  // namespace

std::vector<Sample> listDataset(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw core::Error("dataset", "no dataset folder " + dir);
  std::vector<Sample> out;
  addClass(dir, "Positive", true, out);
  addClass(dir, "Negative", false, out);
  return out;
}

deck::Image loadSample(const std::string& path, int side) {
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    bgr.release();  // a decoder that throws on a corrupt file is reported like one that returns empty
  }
  if (bgr.empty()) throw core::Error("dataset", "cannot read image " + path + " (missing, unreadable or corrupt)");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  if (side > 0 && (rgb.cols != side || rgb.rows != side)) {
    cv::Mat small;
    const bool shrink = rgb.cols > side || rgb.rows > side;
    cv::resize(rgb, small, cv::Size(side, side), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
    rgb = small;
  }
  return toImage(rgb);
}

std::vector<Sample> splitEvery(const std::vector<Sample>& all, int stride, int offset) {
  std::vector<Sample> out;
  int pos = 0, neg = 0;
  for (const Sample& s : all)
    if (((s.crack ? pos++ : neg++) % stride) == offset) out.push_back(s);
  return out;
}

std::vector<Sample> splitRest(const std::vector<Sample>& all, int stride, int offset) {
  std::vector<Sample> out;
  int pos = 0, neg = 0;
  for (const Sample& s : all)
    if (((s.crack ? pos++ : neg++) % stride) != offset) out.push_back(s);
  return out;
}

}  // namespace shm::detect
