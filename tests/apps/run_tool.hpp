#pragma once
// Running a tool as a user does, for the app tests: exit code and what it printed on stderr,
// and a fresh scratch folder per test.

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace shm::test {

struct Result {
  int code;
  std::string err;  ///< stderr
};

/// Runs `exe --quiet args` (args as shell words), capturing stderr.
inline Result runTool(const std::string& exe, const std::string& args) {
  const std::string cmd = exe + " --quiet " + args + " 2>&1 >/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// An empty folder under the temporary directory, unique to this process and `name`.
inline std::filesystem::path scratch(const std::string& tool, const std::string& name) {
  namespace fs = std::filesystem;
  fs::path p = fs::temp_directory_path() / (tool + "_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

}  // namespace shm::test
