#include "experiment/output_dir.hpp"

#include "core/error.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

namespace fs = std::filesystem;

namespace shm::experiment {

OutputDir::OutputDir(fs::path out) : out_(std::move(out)) {
  std::error_code ec;
  if (fs::exists(out_, ec) && !fs::is_directory(out_, ec))
    throw core::Error("out", "'" + out_.string() + "' exists and is not a directory");
  const fs::path parent = fs::absolute(out_, ec).parent_path();
  fs::create_directories(parent, ec);
  if (ec || access(parent.c_str(), W_OK) != 0)
    throw core::Error("out", "cannot write to '" + parent.string() + "' (for --out " + out_.string() + ")");
  if (fs::exists(out_, ec) && access(out_.c_str(), W_OK) != 0)
    throw core::Error("out", "cannot write to '" + out_.string() + "'");
  staging_ = parent / ("." + fs::absolute(out_).filename().string() + ".staging-" + std::to_string(getpid()));
  fs::create_directories(staging_, ec);
  if (ec) throw core::Error("out", "cannot create '" + staging_.string() + "': " + ec.message());
}

OutputDir::~OutputDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

fs::path OutputDir::stage(const std::string& name) {
  const fs::path p = staging_ / name;
  fs::create_directories(p.parent_path());
  files_.push_back(name);
  return p;
}

fs::path OutputDir::stageDir(const std::string& name) {
  const fs::path p = staging_ / name;
  fs::create_directories(p);
  files_.push_back(name);
  return p;
}

void OutputDir::writeText(const std::string& name, const std::string& text) {
  const fs::path p = stage(name);
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f.flush()) throw core::Error("out", "cannot write '" + p.string() + "'");
}

void OutputDir::commit() {
  std::error_code ec;
  fs::create_directories(out_, ec);
  if (ec) throw core::Error("out", "cannot create '" + out_.string() + "': " + ec.message());
  for (const std::string& name : files_) {
    const fs::path target = out_ / name;
    fs::create_directories(target.parent_path(), ec);
    if (fs::is_directory(staging_ / name)) fs::remove_all(target, ec);
    fs::rename(staging_ / name, target, ec);
    if (ec) throw core::Error("out", "cannot move results into '" + target.string() + "': " + ec.message());
  }
  committed_ = true;
}

}  // namespace shm::experiment
