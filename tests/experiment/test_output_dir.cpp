#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "experiment/output_dir.hpp"

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using shm::experiment::OutputDir;

namespace {
fs::path freshDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("shm_test_out_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}
}  // namespace

TEST_CASE("files appear in --out only on commit", "[experiment]") {
  fs::path out = freshDir("commit");
  {
    OutputDir dir(out / "run");
    dir.writeText("summary.json", "{}\n");
    dir.writeText("maps/a.csv", "x\n");
    CHECK_FALSE(fs::exists(out / "run" / "summary.json"));
    dir.commit();
  }
  CHECK(fs::exists(out / "run" / "summary.json"));
  CHECK(fs::exists(out / "run" / "maps" / "a.csv"));
  // No staging directory is left behind.
  size_t entries = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(out)) ++entries;
  CHECK(entries == 1);
  fs::remove_all(out);
}

TEST_CASE("an abandoned run leaves nothing in --out", "[experiment]") {
  fs::path out = freshDir("abandon");
  {
    OutputDir dir(out / "run");
    dir.writeText("summary.json", "{}\n");
  }
  CHECK_FALSE(fs::exists(out / "run"));
  size_t entries = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(out)) ++entries;
  CHECK(entries == 0);
  fs::remove_all(out);
}

TEST_CASE("an --out that is a file or unwritable is refused", "[experiment]") {
  fs::path out = freshDir("file");
  fs::create_directories(out);
  std::ofstream(out / "f") << "x";
  CHECK_THROWS_WITH(OutputDir(out / "f"), Catch::Matchers::Contains("is not a directory"));
  CHECK_THROWS_AS(OutputDir("/proc/shm_cannot_write/run"), shm::core::Error);
  fs::remove_all(out);
}
