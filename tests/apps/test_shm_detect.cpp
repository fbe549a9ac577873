// shm_detect as a user runs it: exit codes and one-line errors.

#include <catch2/catch.hpp>

#include "run_tool.hpp"

#include <filesystem>
#include <string>

namespace fs = std::filesystem;

TEST_CASE("shm_detect: a folder given as --config is an error naming the flag", "[apps]") {
  const fs::path dir = shm::test::scratch("shm_detect", "config");
  const shm::test::Result r =
      shm::test::runTool(SHM_DETECT, "--config " + dir.string() + " " + SHM_SOURCE_DIR "/README.md");
  CHECK(r.code == 2);
  CHECK(r.err == "shm_detect: --config: '" + dir.string() + "' is a directory; give a YAML file\n");
  fs::remove_all(dir);
}
