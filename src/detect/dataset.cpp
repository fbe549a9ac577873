#include "detect/dataset.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/number_text.hpp"
#include "core/stderr_capture.hpp"
#include "core/size_limit.hpp"
#include "detect/cv_view.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <iterator>

namespace shm::detect {

namespace fs = std::filesystem;

namespace {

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

void requireFolder(const fs::path& root, const char* cls) {
  std::error_code ec;
  if (!fs::is_directory(root / cls, ec))
    throw core::Error("dataset", "no " + std::string(cls) + "/ folder in " + root.string() + " (" + contents(root) + ")");
}

// An image entry must be a regular file: a link may lead out of the set or to a device, and a
// pipe or device never ends; either would change or stall the set without a word.
void requireRegular(const fs::directory_entry& e) {
  std::error_code ec;
  if (e.is_symlink(ec)) throw core::Error("dataset", e.path().string() + " is a symbolic link; dataset images must be regular files");
  if (!e.is_regular_file(ec)) throw core::Error("dataset", e.path().string() + " is not a regular file");
}

void addClass(const fs::path& root, const char* cls, bool crack, std::vector<Sample>& out) {
  const fs::path dir = root / cls;
  std::error_code ec;
  std::vector<std::string> paths;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (isImageName(e.path())) {
      requireRegular(e);
      paths.push_back(e.path().string());
    }
  if (ec) throw core::Error("dataset", "cannot list " + dir.string() + ": " + ec.message());
  if (paths.empty()) throw core::Error("dataset", "no png or jpg images in " + dir.string());
  std::sort(paths.begin(), paths.end());
  for (std::string& p : paths) out.push_back({std::move(p), crack});
}

std::uint32_t crc32(const std::uint8_t* p, size_t n) {  // PNG's CRC (ISO 3309), bitwise: chunks are small
  std::uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t be32(const std::uint8_t* p) { return std::uint32_t(p[0]) << 24 | p[1] << 16 | p[2] << 8 | p[3]; }

// Why the bytes are not a whole PNG or JPEG, or "" when they look whole. The codecs print their
// own complaints to stderr and decode truncated files partially, so broken files are caught here
// and reported once, by name.
std::string containerProblem(const std::vector<std::uint8_t>& b) {
  static const std::uint8_t png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (b.size() >= 8 && std::equal(png, png + 8, b.begin())) {
    size_t at = 8;
    while (at + 12 <= b.size()) {
      const std::uint32_t len = be32(&b[at]);
      if (len > b.size() - at - 12) return "truncated PNG chunk";
      if (crc32(&b[at + 4], len + 4) != be32(&b[at + 8 + len])) return "PNG chunk checksum mismatch";
      if (std::equal(b.begin() + long(at) + 4, b.begin() + long(at) + 8, "IEND")) return "";
      at += 12 + len;
    }
    return "truncated PNG (no IEND chunk)";
  }
  if (b.size() >= 4 && b[0] == 0xFF && b[1] == 0xD8) {
    size_t end = b.size();
    while (end > 2 && b[end - 1] != 0xD9) --end;  // trailing padding after EOI is common
    return end > 2 && b[end - 2] == 0xFF ? "" : "truncated JPEG (no end marker)";
  }
  return "not a PNG or JPEG file";
}

std::uint32_t be16(const std::uint8_t* p) { return std::uint32_t(p[0]) << 8 | p[1]; }

// Width and height from a PNG's IHDR or a JPEG's first frame header, or {0, 0} when the header
// does not say: read before decoding, so an image too large to decode is refused without trying.
std::array<std::uint32_t, 2> headerSize(const std::vector<std::uint8_t>& b) {
  if (b.size() >= 24 && std::equal(b.begin() + 12, b.begin() + 16, "IHDR")) return {be32(&b[16]), be32(&b[20])};
  if (b.size() < 4 || b[0] != 0xFF || b[1] != 0xD8) return {0, 0};
  size_t at = 2;
  while (at + 4 <= b.size() && b[at] == 0xFF) {
    const std::uint8_t m = b[at + 1];
    if (m == 0xFF) {  // fill byte before a marker
      ++at;
      continue;
    }
    if (m == 0x01 || (m >= 0xD0 && m <= 0xD8)) {  // markers without a length
      at += 2;
      continue;
    }
    const bool frame = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
    if (frame && at + 9 <= b.size()) return {be16(&b[at + 7]), be16(&b[at + 5])};
    at += 2 + be16(&b[at + 2]);
  }
  return {0, 0};
}

}  // namespace

bool isImageName(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

void createClassFolders(const std::string& dir) {
  for (const char* cls : {"Positive", "Negative"}) {
    std::error_code ec;
    fs::create_directories(fs::path(dir) / cls, ec);
    if (ec) throw core::Error("dataset", "cannot create " + (fs::path(dir) / cls).string() + ": " + ec.message());
  }
}

std::vector<Sample> listDataset(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw core::Error("dataset", "no dataset folder " + dir);
  // Both folders first: a mislabelled set is named as such before any folder is read.
  requireFolder(dir, "Positive");
  requireFolder(dir, "Negative");
  std::vector<Sample> out;
  addClass(dir, "Positive", true, out);
  addClass(dir, "Negative", false, out);
  return out;
}

deck::Image loadSample(const std::string& path, int side, double max_image_mb) {
  // The file is held to the decoded limit too: a compressed image is smaller than its pixels.
  const std::string file = core::readInputFile(path, "dataset", std::uint64_t(std::min(max_image_mb * 1e6, 9e18)),
                                               "limits.max_image_mb = " + core::significant(max_image_mb, 3));
  const std::vector<std::uint8_t> bytes(file.begin(), file.end());
  if (const std::string why = containerProblem(bytes); !why.empty())
    throw core::Error("dataset", "cannot read image " + path + ": " + why);
  const auto [w, h] = headerSize(bytes);
  if (w == 0 || h == 0) throw core::Error("dataset", "cannot read image " + path + ": no image size in its header");
  core::requireWithin({"dataset", "decoded image", path + " (header: " + std::to_string(w) + " x " + std::to_string(h) + " px)",
                       double(w), double(h), 3.0, max_image_mb, "limits.max_image_mb"});
  cv::Mat bgr;
  // libpng and libjpeg print their own complaints: caught, and part of the one error line.
  core::StderrCapture capture;
  try {
    bgr = cv::imdecode(bytes, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    bgr.release();  // a decoder that throws is reported like one that returns nothing
  }
  const std::string said = capture.finish();
  if (bgr.empty())
    throw core::Error("dataset", "cannot read image " + path + ": the decoder rejected it" +
                                     (said.empty() ? "" : " (" + core::foldLines(said) + ")"));
  std::fputs(said.c_str(), stderr);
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

long fileNumber(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  size_t k = 0;
  long n = 0;
  for (; k < name.size() && k < 15 && std::isdigit(static_cast<unsigned char>(name[k])); ++k) n = 10 * n + (name[k] - '0');
  return k > 0 ? n : -1;
}

NumberBlocks splitByNumber(const std::vector<Sample>& all, long validation_from, long test_from) {
  if (validation_from <= 0 || test_from < validation_from)
    throw core::Error("dataset", "number blocks need 0 < validation_from <= test_from, got " + std::to_string(validation_from) +
                                     " and " + std::to_string(test_from));
  NumberBlocks b;
  for (const Sample& s : all) {
    const long n = fileNumber(s.path);
    if (n < 0) throw core::Error("dataset", s.path + ": the file name starts with no number to split the set by");
    (n < validation_from ? b.train : n < test_from ? b.validation : b.test).push_back(s);
  }
  return b;
}

NumberBlocks writeNumberBlocks(const std::string& dir, const std::string& out, long validation_from, long test_from) {
  NumberBlocks b = splitByNumber(listDataset(dir), validation_from, test_from);
  for (auto [part, samples] : {std::pair{"train", &b.train}, {"validation", &b.validation}, {"test", &b.test}}) {
    const fs::path root = fs::path(out) / part;
    createClassFolders(root.string());
    for (Sample& s : *samples) {
      const fs::path to = root / (s.crack ? "Positive" : "Negative") / fs::path(s.path).filename();
      std::error_code ec;
      fs::copy_file(s.path, to, fs::copy_options::overwrite_existing, ec);
      if (ec) throw core::Error("dataset", "cannot copy " + s.path + " to " + to.string() + ": " + ec.message());
      s.path = to.string();
    }
  }
  return b;
}

}  // namespace shm::detect
