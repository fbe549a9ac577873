#include "core/error.hpp"
#include "detect/dataset.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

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
