#include "experiment/inspection_run.hpp"

#include "core/error.hpp"
#include "core/seed_mix.hpp"
#include "env/greedy.hpp"
#include "env/lawnmower.hpp"
#include "env/oracle.hpp"
#include "experiment/env_factory.hpp"
#include "experiment/gui_view.hpp"
#include "rl/policy_file.hpp"
#include "rl/seeds.hpp"

#include <cmath>
#include <sstream>

namespace shm::experiment {
namespace {

const std::vector<std::string> kPolicies = {"random", "lawnmower", "ppo", "greedy", "queue-aware", "oracle"};

std::unique_ptr<rl::Policy> makePolicy(const CellSpec& spec, env::InspectionEnv& env) {
  switch (spec.policy) {
    case PolicyKind::Random:
      return std::make_unique<rl::RandomPolicy>();
    case PolicyKind::Lawnmower:
    case PolicyKind::Greedy:
    case PolicyKind::QueueAware:
      return makeRulePolicy(spec.policy, env);
    case PolicyKind::Oracle:
      return std::make_unique<env::OraclePolicy>(env);
    case PolicyKind::Ppo: {
      if (!spec.model.empty())
        return std::make_unique<rl::PpoPolicy>(
            rl::loadPolicy(spec.model, env.observationSize(), env.numActions(), spec.settings.ppo.hidden));
      // The shipped policy fits any net (the observation has one size for every grid), but not
      // settings that change the observation's layout or the network (env.obs_*, ppo.hidden).
      try {
        return std::make_unique<rl::PpoPolicy>(
            rl::loadPolicy(shippedPolicy(), env.observationSize(), env.numActions(), spec.settings.ppo.hidden));
      } catch (const core::Error& e) {
        throw core::Error("--policy", std::string(e.what()) + "; the shipped PPO policy does not fit these settings: "
                                                             "fly --policy lawnmower, or train one with shm_train and pass --model");
      }
    }
  }
  throw core::Error("policy", "unknown policy");
}

double tQuantile975(size_t dof) {
  // Two-sided 95 % Student t quantiles; beyond 30 degrees of freedom the normal 1.96 is close.
  static const double t[] = {0, 12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  return dof < std::size(t) ? t[dof] : 1.96;
}

template <typename Fn>
std::vector<double> collect(const CellResult& r, Fn&& fn) {
  std::vector<double> xs;
  for (const auto& e : r.episodes) xs.push_back(double(fn(e.metrics)));
  return xs;
}

}  // namespace

std::string seedRangeName(std::uint64_t seed) {
  const rl::SeedRange* r = rl::rangeOf(seed);
  return r ? std::string(r->name) : std::string("none");
}

std::string shippedPolicy() { return SHM_SOURCE_DIR "/models/ppo_bridge.shmnn"; }

std::string policyNames(const std::string& separator) {
  std::string out;
  for (const std::string& p : kPolicies) out += (out.empty() ? "" : separator) + p;
  return out;
}

std::unique_ptr<rl::Policy> makeRulePolicy(PolicyKind kind, env::InspectionEnv& env) {
  switch (kind) {
    case PolicyKind::Lawnmower:
      return std::make_unique<env::LawnmowerPolicy>(env);
    case PolicyKind::Greedy:
      return std::make_unique<env::GreedyPolicy>(env);
    case PolicyKind::QueueAware:
      return std::make_unique<env::QueueAwarePolicy>(env);
    default:
      throw core::Error("policy", std::string("'") + toString(kind) + "' is no rule policy (lawnmower, greedy, queue-aware)");
  }
}

PolicyKind parsePolicy(const std::string& name) {
  for (size_t i = 0; i < kPolicies.size(); ++i)
    if (kPolicies[i] == name) return PolicyKind(i);
  throw core::Error("policy", "'" + name + "' must be one of " + policyNames(", "));
}

const char* toString(PolicyKind p) { return kPolicies[size_t(p)].c_str(); }

std::uint64_t episodeSeed(std::uint64_t master, int i) {
  // splitmix64 of (master, i): well-spread seeds that do not depend on the cell. The finaliser adds
  // its increment itself, so it is taken off the sum here: the seeds stay those of every earlier run.
  constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL, kOdd = 0xBF58476D1CE4E5B9ULL;
  return core::splitmix64(master * kGolden + std::uint64_t(i + 1) * kOdd - kGolden);
}

MeanCi meanCi(const std::vector<double>& xs) {
  MeanCi m;
  if (xs.empty()) return m;
  for (double x : xs) m.mean += x;
  m.mean /= double(xs.size());
  if (xs.size() < 2) return m;
  double ss = 0;
  for (double x : xs) ss += (x - m.mean) * (x - m.mean);
  m.half = tQuantile975(xs.size() - 1) * std::sqrt(ss / double(xs.size() - 1) / double(xs.size()));
  return m;
}

CellResult runCell(const CellSpec& spec, const EpisodeCallback& onEpisode, const EnvCallback& onEnv,
                   const env::FrameCallback& onFrame, const ProgressCallback& onProgress) {
  const config::Settings& s = spec.settings;
  EnvBundle bundle = makeEnv(s, spec.net);
  env::InspectionEnv& env = *bundle.env;
  if (spec.features) env.fixFeatures(*spec.features);
  std::unique_ptr<rl::Policy> policy = makePolicy(spec, env);
  // The oracle records each episode's traffic before flying it.
  auto* oracle = dynamic_cast<env::OraclePolicy*>(policy.get());

  CellResult result{spec, {}};
  for (int i = 0; i < spec.episodes; ++i) {
    env::FrameCallback frame = withGuiView(s.traffic.gui, i == 0 ? onFrame : env::FrameCallback{});
    if (onProgress)
      frame = [i, &onProgress, inner = std::move(frame)](const env::InspectionEnv& e) {
        if (inner) inner(e);
        onProgress(double(i) + e.surveyShare());
      };
    const std::uint64_t seed = episodeSeed(s.seed, i);
    if (oracle) oracle->prepare(seed);
    result.episodes.push_back(env::runEpisode(env, *policy, seed, frame));
    if (oracle) result.forecast_misses += oracle->forecastMisses();
    if (onEnv) onEnv(env, result.episodes.back(), i);
    if (onEpisode) onEpisode(i + 1, result.episodes.back());
  }
  return result;
}

namespace {

using Metric = double (*)(const env::EpisodeMetrics&);

/// The cell's settings in summary.json, each with its JSON kind.
struct SettingKey {
  const char* key;
  bool text;  ///< a string; else a whole number
  nlohmann::json (*value)(const CellResult&);
};
const SettingKey kSettingKeys[] = {
    {"density", true, [](const CellResult& r) -> nlohmann::json { return config::toString(r.spec.settings.traffic.density); }},
    {"cars", false, [](const CellResult& r) -> nlohmann::json { return r.spec.settings.traffic.fixed_count; }},
    {"cracks", false, [](const CellResult& r) -> nlohmann::json { return r.spec.settings.cracks.count; }},
    {"false_cracks", false, [](const CellResult& r) -> nlohmann::json { return r.spec.settings.cracks.false_count; }},
    {"incidents", false, [](const CellResult& r) -> nlohmann::json { return r.spec.settings.traffic.incidents; }},
    {"detector", true, [](const CellResult& r) -> nlohmann::json { return config::toString(r.spec.settings.detect.kind); }},
    {"policy", true, [](const CellResult& r) -> nlohmann::json { return toString(r.spec.policy); }},
    {"backend", true, [](const CellResult& r) -> nlohmann::json { return config::toString(r.spec.settings.traffic.backend); }},
    {"net", true, [](const CellResult& r) -> nlohmann::json { return r.spec.net; }},
    {"seed", false, [](const CellResult& r) -> nlohmann::json { return r.spec.settings.seed; }},
    {"episodes", false, [](const CellResult& r) -> nlohmann::json { return r.episodes.size(); }},
};

// Every figure is a per-episode mean with the half-width of its 95 % interval beside it (key_ci95).
const std::pair<const char*, Metric> kPerEpisode[] = {
    {"mean_reward", [](const env::EpisodeMetrics& m) { return m.total_reward; }},
    {"mean_completion_time_s", [](const env::EpisodeMetrics& m) { return m.completion_time_s; }},
    {"completed_fraction", [](const env::EpisodeMetrics& m) { return double(m.completed); }},
    {"mean_steps", [](const env::EpisodeMetrics& m) { return double(m.steps); }},
    {"cracks_total", [](const env::EpisodeMetrics& m) { return double(m.cracks_total); }},
    {"cracks_detected", [](const env::EpisodeMetrics& m) { return double(m.cracks_detected); }},
    {"false_detections", [](const env::EpisodeMetrics& m) { return double(m.false_detections); }},
    {"detection_recall",
     [](const env::EpisodeMetrics& m) { return m.cracks_total > 0 ? double(m.cracks_detected) / m.cracks_total : 1.0; }},
    {"coverage", [](const env::EpisodeMetrics& m) { return m.coverage; }},
    {"pauses", [](const env::EpisodeMetrics& m) { return double(m.pauses); }},
    {"skips", [](const env::EpisodeMetrics& m) { return double(m.skips); }},
    {"revisits", [](const env::EpisodeMetrics& m) { return double(m.revisits); }},
    {"cells_given_up", [](const env::EpisodeMetrics& m) { return double(m.cells_given_up); }},
    {"cells_revisited", [](const env::EpisodeMetrics& m) { return double(m.cells_revisited); }},
    {"mean_vehicles_on_deck", [](const env::EpisodeMetrics& m) { return m.mean_vehicles_on_deck; }},
    {"mean_occupancy", [](const env::EpisodeMetrics& m) { return m.mean_occupancy; }},
};

// The second look's figures, per-episode means with their 95 % intervals (key_ci95), written for
// a cell that takes close-ups; a summary without them is one of a survey without close-ups.
const std::pair<const char*, Metric> kCloseUp[] = {
    {"closeups", [](const env::EpisodeMetrics& m) { return double(m.closeups); }},
    {"closeup_time_s", [](const env::EpisodeMetrics& m) { return m.closeup_time_s; }},
    {"closeup_time_share",
     [](const env::EpisodeMetrics& m) { return m.completion_time_s > 0.0 ? m.closeup_time_s / m.completion_time_s : 0.0; }},
};

// What each false report lay on, per-episode means; they add up to false_detections.
const std::pair<const char*, int env::EpisodeMetrics::*> kFalseKinds[] = {
    {"false_crack", &env::EpisodeMetrics::false_on_false_cracks},
    {"vehicle", &env::EpisodeMetrics::false_on_vehicles},
    {"other", &env::EpisodeMetrics::false_other},
};

/// A figure as summary.json holds it: a number, or null where the mean is not one (no episodes).
bool isFigure(const nlohmann::json& v) { return v.is_number() || v.is_null(); }

/// core::Error naming `where` and `key` unless `group` holds `key` as a figure.
void requireFigure(const nlohmann::json& group, const std::string& key, const std::string& where) {
  const auto it = group.find(key);
  if (it == group.end()) throw core::Error("summary", where + ": '" + key + "' is missing");
  if (!isFigure(*it)) throw core::Error("summary", where + ": '" + key + "' is " + it->dump() + ", not a number");
}

}  // namespace

nlohmann::json summaryJson(const CellResult& r) {
  nlohmann::json j = nlohmann::json::object();
  for (const SettingKey& k : kSettingKeys) j[k.key] = k.value(r);
  // Beside the settings checkSummary requires: summaries written before the seed ranges lack it.
  j["seed_range"] = seedRangeName(r.spec.settings.seed);
  for (const auto& [key, metric] : kPerEpisode) {
    const MeanCi m = meanCi(collect(r, metric));
    j[key] = m.mean;
    j[std::string(key) + "_ci95"] = m.half;
  }
  std::vector<double> bounds;
  for (const env::EpisodeResult& e : r.episodes) bounds.push_back(e.lower_bound_s);
  const MeanCi bound = meanCi(bounds);
  j["mean_lower_bound_s"] = bound.mean;
  j["mean_lower_bound_s_ci95"] = bound.half;
  if (r.spec.policy == PolicyKind::Oracle) j["oracle_forecast_misses"] = r.forecast_misses;
  const bool closeups = config::secondLook(r.spec.settings.detect);
  if (closeups) {
    for (const auto& [key, metric] : kCloseUp) {
      const MeanCi m = meanCi(collect(r, metric));
      j[key] = m.mean;
      j[std::string(key) + "_ci95"] = m.half;
    }
    // Pooled over the episodes: every detection of a real crack wider than 2 px where it was seen.
    long n = 0, within = 0;
    double err = 0.0;
    for (const env::EpisodeResult& e : r.episodes)
      n += e.metrics.widths_measured, within += e.metrics.widths_within_30pct, err += e.metrics.width_error_sum;
    j["width_error"] = {{"detections", n},
                        {"mean_relative_error", n > 0 ? nlohmann::json(err / double(n)) : nlohmann::json()},
                        {"within_30pct", n > 0 ? nlohmann::json(double(within) / double(n)) : nlohmann::json()}};
  }
  nlohmann::json missReasons = nlohmann::json::object();
  for (int k = 0; k < deck::kMissReasonCount; ++k) {
    if (deck::MissReason(k) == deck::MissReason::RejectedAtCloseup && !closeups) continue;
    missReasons[deck::toString(deck::MissReason(k))] =
        meanCi(collect(r, [k](const env::EpisodeMetrics& m) { return double(m.miss_reasons[size_t(k)]); })).mean;
  }
  j["miss_reasons"] = missReasons;
  nlohmann::json kinds = nlohmann::json::object();
  for (const auto& [key, count] : kFalseKinds)
    kinds[key] = meanCi(collect(r, [count](const env::EpisodeMetrics& m) { return double(m.*count); })).mean;
  j["false_detection_kinds"] = kinds;
  return j;
}

void checkSummary(const nlohmann::json& run, const std::string& where) {
  if (!run.is_object()) throw core::Error("summary", where + ": not an object");
  for (const SettingKey& k : kSettingKeys) {
    const auto it = run.find(k.key);
    if (it == run.end()) throw core::Error("summary", where + ": '" + k.key + "' is missing");
    if (k.text ? !it->is_string() : !it->is_number_integer())
      throw core::Error("summary", where + ": '" + k.key + "' is " + it->dump() + ", not " +
                                       (k.text ? "a string" : "a whole number"));
  }
  for (const auto& [key, metric] : kPerEpisode) {
    requireFigure(run, key, where);
    requireFigure(run, std::string(key) + "_ci95", where);
  }
  for (const char* group : {"miss_reasons", "false_detection_kinds"})
    if (!run.contains(group) || !run[group].is_object())
      throw core::Error("summary", where + ": '" + group + "' is missing or not an object");
  for (int k = 0; k < deck::kMissReasonCount; ++k)
    if (deck::MissReason(k) != deck::MissReason::RejectedAtCloseup || run["miss_reasons"].contains(deck::toString(deck::MissReason(k))))
      requireFigure(run["miss_reasons"], deck::toString(deck::MissReason(k)), where + ": miss_reasons");
  // The second look's figures are all there or none (a survey without close-ups).
  if (run.contains(kCloseUp[0].first))
    for (const auto& [key, metric] : kCloseUp) {
      requireFigure(run, key, where);
      requireFigure(run, std::string(key) + "_ci95", where);
    }
  for (const auto& [key, count] : kFalseKinds) requireFigure(run["false_detection_kinds"], key, where + ": false_detection_kinds");
}

std::string episodesCsvHeader(bool closeups) {
  return std::string("density,cars,cracks,false_cracks,detector,policy,episode,seed,reward,completion_time_s,steps,moves,"
                     "pauses,forced_pauses,skips,revisits,cracks_total,cracks_detected,detections,false_detections,coverage,"
                     "mean_vehicles_on_deck,mean_occupancy,completed,truncated,incidents,backend,master_seed,lower_bound_s") +
         (closeups ? ",closeups,closeup_time_s\n" : "\n");
}

std::string episodesCsvRows(const CellResult& r, bool closeups) {
  const config::Settings& s = r.spec.settings;
  std::ostringstream o;
  o.precision(10);
  for (size_t i = 0; i < r.episodes.size(); ++i) {
    const env::EpisodeResult& e = r.episodes[i];
    const env::EpisodeMetrics& m = e.metrics;
    o << config::toString(s.traffic.density) << ',' << s.traffic.fixed_count << ',' << s.cracks.count << ','
      << s.cracks.false_count << ',' << config::toString(s.detect.kind) << ',' << toString(r.spec.policy) << ',' << i
      << ',' << e.seed << ',' << m.total_reward << ',' << m.completion_time_s << ',' << m.steps << ',' << m.moves
      << ',' << m.pauses << ',' << m.forced_pauses << ',' << m.skips << ',' << m.revisits << ',' << m.cracks_total
      << ',' << m.cracks_detected << ',' << m.detections << ',' << m.false_detections << ',' << m.coverage << ','
      << m.mean_vehicles_on_deck << ',' << m.mean_occupancy << ',' << m.completed << ',' << m.truncated << ','
      << s.traffic.incidents << ',' << config::toString(s.traffic.backend) << ',' << s.seed << ',' << e.lower_bound_s;
    if (closeups) o << ',' << m.closeups << ',' << m.closeup_time_s;
    o << '\n';
  }
  return o.str();
}

}  // namespace shm::experiment
