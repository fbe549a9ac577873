#pragma once
// Results are staged in a hidden sibling directory and moved into --out only when the run
// succeeded, so a failed or interrupted run leaves nothing half-written there.

#include <filesystem>
#include <string>
#include <vector>

namespace shm::experiment {

class OutputDir {
public:
  /// Checks that `out` can be created and written; throws core::Error("out", ...) if not.
  explicit OutputDir(std::filesystem::path out);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path inside the staging area where the file `name` (may contain subfolders) is written.
  std::filesystem::path stage(const std::string& name);
  /// A staged folder `name` that others fill; it replaces any folder of that name in --out on commit.
  std::filesystem::path stageDir(const std::string& name);
  /// Writes `text` to the staged file `name`.
  void writeText(const std::string& name, const std::string& text);
  /// Moves every staged file into the output directory (each rename is atomic) and removes the stage.
  void commit();

  const std::filesystem::path& path() const { return out_; }

private:
  std::filesystem::path out_, staging_;
  std::vector<std::string> files_;
  bool committed_ = false;
};

}  // namespace shm::experiment
