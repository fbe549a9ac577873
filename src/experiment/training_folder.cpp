#include "experiment/training_folder.hpp"

#include "core/error.hpp"
#include "core/output_dir.hpp"
#include "rl/training_log.hpp"

#include <exception>
#include <system_error>

namespace fs = std::filesystem;

namespace shm::experiment {
namespace {

constexpr const char* kTool = "shm_train";
constexpr const char* kCheckpoint = "checkpoint.shmnn";

}  // namespace

const std::vector<std::string>& TrainingFolder::files() {
  static const std::vector<std::string> f = {kArgsFile,
                                             rl::TrainingLog::curvePath("").string(),
                                             rl::TrainingLog::evalPath("").string(),
                                             kCheckpoint,
                                             "policy.shmnn"};
  return f;
}

TrainingFolder::TrainingFolder(fs::path dir, bool resume, std::string flag, bool writer)
    : dir_(std::move(dir)), flag_(std::move(flag)), writer_(writer) {
  std::error_code ec;
  if (resume) {
    if (!fs::is_directory(dir_, ec)) throw core::Error(flag_, "'" + dir_.string() + "' is not a directory");
  } else {
    if (fs::exists(dir_ / kCheckpoint, ec))
      throw core::Error(flag_, "'" + dir_.string() + "' already holds a training run; continue it with --resume " +
                                   dir_.string() + " or choose another directory");
    core::checkReplaceable(dir_, kTool, flag_);
  }
  if (writer_ && fs::is_directory(dir_, ec)) lock_ = core::FileLock(dir_, flag_);
}

void TrainingFolder::open() {
  if (!writer_) return;
  std::error_code ec;
  const bool existed = fs::exists(dir_, ec);
  created_ = !existed || fs::is_empty(dir_, ec);
  fs::create_directories(dir_, ec);
  if (ec) throw core::Error(flag_, "cannot create '" + dir_.string() + "': " + ec.message());
  if (!lock_.held()) lock_ = core::FileLock(dir_, flag_);
  unwinding_ = std::uncaught_exceptions();
  core::writeManifest(dir_, kTool, files());
}

TrainingFolder::~TrainingFolder() {
  if (!created_ || std::uncaught_exceptions() <= unwinding_ || dir_.empty()) return;
  std::error_code ec;
  if (!fs::exists(dir_ / kCheckpoint, ec)) fs::remove_all(dir_, ec);
}

}  // namespace shm::experiment
