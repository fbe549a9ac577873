#include "experiment/training_run.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "experiment/run_spec.hpp"
#include "experiment/sweep.hpp"
#include "experiment/teacher.hpp"
#include "rl/seeds.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace shm::experiment {
namespace {

namespace fs = std::filesystem;

// The stored flags in train_args.txt order; a repeatable flag (--bridge, --set) has a list instead,
// and the entry without a flag stands for the run spec's settings, in the spec's order.
struct Field {
  const char* flag;
  std::string TrainingArgs::*member;
  bool path;
  std::vector<std::string> TrainingArgs::*list = nullptr;
};
const Field kFields[] = {
    {"--config", &TrainingArgs::config, true},
    {"--steps", &TrainingArgs::steps, false},
    {"--seed", &TrainingArgs::seed, false},
    {"--net", &TrainingArgs::net, true},
    {nullptr, nullptr, false},
    {"--detector", &TrainingArgs::detector, false},
    {"--traffic", &TrainingArgs::traffic, false},
    {"--traffic-record", &TrainingArgs::record, false},
    {"--mix", &TrainingArgs::mix, false},
    {"--bridge", nullptr, true, &TrainingArgs::bridges},
    {"--set", nullptr, false, &TrainingArgs::set},
    {"--checkpoint-every", &TrainingArgs::checkpoint_every, false},
    {"--eval-every", &TrainingArgs::eval_every, false},
    {"--eval-episodes", &TrainingArgs::eval_episodes, false},
};

std::string joined(const std::vector<std::string>& t) {
  std::string s;
  for (const std::string& x : t) s += (s.empty() ? "" : " ") + x;
  return s;
}

std::vector<std::string> readArgsFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw core::Error("--resume", "no run to resume: cannot read '" + path.string() + "'");
  std::istringstream in(core::readInputFile(path.string(), "--resume", core::kMaxConfigBytes));
  std::vector<std::string> t;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) t.push_back(line);
  return t;
}

void writeArgsFile(const fs::path& path, const std::vector<std::string>& t) {
  std::string text;
  for (const std::string& x : t) text += x + "\n";
  core::writeFileAtomic(path.string(), text);
}

std::vector<config::Override> overrides(const TrainingArgs& a) {
  std::vector<config::Override> o;
  if (!a.seed.empty()) o.push_back({"seed", std::to_string(parseCount(a.seed, "--seed", 0)), "--seed"});
  for (const RunSetting& s : runSettings())
    if (const auto it = a.settings.find(s.flag); it != a.settings.end() && !it->second.empty())
      o.push_back({s.key, it->second, s.flag});
  for (const std::string& kv : a.set) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw core::Error("--set", "'" + kv + "' must be KEY=VALUE");
    o.push_back({kv.substr(0, eq), kv.substr(eq + 1), "--set " + kv.substr(0, eq)});
  }
  return o;
}

/// The detectors of --detector: one name, or a comma list as shm_cosim's (empty: the config's alone).
std::vector<std::string> detectors(const std::string& list) {
  if (list.empty()) return {""};
  const std::vector<std::string> out = splitList(list);
  if (out.size() != size_t(std::count(list.begin(), list.end(), ',')) + 1)
    throw core::Error("--detector", "'" + list + "' must be a detector name or a comma list of them, e.g. canny,cnn");
  return out;
}

/// `o` with detect.detector set to `detector` (unless empty), where --detector would set it.
std::vector<config::Override> withDetector(std::vector<config::Override> o, const std::string& detector) {
  const RunSetting& d = *findRunSetting("--detector");
  if (!detector.empty()) o.insert(o.begin(), {d.key, detector, d.flag});
  return o;
}

/// One bridge's settings per detector: --config, then `layers` (a --bridge file's keys), then the flags.
std::vector<config::Settings> perDetector(const std::string& config, const std::vector<config::Override>& layers,
                                          const std::vector<config::Override>& flags,
                                          const std::vector<std::string>& kinds) {
  std::vector<config::Settings> out;
  for (const std::string& d : kinds) {
    std::vector<config::Override> layered = layers;
    const std::vector<config::Override> last = withDetector(flags, d);
    layered.insert(layered.end(), last.begin(), last.end());
    out.push_back(experiment::loadSettings(config, layered));
  }
  return out;
}

}  // namespace

std::vector<std::string> TrainingArgs::tokens() const {
  std::vector<std::string> t;
  auto put = [&](const char* flag, const std::string& v) {
    if (!v.empty()) t.insert(t.end(), {flag, v});
  };
  auto value = [](const Field& f, const std::string& v) {
    return f.path && !v.empty() ? fs::absolute(v).lexically_normal().string() : v;
  };
  for (const Field& f : kFields) {
    if (!f.flag) {
      for (const RunSetting& s : runSettings())
        if (const auto it = settings.find(s.flag); it != settings.end()) put(s.flag, it->second);
    } else if (f.list)
      for (const std::string& v : this->*f.list) put(f.flag, value(f, v));
    else
      put(f.flag, value(f, this->*f.member));
  }
  return t;
}

TrainingArgs TrainingArgs::fromTokens(const std::vector<std::string>& tokens, const std::string& file) {
  TrainingArgs a;
  for (std::size_t i = 0; i < tokens.size(); i += 2) {
    const auto f = std::find_if(std::begin(kFields), std::end(kFields),
                                [&](const Field& x) { return x.flag && tokens[i] == x.flag; });
    const RunSetting* spec = findRunSetting(tokens[i]);
    const bool stored = f != std::end(kFields) || (spec && tokens[i] == spec->flag);
    if (!stored || i + 1 == tokens.size())
      throw core::Error("--resume", "bad '" + file + "': '" + tokens[i] + "' is not a stored flag with a value");
    if (f == std::end(kFields))
      a.settings[tokens[i]] = tokens[i + 1];
    else if (f->list)
      (a.*(f->list)).push_back(tokens[i + 1]);
    else
      a.*(f->member) = tokens[i + 1];
  }
  return a;
}

long long parseCount(const std::string& v, const std::string& flag, long long min) {
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno != 0 || n < min)
    throw core::Error(flag, "'" + v + "' must be an integer >= " + std::to_string(min));
  return n;
}

double parseSeconds(const std::string& v, const std::string& flag, bool allow_zero) {
  char* end = nullptr;
  const double s = std::strtod(v.c_str(), &end);
  if (allow_zero && (v.empty() || *end != '\0' || !(s >= 0) || !std::isfinite(s)))
    throw core::Error(flag, "'" + v + "' must be a number of seconds >= 0");
  if (!allow_zero && (v.empty() || *end != '\0' || !(s > 0)))
    throw core::Error(flag, "'" + v + "' must be a positive number of seconds");
  return s;
}

TrainingRun::TrainingRun(const TrainingArgs& given, const RunPlace& place, double checkpoint_every_s, int ranks,
                         int rank)
    : args_(given) {
  // Where the run lives, and which settings it has.
  const bool resume = !place.resume.empty();
  if (resume && !place.out.empty() &&
      fs::absolute(place.resume).lexically_normal() != fs::absolute(place.out).lexically_normal())
    throw core::Error(place.out_name, "'" + place.out + "' differs from " + place.resume_name + " '" + place.resume +
                                          "' (a resumed run stays in its directory)");
  dir_ = resume ? fs::path(place.resume) : fs::path(place.out);
  if (dir_.empty()) throw core::Error(place.out_name, "an output directory is required");
  folder_.emplace(dir_, resume, resume ? place.resume_name : place.out_name, rank == 0);
  if (resume) {
    const std::vector<std::string> stored = readArgsFile(dir_ / kArgsFile);
    // Flags given with --resume must repeat the stored ones (the defaults of --traffic and
    // --traffic-record aside, which a bare `--resume DIR` also carries).
    const std::vector<std::string> tokens = given.tokens();
    if (tokens != TrainingArgs{}.tokens() && tokens != stored)
      throw core::Error("--resume", "'" + place.resume + "' was trained with: " + joined(stored) +
                                        " (given: " + joined(tokens) + ")");
    args_ = TrainingArgs::fromTokens(stored, (dir_ / kArgsFile).string());
  }

  if (args_.steps.empty()) throw core::Error("--steps", "required (environment steps to train)");
  const long long steps = parseCount(args_.steps, "--steps", 1);
  const std::vector<config::Override> o = overrides(args_);
  if (!args_.config.empty()) core::checkInputFile(args_.config, "--config");
  const std::vector<std::string> kinds = detectors(args_.detector);
  settings_ = experiment::loadSettings(args_.config, withDetector(o, kinds.front()));
  checkTeacher(settings_.ppo.teacher);
  net_ = resolveNet(args_.net, settings_, "--net");
  bridges_.push_back({net_, perDetector(args_.config, {}, o, kinds)});
  for (const std::string& file : args_.bridges) {
    core::checkInputFile(file, "--bridge");
    MixBridge b{"", perDetector(args_.config, config::fileOverrides(file), o, kinds)};
    b.net = b.by_detector.front().net;
    if (b.net.empty()) throw core::Error("--bridge", "'" + file + "' names no net: add its key 'net'");
    core::checkInputFile(b.net, "--bridge " + file + ": net");
    bridges_.push_back(std::move(b));
  }
  try {
    env_.traffic = parseTrafficMode(args_.traffic);
  } catch (const core::Error&) {
    throw core::Error("--traffic", "'" + args_.traffic + "' must be one of recorded, per-episode, continuing");
  }
  env_.record_s = parseSeconds(args_.record, "--traffic-record", false);
  if (!args_.mix.empty()) {
    if (env_.traffic != TrafficMode::Recorded) throw core::Error("--mix", "needs --traffic recorded");
    env_.mix = parseTrafficMix(args_.mix);
  }
  env_.traffic_seed = rl::rankSeed(settings_.seed, rank);

  batch_ = (long long)settings_.ppo.buffer * ranks;  // steps of one update, all ranks
  rounded_ = (steps + batch_ - 1) / batch_ * batch_;
  train_.steps = steps;
  train_.seed = settings_.seed;
  train_.out_dir = dir_.string();
  train_.resume = resume;
  train_.checkpoint_every = args_.checkpoint_every.empty() ? 0 : parseCount(args_.checkpoint_every, "--checkpoint-every", 0);
  train_.checkpoint_every_s = checkpoint_every_s;
  train_.eval_every = args_.eval_every.empty() ? std::max(batch_, rounded_ / 10) : parseCount(args_.eval_every, "--eval-every", 0);
  train_.eval_episodes = int(parseCount(args_.eval_episodes, "--eval-episodes", 0));
  train_.info_columns = {"completion_time_s", "episode_reward"};
  train_.eval_max_steps = long(settings_.env.max_steps) + 1;  // the env truncates at max_steps
  if (env_.traffic == TrafficMode::Continuing && train_.eval_episodes > 0)
    throw core::Error("--traffic", "'continuing' traffic cannot replay the training episode after an evaluation; "
                                   "add --eval-episodes 0 or use --traffic recorded");
  // A run killed before its first checkpoint left its settings and nothing to continue from.
  restart_ = resume && !fs::exists(dir_ / "checkpoint.shmnn");
  if (restart_) train_.resume = false;
}

void TrainingRun::store() {
  folder_->open();
  if (!train_.resume) writeArgsFile(dir_ / kArgsFile, args_.tokens());
}

}  // namespace shm::experiment
