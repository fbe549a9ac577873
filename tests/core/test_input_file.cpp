#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "core/input_file.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <climits>
#include <sys/stat.h>

using namespace shm::core;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

fs::path freshDir(const char* name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void write(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

}  // namespace

TEST_CASE("a regular file within its cap is read whole", "[core]") {
  const fs::path d = freshDir("shm_core_input_ok");
  const std::string bytes("a: 1\n\0b: 2\n", 11);
  write(d / "a.yaml", bytes);
  CHECK(readInputFile((d / "a.yaml").string(), "config", 11) == bytes);
  CHECK(readInputHead((d / "a.yaml").string(), "config", 4) == "a: 1");
  write(d / "empty", "");
  CHECK(readInputFile((d / "empty").string(), "config", 0).empty());
  CHECK_NOTHROW(checkInputFile((d / "a.yaml").string(), "--net"));
  fs::remove_all(d);
}

TEST_CASE("a file over its cap is refused before it is read, naming the cap", "[core]") {
  const fs::path d = freshDir("shm_core_input_cap");
  write(d / "big", std::string(3'000'001, 'x'));
  CHECK(errorOf([&] { readInputFile((d / "big").string(), "config", 3'000'000); }) ==
        "config: cannot read '" + (d / "big").string() + "': 3000001 bytes, over the 3 MB this input may have");
  CHECK_THAT(errorOf([&] { readInputFile((d / "big").string(), "dataset", 1000, "limits.max_image_mb = 0.001"); }),
             Contains("3000001 bytes, over limits.max_image_mb = 0.001"));
  fs::remove_all(d);
}

TEST_CASE("a FIFO, a device and a directory are refused at once, naming what they are", "[core]") {
  const fs::path d = freshDir("shm_core_input_special");
  REQUIRE(::mkfifo((d / "fifo").c_str(), 0600) == 0);  // no writer: a blocking open would never return
  const auto t0 = std::chrono::steady_clock::now();
  CHECK(errorOf([&] { readInputFile((d / "fifo").string(), "config", kMaxConfigBytes); }) ==
        "config: cannot read '" + (d / "fifo").string() + "': a FIFO (named pipe), not a regular file");
  CHECK_THAT(errorOf([&] { readInputHead((d / "fifo").string(), "net", 10); }), Contains("a FIFO"));
  CHECK_THAT(errorOf([&] { checkInputFile((d / "fifo").string(), "--net"); }), Contains("--net: cannot read"));
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
  // /dev/zero never ends and /dev/urandom neither: refused before a byte is read.
  CHECK(errorOf([] { readInputFile("/dev/zero", "model", kMaxModelBytes); }) ==
        "model: cannot read '/dev/zero': a character device, not a regular file");
  CHECK_THAT(errorOf([] { readInputFile("/dev/urandom", "config", kMaxConfigBytes); }), Contains("a character device"));
  CHECK_THAT(errorOf([&] { readInputFile(d.string(), "config", kMaxConfigBytes); }), Contains("a directory, not a regular file"));
  fs::remove_all(d);
}

TEST_CASE("a missing file and a path too long for the system name the right cause", "[core]") {
  CHECK(errorOf([] { readInputFile("/nonexistent/x.yaml", "config", 10); }) ==
        "config: cannot read '/nonexistent/x.yaml': No such file or directory");
  const std::string longPath = "/tmp/" + std::string(PATH_MAX + 10, 'a');
  const std::string e = errorOf([&] { readInputFile(longPath, "config", 10); });
  CHECK_THAT(e, Contains("the path is " + std::to_string(longPath.size()) + " bytes, over the system's PATH_MAX of " +
                         std::to_string(PATH_MAX)));
  CHECK(e.size() < 600);  // the path is quoted cut, not whole
  CHECK_THAT(errorOf([] { checkInputFile("/tmp/" + std::string(NAME_MAX + 1, 'b'), "--net"); }),
             Contains("a name in the path is over the system's NAME_MAX of " + std::to_string(NAME_MAX) + " bytes"));
}
