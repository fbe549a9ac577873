#include "core/remove_on_signal.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

namespace shm::core {
namespace {

constexpr int kSlots = 16;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

enum SlotState : int { kFree, kClaimed, kReady };

struct Slot {
  std::atomic<int> state{kFree};
  char path[4096] = {};
};

Slot g_slots[kSlots];
struct sigaction g_previous[std::size(kSignals)];
std::once_flag g_installed;

void removeContents(int dir) {
  alignas(8) char buf[4096];
  // Removing entries while reading them may hide some from getdents: read again until a pass is clean.
  for (bool removed = true; removed;) {
    removed = false;
    lseek(dir, 0, SEEK_SET);
    for (ssize_t n; (n = getdents64(dir, buf, sizeof buf)) > 0;)
      for (ssize_t off = 0; off < n;) {
        const auto* d = reinterpret_cast<const struct dirent64*>(buf + off);
        off += d->d_reclen;
        const char* name = d->d_name;
        if (std::strcmp(name, ".") == 0 || std::strcmp(name, "..") == 0) continue;
        if (unlinkat(dir, name, 0) != 0) {
          const int sub = openat(dir, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
          if (sub < 0) continue;
          removeContents(sub);
          close(sub);
          if (unlinkat(dir, name, AT_REMOVEDIR) != 0) continue;
        }
        removed = true;
      }
  }
}

extern "C" void removeRegistered() {
  for (Slot& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == kReady) removeTreeSignalSafe(s.path);
}

extern "C" void onSignal(int sig) {
  removeRegistered();
  for (size_t i = 0; i < std::size(kSignals); ++i)
    if (kSignals[i] == sig) sigaction(sig, &g_previous[i], nullptr);
  raise(sig);
}

void install() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  for (int sig : kSignals) sigaddset(&sa.sa_mask, sig);
  for (size_t i = 0; i < std::size(kSignals); ++i) {
    sigaction(kSignals[i], nullptr, &g_previous[i]);
    if (g_previous[i].sa_handler == SIG_IGN) continue;  // e.g. SIGHUP under nohup stays ignored
    sigaction(kSignals[i], &sa, nullptr);
  }
  // A hung SUMO ends the process by std::quick_exit (traffic/sumo/step_watchdog.hpp).
  std::at_quick_exit(removeRegistered);
}

}  // namespace

void removeTreeSignalSafe(const char* path) {
  if (unlink(path) == 0) return;
  const int dir = open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (dir < 0) return;
  removeContents(dir);
  close(dir);
  rmdir(path);
}

RemoveOnSignal::RemoveOnSignal(const std::filesystem::path& path) {
  const std::string p = path.string();
  if (p.empty() || p.size() >= sizeof(Slot::path)) return;
  std::call_once(g_installed, install);
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kClaimed)) continue;
    std::memcpy(g_slots[i].path, p.c_str(), p.size() + 1);
    g_slots[i].state.store(kReady, std::memory_order_release);
    slot_ = i;
    return;
  }
}

RemoveOnSignal::~RemoveOnSignal() {
  if (slot_ >= 0) g_slots[slot_].state.store(kFree, std::memory_order_release);
}

}  // namespace shm::core
