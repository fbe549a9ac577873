#include "deck/image.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

namespace shm::deck {

void writePng(const std::string& path, const Image& image) {
  if (image.channels != 1 && image.channels != 3)
    throw core::Error("deck", "cannot write " + path + ": " + std::to_string(image.channels) + " channels");
  const cv::Mat view(image.height, image.width, image.channels == 1 ? CV_8UC1 : CV_8UC3,
                     const_cast<std::uint8_t*>(image.data.data()));
  cv::Mat out = view;
  if (image.channels == 3) cv::cvtColor(view, out, cv::COLOR_RGB2BGR);  // OpenCV writes BGR
  // Encoded in memory and written by core::writeFile: a full disk is an error naming the file, not
  // libpng's own line on stderr and a cut file.
  std::vector<uchar> bytes;
  bool ok = false;
  try {
    const std::string ext = std::filesystem::path(path).extension().string();
    ok = cv::imencode(ext.empty() ? ".png" : ext, out, bytes);  // the format by its name, as imwrite picks it
  } catch (const cv::Exception& e) {
    throw core::Error("deck", "cannot write " + path + ": " + e.what());
  }
  if (!ok) throw core::Error("deck", "cannot write " + path);
  core::writeFile(path, std::string(bytes.begin(), bytes.end()));
}

Image readImage(const std::string& path, int channels) {
  const std::string file = core::readInputFile(path, "deck", core::kMaxResultBytes);
  cv::Mat m;
  try {
    m = cv::imdecode(cv::_InputArray(file.data(), int(file.size())), channels == 1 ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    m.release();  // a decoder that throws is reported like one that returns nothing
  }
  if (m.empty()) throw core::Error("deck", "cannot read image " + path + ": the decoder rejected it");
  cv::Mat rgb = m;
  if (channels == 3) cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
  Image img(rgb.cols, rgb.rows, channels);
  for (int r = 0; r < rgb.rows; ++r)
    std::copy(rgb.ptr<std::uint8_t>(r), rgb.ptr<std::uint8_t>(r) + size_t(rgb.cols) * channels, img.row(r));
  return img;
}

}  // namespace shm::deck
