#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "core/output_dir.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;
using shm::core::OutputDir;

namespace {
fs::path freshDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("shm_test_out_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

size_t entries(const fs::path& dir) {
  size_t n = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A folder committed by `tool` holding summary.json and maps/a.csv.
void commitRun(const fs::path& out, const std::string& tool) {
  OutputDir dir(out, tool);
  dir.writeText("summary.json", "{}\n");
  dir.writeText("maps/a.csv", "x\n");
  dir.commit();
}
}  // namespace

TEST_CASE("files appear in --out only on commit", "[core]") {
  fs::path out = freshDir("commit");
  {
    OutputDir dir(out / "run", "shm_cosim");
    dir.writeText("summary.json", "{}\n");
    dir.writeText("maps/a.csv", "x\n");
    CHECK_FALSE(fs::exists(out / "run" / "summary.json"));
    dir.commit();
  }
  CHECK(fs::exists(out / "run" / "summary.json"));
  CHECK(fs::exists(out / "run" / "maps" / "a.csv"));
  CHECK(entries(out) == 1);  // no staging folder is left behind
  fs::remove_all(out);
}

TEST_CASE("the manifest names the tool and every file it wrote", "[core]") {
  fs::path out = freshDir("manifest");
  commitRun(out, "shm_cosim");
  const std::string m = slurp(out / shm::core::kManifest);
  CHECK(m.find("tool shm_cosim\n") != std::string::npos);
  CHECK(m.find("file summary.json\n") != std::string::npos);
  CHECK(m.find("dir maps\n") != std::string::npos);
  CHECK(m.find("file maps/a.csv\n") != std::string::npos);
  CHECK(shm::core::manifestFiles(out, "shm_cosim").size() == 3);
  CHECK(shm::core::manifestFiles(out, "shm_report").empty());
  fs::remove_all(out);
}

TEST_CASE("an abandoned run leaves nothing in --out", "[core]") {
  fs::path out = freshDir("abandon");
  {
    OutputDir dir(out / "run", "shm_cosim");
    dir.writeText("summary.json", "{}\n");
  }
  CHECK_FALSE(fs::exists(out / "run"));
  CHECK(entries(out) == 0);
  fs::remove_all(out);
}

TEST_CASE("an --out that is a file, a link or unwritable is refused", "[core]") {
  fs::path out = freshDir("file");
  fs::create_directories(out / "d");
  std::ofstream(out / "f") << "x";
  fs::create_directory_symlink(out / "d", out / "link");
  CHECK_THROWS_WITH(OutputDir(out / "f", "shm_cosim"), Catch::Matchers::Contains("is not a directory"));
  CHECK_THROWS_WITH(OutputDir(out / "link", "shm_cosim"), Catch::Matchers::Contains("symbolic link"));
  CHECK_THROWS_AS(OutputDir("/proc/shm_cannot_write/run", "shm_cosim"), shm::core::Error);
  fs::remove_all(out);
}

TEST_CASE("a user's folder is never replaced, even one holding a summary.json", "[core]") {
  fs::path out = freshDir("user");
  fs::create_directories(out / "src");
  std::ofstream(out / "summary.json") << "{}";
  std::ofstream(out / "thesis.txt") << "chapter 1";
  std::ofstream(out / "src" / "main.c") << "int main(){}";
  CHECK_THROWS_WITH(OutputDir(out, "shm_cosim"), Catch::Matchers::Contains("no shm_cosim run wrote"));
  CHECK(slurp(out / "thesis.txt") == "chapter 1");
  CHECK(slurp(out / "src" / "main.c") == "int main(){}");
  CHECK(entries(out) == 3);  // no staging folder beside it either
  fs::remove_all(out);
}

TEST_CASE("a folder the tool wrote is replaced whole; one a user added to is refused", "[core]") {
  fs::path out = freshDir("rerun");
  commitRun(out, "shm_cosim");
  {
    OutputDir dir(out, "shm_cosim");
    dir.writeText("summary.json", "{\"runs\": []}\n");
    dir.commit();
  }
  CHECK(slurp(out / "summary.json") == "{\"runs\": []}\n");
  CHECK_FALSE(fs::exists(out / "maps"));  // the earlier run's files went with it, not mixed in

  std::ofstream(out / "notes.txt") << "mine";
  CHECK_THROWS_WITH(OutputDir(out, "shm_cosim"), Catch::Matchers::Contains("'notes.txt'"));
  CHECK(slurp(out / "notes.txt") == "mine");
  fs::remove_all(out);
}

TEST_CASE("one tool does not replace another tool's folder", "[core]") {
  fs::path out = freshDir("other");
  commitRun(out, "shm_cosim");
  CHECK_THROWS_WITH(OutputDir(out, "shm_report"), Catch::Matchers::Contains("holds the output of shm_cosim"));
  CHECK_THROWS_WITH(OutputDir(out, "shm_report", "--make-dataset"), Catch::Matchers::StartsWith("--make-dataset: "));
  CHECK(fs::exists(out / "maps" / "a.csv"));
  fs::remove_all(out);
}

TEST_CASE("a manifest that lies about a file's kind or lists nothing does not open the folder", "[core]") {
  fs::path out = freshDir("forged");
  fs::create_directories(out);
  std::ofstream(out / "data.bin") << "precious";
  std::ofstream(out / shm::core::kManifest) << "tool shm_cosim\nfile data.bin\n";  // no header line
  CHECK_THROWS_AS(OutputDir(out, "shm_cosim"), shm::core::Error);
  CHECK(slurp(out / "data.bin") == "precious");
  fs::remove_all(out);
}
