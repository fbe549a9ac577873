#pragma once
// The crash-safe output protocol of every output folder (--out, --make-dataset). Results are staged
// in a hidden sibling folder `.<out>.staging-<pid>/` and replace the folder whole, in one rename, only
// when the run succeeded: a failed or interrupted run leaves it as it was, and a rerun never mixes its
// files with an earlier run's. The staging folder is removed on every exit that runs code (an
// exception, a return, SIGINT, SIGTERM, SIGHUP); one left by a killed run (its pid no longer alive) is
// removed by the next run into the same folder.
//
// A folder is replaced only if it is empty or the same tool wrote it: its manifest (kManifest, written
// last into every folder this protocol commits) names the tool and every file the run wrote, and the
// folder holds nothing else. Anything else, a user's folder that happens to hold a summary.json
// included, is refused with one line and left untouched.

#include "core/remove_on_signal.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace shm::core {

/// The manifest's file name inside an output folder.
inline constexpr const char* kManifest = "shm_manifest.txt";

/// Throws core::Error(flag, ...) unless `dir` may be replaced by `tool`'s output: it does not exist,
/// is an empty folder, or is a folder whose manifest names `tool` and lists every file in it.
void checkReplaceable(const std::filesystem::path& dir, const std::string& tool, const std::string& flag);

/// Writes `dir`'s manifest naming `tool`, this build's version and `files` (paths relative to `dir`).
void writeManifest(const std::filesystem::path& dir, const std::string& tool, const std::vector<std::string>& files);

/// The files a manifest in `dir` lists (relative paths); empty if `dir` holds no manifest of `tool`.
std::vector<std::string> manifestFiles(const std::filesystem::path& dir, const std::string& tool);

class OutputDir {
public:
  /// Checks that `out` can be written and replaced by `tool` (checkReplaceable), removes stale staging
  /// folders of dead runs and creates this run's; throws core::Error(flag, ...) if not.
  OutputDir(std::filesystem::path out, std::string tool, std::string flag = "--out");
  /// Writes into the staging folder `staging` that another process of the same run created (the
  /// other MPI ranks write into rank 0's); such an OutputDir neither commits nor removes it.
  static OutputDir join(std::filesystem::path out, std::filesystem::path staging);
  ~OutputDir();
  OutputDir(OutputDir&& other) noexcept;
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path inside the staging area where the file `name` (may contain subfolders) is written.
  std::filesystem::path stage(const std::string& name);
  /// A staged folder `name` that others fill.
  std::filesystem::path stageDir(const std::string& name);
  /// Writes `text` to the staged file `name`; a failed or short write throws core::Error naming it.
  void writeText(const std::string& name, const std::string& text);
  /// Writes the manifest of everything staged, then replaces the folder by the staging folder (one
  /// atomic rename, the previous folder then removed).
  void commit();

  const std::filesystem::path& path() const { return out_; }
  /// The staging folder, absolute.
  const std::filesystem::path& staging() const { return staging_; }

private:
  OutputDir() = default;
  std::filesystem::path out_, staging_;
  std::string tool_;    ///< the tool whose manifest marks the folder (shm_cosim, shm_report, ...)
  std::string flag_;    ///< the flag that named the folder, for messages
  bool owner_ = false;  ///< this object created the staging folder: it commits or removes it
  std::unique_ptr<RemoveOnSignal> onSignal_;
};

}  // namespace shm::core
