#include <catch2/catch.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace shm::core;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("an atomic write replaces the file whole and leaves no temporary", "[core]") {
  const fs::path d = fs::temp_directory_path() / "shm_core_atomic";
  fs::remove_all(d);
  fs::create_directories(d);
  const fs::path f = d / "a.txt";
  writeFileAtomic(f.string(), "first");
  CHECK(read(f) == "first");
  writeFileAtomic(f.string(), std::string("second\0line", 11));
  CHECK(read(f) == std::string("second\0line", 11));
  CHECK(std::distance(fs::directory_iterator(d), fs::directory_iterator()) == 1);
  // A target whose folder is missing is one error naming it; nothing is left behind.
  CHECK_THROWS_WITH(writeFileAtomic((d / "no" / "b.txt").string(), "x"), Catch::Contains("no/b.txt"));
  CHECK(std::distance(fs::directory_iterator(d), fs::directory_iterator()) == 1);
  fs::remove_all(d);
}
