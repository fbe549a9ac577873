#pragma once
// The folder of a training run (shm_train --out / --resume, shm_traffic.train's out_dir). A new run
// goes into a folder that does not exist, is empty, or holds only what an earlier shm_train run that
// never reached its first checkpoint wrote (its manifest says so); a user's folder is refused and
// left untouched, and one holding a checkpoint is continued with --resume only. While a run lives,
// its folder is locked: a second run into it is refused with the holder's pid. A new run that fails
// before its first checkpoint removes the folder it created, so a failure leaves nothing half-written.

#include "core/file_lock.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace shm::experiment {

class TrainingFolder {
public:
  /// Checks `dir` for a new run (`resume` false; `flag` names it in errors) or a resumed one, and
  /// locks it if it exists and `writer` (the process that writes: MPI rank 0). Writes nothing.
  TrainingFolder(std::filesystem::path dir, bool resume, std::string flag, bool writer);
  /// Removes the folder this run created if a failure unwinds past it before a checkpoint was written.
  ~TrainingFolder();
  TrainingFolder(const TrainingFolder&) = delete;
  TrainingFolder& operator=(const TrainingFolder&) = delete;

  /// Creates the folder if needed, locks it, and writes its manifest (the files a run writes).
  void open();

  const std::filesystem::path& path() const { return dir_; }

  /// Every file a training run writes into its folder.
  static const std::vector<std::string>& files();
  /// The run's stored arguments, so a resume continues with the same settings.
  static constexpr const char* kArgsFile = "train_args.txt";

private:
  std::filesystem::path dir_;
  std::string flag_;
  bool writer_ = false;
  bool created_ = false;  ///< open() made the folder (or found it empty): a failure removes it again
  int unwinding_ = 0;     ///< std::uncaught_exceptions() when the folder was opened
  core::FileLock lock_;
};

}  // namespace shm::experiment
