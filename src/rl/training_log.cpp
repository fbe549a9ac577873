#include "rl/training_log.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/number_text.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace shm::rl {
namespace {

namespace fs = std::filesystem;

std::string num(double v) { return core::significant(v, 9); }

// Rewrites `path` from its header, keeping on resume the rows of updates <= keep_upto.
void start(const fs::path& path, const std::string& header, bool resume, std::int64_t keep_upto) {
  std::string body = header + "\n";
  if (resume && fs::exists(path)) {
    std::istringstream in(core::readInputFile(path.string(), "train", core::kMaxResultBytes));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      // Rows whose update number does not parse are half-written lines from an interrupted run.
      char* end = nullptr;
      const long long update = std::strtoll(line.c_str(), &end, 10);
      if (end != line.c_str() && *end == ',' && update <= keep_upto) body += line + "\n";
    }
  }
  core::writeFile(path.string(), body);
}

void append(const fs::path& path, const std::string& line) { core::writeFile(path.string(), line + "\n", true); }

}  // namespace

TrainingLog::TrainingLog(const fs::path& dir, const std::vector<std::string>& info_columns, bool resume,
                         std::int64_t keep_upto)
    : curve_(curvePath(dir)), eval_(evalPath(dir)), info_columns_(info_columns) {
  std::string header = "update,steps,mean_reward,mean_length";
  for (const std::string& k : info_columns_) header += ",mean_" + k;
  header += ",policy_loss,value_loss,entropy_loss,approx_kl,clip_frac,explained_var,learning_rate,epochs,"
            "kickstart_coef,kickstart_loss,sps";
  start(curve_, header, resume, keep_upto);
  start(eval_, "update,steps,episodes,mean_reward,mean_length", resume, keep_upto);
}

void TrainingLog::update(const UpdateLog& log) {
  std::ostringstream row;
  row << log.update << ',' << log.steps << ',' << num(log.mean_reward) << ',' << num(log.mean_length);
  for (const std::string& k : info_columns_) row << ',' << num(log.info.at(k));
  const UpdateStats& s = log.stats;
  for (double v : {s.policy_loss, s.value_loss, s.entropy_loss, s.approx_kl, s.clip_fraction, s.explained_variance,
                   s.learning_rate})
    row << ',' << num(v);
  row << ',' << s.epochs << ',' << num(s.kickstart_coef) << ',' << num(s.kickstart_loss) << ','
      << num(log.steps_per_second);
  append(curve_, row.str());
}

void TrainingLog::evaluation(const UpdateLog& log, int episodes) {
  std::ostringstream e;
  e << log.update << ',' << log.steps << ',' << episodes << ',' << num(log.eval.mean_reward) << ','
    << num(log.eval.mean_length);
  append(eval_, e.str());
}

}  // namespace shm::rl
