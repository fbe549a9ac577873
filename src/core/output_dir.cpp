#include "core/output_dir.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <set>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace shm::core {
namespace {

constexpr const char* kManifestHeader = "shm-traffic output manifest 1";
// A sweep's folder lists a few thousand files; a manifest far larger is no manifest of ours.
constexpr std::uintmax_t kMaxManifestBytes = 16u << 20;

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

struct Manifest {
  std::string tool;                ///< the tool that wrote the folder; empty if there is no manifest
  std::set<std::string> entries;   ///< every file and folder it wrote, relative to the folder
};

Manifest readManifest(const fs::path& dir) {
  Manifest m;
  const fs::path file = dir / kManifest;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(file, ec);
  if (!fs::is_regular_file(st) || fs::file_size(file, ec) > kMaxManifestBytes || ec) return m;
  std::ifstream in(file, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line != kManifestHeader) return m;
  std::string tool;
  while (std::getline(in, line)) {
    if (line.starts_with("tool ")) tool = line.substr(5);
    else if (line.starts_with("file ") || line.starts_with("dir ")) m.entries.insert(line.substr(line.find(' ') + 1));
  }
  if (in.bad()) return {};
  m.tool = tool;
  return m;
}

/// Every entry under `dir`, files and folders, relative and sorted; symbolic links are not followed.
std::vector<std::pair<std::string, bool>> listTree(const fs::path& dir) {
  std::vector<std::pair<std::string, bool>> out;  // (path, is a folder)
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it)
    out.emplace_back(it->path().lexically_relative(dir).generic_string(), it->is_directory() && !it->is_symlink());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::string> manifestFiles(const fs::path& dir, const std::string& tool) {
  const Manifest m = readManifest(dir);
  if (m.tool != tool) return {};
  return {m.entries.begin(), m.entries.end()};
}

void writeManifest(const fs::path& dir, const std::string& tool, const std::vector<std::string>& files) {
  std::string text = std::string(kManifestHeader) + "\ntool " + tool + "\nversion " SHM_VERSION "\n";
  std::error_code ec;
  for (const std::string& f : files) text += (fs::is_directory(fs::symlink_status(dir / f, ec)) ? "dir " : "file ") + f + "\n";
  writeFile((dir / kManifest).string(), text);
}

void checkReplaceable(const fs::path& dir, const std::string& tool, const std::string& flag) {
  std::error_code ec;
  const std::string shown = "'" + dir.string() + "'";
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return;
  if (fs::is_symlink(st)) throw Error(flag, shown + " is a symbolic link; give the folder itself");
  if (!fs::is_directory(st)) throw Error(flag, shown + " exists and is not a directory");
  if (access(dir.c_str(), W_OK) != 0) throw Error(flag, "cannot write to " + shown);
  if (fs::is_empty(dir, ec)) return;
  const Manifest m = readManifest(dir);
  const std::string whole = "; " + flag + " is replaced whole, so give a new or empty folder";
  if (m.tool.empty()) throw Error(flag, shown + " holds files that no " + tool + " run wrote (it has no " + kManifest + ")" + whole);
  if (m.tool != tool) throw Error(flag, shown + " holds the output of " + m.tool + ", which " + tool + " does not replace" + whole);
  try {
    for (const auto& [entry, folder] : listTree(dir))
      if (entry != kManifest && !m.entries.count(entry))
        throw Error(flag, shown + " holds '" + entry + "', which the " + tool + " run that wrote it did not write" + whole);
  } catch (const fs::filesystem_error& e) {
    throw Error(flag, "cannot read " + shown + ": " + e.code().message());
  }
}

OutputDir::OutputDir(fs::path out, std::string tool, std::string flag)
    : out_(std::move(out)), tool_(std::move(tool)), flag_(std::move(flag)), owner_(true) {
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(out_, ec), ec);
  if (abs.filename().empty() || abs == abs.root_path())
    throw Error(flag_, "'" + out_.string() + "' must name a folder of its own");
  checkReplaceable(out_, tool_, flag_);
  const fs::path parent = abs.parent_path();
  fs::create_directories(parent, ec);
  if (ec || access(parent.c_str(), W_OK) != 0)
    throw Error(flag_, "cannot write to '" + parent.string() + "' (for " + flag_ + " " + out_.string() + ")");
  const std::string prefix = "." + abs.filename().string() + ".staging-";
  removeStale(parent, prefix);
  staging_ = parent / (prefix + std::to_string(getpid()));
  onSignal_ = std::make_unique<RemoveOnSignal>(staging_);
  fs::create_directories(staging_, ec);
  if (ec) throw Error(flag_, "cannot create '" + staging_.string() + "': " + ec.message());
}

OutputDir OutputDir::join(fs::path out, fs::path staging) {
  OutputDir d;
  d.out_ = std::move(out);
  d.staging_ = std::move(staging);
  return d;
}

OutputDir::OutputDir(OutputDir&& o) noexcept
    : out_(std::move(o.out_)), staging_(std::move(o.staging_)), tool_(std::move(o.tool_)), flag_(std::move(o.flag_)),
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

void OutputDir::writeText(const std::string& name, const std::string& text) { writeFile(stage(name).string(), text); }

void OutputDir::commit() {
  if (!owner_) throw std::logic_error("OutputDir::commit on a joined staging folder");
  std::vector<std::string> entries;
  for (auto& [entry, folder] : listTree(staging_)) entries.push_back(std::move(entry));
  writeManifest(staging_, tool_, entries);
  checkReplaceable(out_, tool_, flag_);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(out_, ec))) {
    fs::rename(staging_, out_, ec);
  } else if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging_, ec);  // now the previous folder
    ec.clear();
  } else {
    // A file system without an atomic exchange: out of the way, in, then the old one removed.
    const fs::path old = staging_.string() + ".old";
    fs::rename(out_, old, ec);
    if (!ec) fs::rename(staging_, out_, ec);
    if (!ec) fs::remove_all(old, ec);
  }
  if (ec) throw Error(flag_, "cannot move results into '" + out_.string() + "': " + ec.message());
  owner_ = false;
}

}  // namespace shm::core
