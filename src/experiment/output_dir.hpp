#pragma once
// The crash-safe output protocol of --out. Results are staged in a hidden sibling folder
// `.<out>.staging-<pid>/` and replace --out whole, in one rename, only when the run succeeded: a
// failed or interrupted run leaves --out as it was, and a rerun never mixes its files with an
// earlier run's. The staging folder is removed on every exit that runs code (an exception, a
// return, SIGINT, SIGTERM, SIGHUP); one left by a killed run (its pid no longer alive) is removed
// by the next run into the same --out. An existing --out is replaced only if it is empty or holds a
// previous run's marker file (summary.json for a sweep), so a mistyped --out never deletes unrelated
// files.

#include "experiment/remove_on_signal.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace shm::experiment {

class OutputDir {
public:
  /// Checks that `out` can be written and replaced, removes stale staging folders of dead runs and
  /// creates this run's; throws core::Error("--out", ...) if not. `marker` is the file every run of
  /// the tool writes: an existing --out holding it is a previous run's, which may be replaced.
  explicit OutputDir(std::filesystem::path out, std::string marker = "summary.json");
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
  /// Writes `text` to the staged file `name`.
  void writeText(const std::string& name, const std::string& text);
  /// Replaces --out by the staging folder (one atomic rename, the previous --out then removed).
  void commit();

  const std::filesystem::path& path() const { return out_; }
  /// The staging folder, absolute.
  const std::filesystem::path& staging() const { return staging_; }

private:
  OutputDir() = default;
  std::filesystem::path out_, staging_;
  std::string marker_;  ///< the file that shows an existing --out to be a previous run's
  bool owner_ = false;  ///< this object created the staging folder: it commits or removes it
  std::unique_ptr<RemoveOnSignal> onSignal_;
};

}  // namespace shm::experiment
