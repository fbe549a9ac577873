#include "experiment/output_dir.hpp"

#include "core/error.hpp"

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace shm::experiment {
namespace {

/// The pid in a staging folder's name ".<out>.staging-<pid>" (or "...-<pid>.old"), 0 if it is not one.
pid_t stagingPid(const std::string& entry, const std::string& prefix) {
  if (!entry.starts_with(prefix)) return 0;
  const std::string rest = entry.substr(prefix.size());
  size_t digits = 0;
  while (digits < rest.size() && std::isdigit(static_cast<unsigned char>(rest[digits]))) ++digits;
  if (digits == 0 || digits > 9 || (digits < rest.size() && rest.substr(digits) != ".old")) return 0;
  return pid_t(std::stol(rest.substr(0, digits)));
}

void removeStale(const fs::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const pid_t pid = stagingPid(e.path().filename().string(), prefix);
    if (pid > 0 && pid != getpid() && kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
  }
}

/// An existing --out may be replaced: empty, or a previous run's results (it holds `marker`).
void checkReplaceable(const fs::path& out, const std::string& marker) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) throw core::Error("--out", "'" + out.string() + "' exists and is not a directory");
  if (access(out.c_str(), W_OK) != 0) throw core::Error("--out", "cannot write to '" + out.string() + "'");
  if (fs::is_empty(out, ec) || fs::is_regular_file(out / marker, ec)) return;
  throw core::Error("--out", "'" + out.string() + "' holds files but no " + marker +
                                 " of an earlier run, and --out is replaced whole; give a new or empty folder");
}

}  // namespace

OutputDir::OutputDir(fs::path out, std::string marker)
    : out_(std::move(out)), marker_(std::move(marker)), owner_(true) {
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(out_, ec), ec);
  if (abs.filename().empty() || abs == abs.root_path())
    throw core::Error("--out", "'" + out_.string() + "' must name a folder of its own");
  checkReplaceable(out_, marker_);
  const fs::path parent = abs.parent_path();
  fs::create_directories(parent, ec);
  if (ec || access(parent.c_str(), W_OK) != 0)
    throw core::Error("--out", "cannot write to '" + parent.string() + "' (for --out " + out_.string() + ")");
  const std::string prefix = "." + abs.filename().string() + ".staging-";
  removeStale(parent, prefix);
  staging_ = parent / (prefix + std::to_string(getpid()));
  onSignal_ = std::make_unique<RemoveOnSignal>(staging_);
  fs::create_directories(staging_, ec);
  if (ec) throw core::Error("--out", "cannot create '" + staging_.string() + "': " + ec.message());
}

OutputDir OutputDir::join(fs::path out, fs::path staging) {
  OutputDir d;
  d.out_ = std::move(out);
  d.staging_ = std::move(staging);
  return d;
}

OutputDir::OutputDir(OutputDir&& o) noexcept
    : out_(std::move(o.out_)), staging_(std::move(o.staging_)), marker_(std::move(o.marker_)),
      owner_(std::exchange(o.owner_, false)), onSignal_(std::move(o.onSignal_)) {}

OutputDir::~OutputDir() {
  if (!owner_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

fs::path OutputDir::stage(const std::string& name) {
  const fs::path p = staging_ / name;
  fs::create_directories(p.parent_path());
  return p;
}

fs::path OutputDir::stageDir(const std::string& name) {
  const fs::path p = staging_ / name;
  fs::create_directories(p);
  return p;
}

void OutputDir::writeText(const std::string& name, const std::string& text) {
  const fs::path p = stage(name);
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f.flush()) throw core::Error("--out", "cannot write '" + p.string() + "'");
}

void OutputDir::commit() {
  if (!owner_) throw std::logic_error("OutputDir::commit on a joined staging folder");
  checkReplaceable(out_, marker_);
  std::error_code ec;
  if (!fs::exists(out_, ec)) {
    fs::rename(staging_, out_, ec);
  } else if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging_, ec);  // now the previous --out
    ec.clear();
  } else {
    // A file system without an atomic exchange: out of the way, in, then the old one removed.
    const fs::path old = staging_.string() + ".old";
    fs::rename(out_, old, ec);
    if (!ec) fs::rename(staging_, out_, ec);
    if (!ec) fs::remove_all(old, ec);
  }
  if (ec) throw core::Error("--out", "cannot move results into '" + out_.string() + "': " + ec.message());
  owner_ = false;
}

}  // namespace shm::experiment
