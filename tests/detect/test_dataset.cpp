#include "core/error.hpp"
#include "core/stderr_capture.hpp"
#include "detect/dataset.hpp"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

using namespace shm;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string errorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

std::vector<std::uint8_t> bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& p, const std::vector<std::uint8_t>& b) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

void put(std::vector<std::uint8_t>& b, size_t at, std::uint32_t v, int bytes) {
  for (int k = 0; k < bytes; ++k) b[at + size_t(k)] = std::uint8_t(v >> (8 * (bytes - 1 - k)));
}

// A real PNG whose header claims `side` x `side` pixels, its IHDR checksum fixed so only the
// size is hostile (a 32000 x 32000 bomb compresses to about a megabyte; the header is enough).
std::vector<std::uint8_t> pngClaiming(const fs::path& dir, std::uint32_t side) {
  deck::writePng((dir / "seed.png").string(), deck::Image(16, 16, 3, 100));
  std::vector<std::uint8_t> b = bytesOf(dir / "seed.png");
  put(b, 16, side, 4);
  put(b, 20, side, 4);
  std::uint32_t c = 0xFFFFFFFFu;  // CRC over "IHDR" and its 13 data bytes
  for (size_t i = 12; i < 29; ++i) {
    c ^= b[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  put(b, 29, c ^ 0xFFFFFFFFu, 4);
  return b;
}

// A real JPEG whose frame header claims `side` x `side` pixels.
std::vector<std::uint8_t> jpegClaiming(const fs::path& dir, std::uint32_t side) {
  deck::writePng((dir / "seed.jpg").string(), deck::Image(16, 16, 3, 100));
  std::vector<std::uint8_t> b = bytesOf(dir / "seed.jpg");
  for (size_t i = 2; i + 9 < b.size(); ++i)
    if (b[i] == 0xFF && b[i + 1] == 0xC0) {
      put(b, i + 5, side, 2);
      put(b, i + 7, side, 2);
      break;
    }
  return b;
}

}  // namespace

TEST_CASE("the dataset reader names a missing or empty class folder", "[detect]") {
  const fs::path d = freshDir("shm_detect_ds_empty");
  fs::create_directories(d / "Positive");
  fs::create_directories(d / "Cracked");
  std::string msg = errorOf([&] { detect::listDataset(d.string()); });
  CHECK(msg.find("Negative/") != std::string::npos);
  CHECK(msg.find("Cracked/") != std::string::npos);  // says what it found instead

  fs::create_directories(d / "Negative");
  deck::writePng((d / "Negative" / "a.png").string(), deck::Image(8, 8, 3, 100));
  msg = errorOf([&] { detect::listDataset(d.string()); });
  CHECK(msg.find((d / "Positive").string()) != std::string::npos);
  CHECK(msg.find("no png or jpg") != std::string::npos);

  CHECK(errorOf([&] { detect::listDataset((d / "nowhere").string()); }).find("nowhere") != std::string::npos);
  fs::remove_all(d);
}

TEST_CASE("the dataset reader rejects a corrupt image naming the file", "[detect]") {
  const fs::path d = freshDir("shm_detect_ds_corrupt");
  const fs::path bad = d / "broken.png";
  std::ofstream(bad) << "\x89PNG\r\n\x1a\n this is not an image";
  const std::string msg = errorOf([&] { detect::loadSample(bad.string(), 64); });
  CHECK(msg.find(bad.string()) != std::string::npos);
  CHECK(msg.rfind("dataset:", 0) == 0);

  // A real image cut short is caught too (decoders would return its top half).
  const fs::path whole = d / "whole.png", cut = d / "cut.png";
  deck::writePng(whole.string(), deck::Image(64, 64, 3, 120));
  fs::copy_file(whole, cut);
  fs::resize_file(cut, fs::file_size(whole) - 20);
  CHECK(errorOf([&] { detect::loadSample(cut.string()); }).find("cut.png") != std::string::npos);
  CHECK(detect::loadSample(whole.string()).width == 64);
  CHECK(errorOf([&] { detect::loadSample((d / "missing.png").string()); }).find("missing.png") != std::string::npos);
  fs::remove_all(d);
}

TEST_CASE("a decoder's own complaint is part of the one error, not a line of its own", "[detect]") {
  const fs::path d = freshDir("shm_detect_ds_decoder");
  deck::writePng((d / "whole.png").string(), deck::Image(64, 64, 3, 120));
  std::vector<std::uint8_t> b = bytesOf(d / "whole.png");
  // The IDAT chunk keeps half its data under a checksum that matches: a whole file to every check
  // but the decoder's, which stops short and says so through libpng.
  const auto idat = std::search(b.begin(), b.end(), std::begin("IDAT"), std::end("IDAT") - 1) - b.begin();
  const std::uint32_t len = std::uint32_t(b[idat - 4]) << 24 | b[idat - 3] << 16 | b[idat - 2] << 8 | b[idat - 1];
  std::vector<std::uint8_t> cut(b.begin(), b.begin() + idat + 4 + len / 2);
  put(cut, size_t(idat - 4), len / 2, 4);
  std::uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = size_t(idat); i < cut.size(); ++i) {
    crc ^= cut[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  cut.resize(cut.size() + 4);
  put(cut, cut.size() - 4, crc ^ 0xFFFFFFFFu, 4);
  cut.insert(cut.end(), b.end() - 12, b.end());  // IEND
  writeBytes(d / "short.png", cut);
  core::StderrCapture around;  // what reaches this process's stderr during the load
  const std::string msg = errorOf([&] { detect::loadSample((d / "short.png").string()); });
  CHECK(around.finish().empty());
  CHECK_THAT(msg, Catch::Contains("short.png: the decoder rejected it (libpng"));
  CHECK(msg.find('\n') == std::string::npos);
  fs::remove_all(d);
}

TEST_CASE("the dataset reader takes any size, png and jpg, and resizes to the input side", "[detect]") {
  const fs::path d = freshDir("shm_detect_ds_sizes");
  fs::create_directories(d / "Positive");
  fs::create_directories(d / "Negative");
  deck::Image big(300, 200, 3, 90);
  deck::writePng((d / "Positive" / "b.png").string(), big);
  deck::writePng((d / "Positive" / "a.JPG").string(), deck::Image(50, 50, 3, 200));
  deck::writePng((d / "Negative" / "c.jpeg").string(), deck::Image(64, 64, 1, 30));
  std::ofstream(d / "Negative" / "notes.txt") << "ignored";
  const auto samples = detect::listDataset(d.string());
  REQUIRE(samples.size() == 3);
  CHECK(samples[0].path.find("a.JPG") != std::string::npos);  // sorted, positives first
  CHECK(samples[0].crack);
  CHECK_FALSE(samples[2].crack);
  const deck::Image r = detect::loadSample(samples[1].path, 227);
  CHECK(r.width == 227);
  CHECK(r.height == 227);
  CHECK(r.channels == 3);
  CHECK(int(r.at(100, 100, 1)) == 90);
  CHECK(detect::loadSample(samples[2].path).channels == 3);  // grey files come back RGB
  fs::remove_all(d);
}

TEST_CASE("an image too large to decode is refused from its header, before decoding", "[detect]") {
  const fs::path d = freshDir("shm_detect_ds_bomb");
  writeBytes(d / "bomb.png", pngClaiming(d, 32000));
  writeBytes(d / "bomb.jpg", jpegClaiming(d, 30000));
  writeBytes(d / "fine.png", pngClaiming(d, 16));
  const std::string png = errorOf([&] { detect::loadSample((d / "bomb.png").string()); });
  CHECK_THAT(png, Catch::Contains("bomb.png (header: 32000 x 32000 px)"));
  CHECK_THAT(png, Catch::Contains("3.07e+03 MB), over limits.max_image_mb = 64"));
  CHECK_THAT(errorOf([&] { detect::loadSample((d / "bomb.jpg").string()); }), Catch::Contains("30000 x 30000 px"));
  CHECK(detect::loadSample((d / "fine.png").string()).width == 16);
  // The limit is the caller's: 16 x 16 RGB is 768 bytes, and so is the file's own size checked.
  CHECK_THAT(errorOf([&] { detect::loadSample((d / "fine.png").string(), 0, 0.0005); }),
             Catch::Contains("over limits.max_image_mb = 0.0005"));
  fs::remove_all(d);
}

TEST_CASE("symbolic links and non-regular files in a dataset are refused naming them", "[detect]") {
  const fs::path d = freshDir("shm_detect_ds_links");
  fs::create_directories(d / "Positive");
  fs::create_directories(d / "Negative");
  deck::writePng((d / "Positive" / "a.png").string(), deck::Image(8, 8, 3, 100));
  deck::writePng((d / "Negative" / "b.png").string(), deck::Image(8, 8, 3, 100));
  REQUIRE(detect::listDataset(d.string()).size() == 2);
  fs::create_symlink(d / "Positive" / "a.png", d / "Positive" / "link.png");
  CHECK_THAT(errorOf([&] { detect::listDataset(d.string()); }), Catch::Contains("link.png is a symbolic link"));
  fs::remove(d / "Positive" / "link.png");
  REQUIRE(::mkfifo((d / "Negative" / "pipe.jpg").c_str(), 0600) == 0);  // reading it would never end
  REQUIRE_THAT(errorOf([&] { detect::listDataset(d.string()); }), Catch::Contains("pipe.jpg is not a regular file"));
  CHECK_THAT(errorOf([&] { detect::loadSample((d / "Negative" / "pipe.jpg").string()); }),
             Catch::Contains("not a regular file"));
  fs::remove_all(d);
}

TEST_CASE("splits are disjoint, interleaved per class and cover the set", "[detect]") {
  std::vector<detect::Sample> all;
  for (const char* p : {"p0", "p1", "p2", "p3", "p4", "p5", "p6", "p7", "p8", "p9"}) all.push_back({p, true});
  for (const char* n : {"n0", "n1", "n2", "n3", "n4"}) all.push_back({n, false});
  const auto test = detect::splitEvery(all, 5, 0), train = detect::splitRest(all, 5, 0);
  CHECK(test.size() == 3);  // p0, p5, n0
  CHECK(train.size() == 12);
  CHECK(test[1].path == "p5");
  CHECK(test[2].path == "n0");
}

TEST_CASE("image names are png, jpg or jpeg in any case", "[detect]") {
  for (const char* name : {"a.png", "dir/b.JPG", "c.Jpeg", "d.tar.png"}) CHECK(detect::isImageName(name));
  for (const char* name : {"a.gif", "png", "b.png.txt", "c.", ".jpgx"}) CHECK_FALSE(detect::isImageName(name));
}

TEST_CASE("class folders are created for a set to be written, and a blocked one is named", "[detect]") {
  const fs::path d = freshDir("shm_detect_ds_classes");
  detect::createClassFolders((d / "new" / "set").string());
  CHECK(fs::is_directory(d / "new" / "set" / "Positive"));
  CHECK(fs::is_directory(d / "new" / "set" / "Negative"));
  detect::createClassFolders((d / "new" / "set").string());  // folders already there: nothing to do
  std::ofstream(d / "blocked").put('x');                     // a file where the set's folder would go
  CHECK_THAT(errorOf([&] { detect::createClassFolders((d / "blocked").string()); }),
             Catch::Contains("cannot create " + (d / "blocked" / "Positive").string()));
  fs::remove_all(d);
}

TEST_CASE("file numbers are the digits a name starts with", "[detect]") {
  CHECK(detect::fileNumber("set/Positive/00123.jpg") == 123);
  CHECK(detect::fileNumber("00123_1.jpg") == 123);
  CHECK(detect::fileNumber("20000.png") == 20000);
  CHECK(detect::fileNumber("set/Negative/img_7.png") == -1);
}

TEST_CASE("number blocks split by file number, not by position, and refuse unnumbered names", "[detect]") {
  std::vector<detect::Sample> all;
  for (const char* p : {"P/00001.jpg", "P/00011_1.jpg", "P/00012.jpg", "P/00020.jpg"}) all.push_back({p, true});
  for (const char* n : {"N/00003.jpg", "N/00015.jpg", "N/00030.jpg"}) all.push_back({n, false});
  const detect::NumberBlocks b = detect::splitByNumber(all, 12, 20);
  REQUIRE(b.train.size() == 3);  // 1, 11_1 and 3
  REQUIRE(b.validation.size() == 2);
  REQUIRE(b.test.size() == 2);   // 20 and 30
  CHECK(b.train[1].path == "P/00011_1.jpg");
  CHECK(b.validation[0].path == "P/00012.jpg");
  CHECK(b.validation[1].path == "N/00015.jpg");
  CHECK(b.test[0].path == "P/00020.jpg");
  CHECK_FALSE(b.test[1].crack);
  all.push_back({"N/extra.jpg", false});
  CHECK_THAT(errorOf([&] { detect::splitByNumber(all, 12, 20); }), Catch::Contains("N/extra.jpg"));
  CHECK_THAT(errorOf([&] { detect::splitByNumber({}, 20, 12); }), Catch::Contains("got 20 and 12"));
}

TEST_CASE("number blocks are copied into train, validation and test folders that read back", "[detect]") {
  const fs::path d = freshDir("shm_detect_ds_blocks");
  detect::createClassFolders((d / "set").string());
  for (int n : {1, 5, 9}) deck::writePng((d / "set" / "Positive" / ("0000" + std::to_string(n) + ".png")).string(), deck::Image(8, 8, 1, 50));
  for (int n : {2, 6}) deck::writePng((d / "set" / "Negative" / ("0000" + std::to_string(n) + ".png")).string(), deck::Image(8, 8, 1, 200));
  const detect::NumberBlocks b = detect::writeNumberBlocks((d / "set").string(), (d / "out").string(), 5, 9);
  CHECK(b.train.size() == 2);
  CHECK(detect::listDataset((d / "out" / "train").string()).size() == 2);
  CHECK(detect::listDataset((d / "out" / "validation").string()).size() == 2);  // 5 and 6
  CHECK(fs::exists(d / "out" / "test" / "Positive" / "00009.png"));
  CHECK(b.test[0].path == (d / "out" / "test" / "Positive" / "00009.png").string());
  // The test block has no negative, and a set without one is refused when read.
  CHECK_THAT(errorOf([&] { detect::listDataset((d / "out" / "test").string()); }), Catch::Contains("no png or jpg images"));
  fs::remove_all(d);
}
