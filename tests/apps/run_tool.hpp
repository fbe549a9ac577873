#pragma once
// Running a tool as a user does, for the app tests: exit code and what it printed on stderr,
// and a fresh scratch folder per test.

#include <array>
#include <csignal>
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

/// Starts `exe --quiet args` (args as shell words) in the background, output discarded; returns its pid.
inline pid_t spawnTool(const std::string& exe, const std::string& args) {
  const std::string cmd = "exec " + exe + " --quiet " + args + " >/dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_DFL);  // even if the test's are ignored
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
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
