#include "traffic/sumo/sumo_process.hpp"

#include "core/error.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>

#include <fcntl.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace shm::traffic::sumo {
namespace {

// libsumo and libtraci run one simulation per process, so one child at a time.
std::atomic<pid_t> g_child{-1};
std::once_flag g_hooks;

extern "C" void killChild() {
  const pid_t p = g_child.exchange(-1);
  if (p > 0) kill(p, SIGKILL);
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("signal ") + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

}  // namespace

SumoProcess::SumoProcess(const std::vector<std::string>& cmd, int port) {
  if (cmd.empty()) throw core::Error("TraCI", "no SUMO command to start");
  std::string log = (std::filesystem::temp_directory_path() / "shm-sumo-XXXXXX").string();
  log_ = mkostemp(log.data(), O_CLOEXEC);
  if (log_ < 0) throw core::Error("TraCI", "cannot create a log file in " + log + ": " + std::strerror(errno));
  unlink(log.c_str());

  std::vector<std::string> args = cmd;
  args.insert(args.end(), {"--remote-port", std::to_string(port)});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&files, log_, 1);
  posix_spawn_file_actions_adddup2(&files, log_, 2);
  // This process ignores SIGPIPE (the TraCI socket); SUMO gets the default back.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  const int rc = posix_spawnp(&pid_, argv[0], &files, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) {
    close(log_);
    throw core::Error("TraCI", "cannot start " + cmd[0] + ": " + std::strerror(rc));
  }
  std::call_once(g_hooks, [] {
    std::at_quick_exit(killChild);
    std::atexit(killChild);
  });
  g_child.store(pid_);
}

SumoProcess::~SumoProcess() {
  stop(0.0);
  close(log_);
}

void SumoProcess::stop(double grace_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  while (!ended() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (ended()) return;
  kill(pid_, SIGKILL);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  ended_ = describe(status);
  pid_t expected = pid_;
  g_child.compare_exchange_strong(expected, -1);
}

std::optional<std::string> SumoProcess::ended() {
  if (ended_) return ended_;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) != pid_) return std::nullopt;
  ended_ = describe(status);
  pid_t expected = pid_;
  g_child.compare_exchange_strong(expected, -1);
  return ended_;
}

std::string SumoProcess::lastError() const {
  constexpr off_t kTail = 64 * 1024;
  struct stat st {};
  if (fstat(log_, &st) != 0 || st.st_size <= 0) return "";
  const off_t size = st.st_size;
  const off_t from = size > kTail ? size - kTail : 0;
  std::string text(size_t(size - from), '\0');
  const ssize_t n = pread(log_, text.data(), text.size(), from);
  text.resize(n > 0 ? size_t(n) : 0);
  std::string last, error;
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    if (!line.empty()) last = line;
    if (line.rfind("Error: ", 0) == 0) error = line.substr(7);
    begin = end + 1;
  }
  return error.empty() ? last : error;
}

int freeLoopbackPort() {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw core::Error("TraCI", std::string("no socket to find a free port with: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  const bool ok = bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0 &&
                  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0;
  const int err = errno;
  close(fd);
  if (!ok) throw core::Error("TraCI", std::string("cannot find a free loopback port: ") + std::strerror(err));
  return ntohs(addr.sin_port);
}

}  // namespace shm::traffic::sumo
