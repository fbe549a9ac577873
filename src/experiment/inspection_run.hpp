#pragma once
// One sweep cell of the main job: `episodes` inspection episodes of one policy under one
// setting, each with its own SUMO run, summarised for summary.json and episodes.csv.

#include "experiment/settings.hpp"
#include "env/run_episode.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace shm::experiment {

enum class PolicyKind { Random, Lawnmower, Ppo, Greedy, QueueAware, Oracle };

/// Parses "random", "lawnmower", "ppo", "greedy", "queue-aware" or "oracle"; core::Error("policy", ...) otherwise.
PolicyKind parsePolicy(const std::string& name);
/// Every policy's name, in PolicyKind order, joined by `separator` (for help and error texts).
std::string policyNames(const std::string& separator);
const char* toString(PolicyKind p);

/// A rule policy (lawnmower, greedy or queue-aware) flying `env`, which must outlive it; core::Error
/// ("policy") for any other kind.
std::unique_ptr<rl::Policy> makeRulePolicy(PolicyKind kind, env::InspectionEnv& env);

/// The shipped PPO policy file, trained on the shipped bridge (scripts/train_ppo.sh); what --policy
/// ppo flies without --model, and shm_cosim's default.
std::string shippedPolicy();

struct CellSpec {
  Settings settings;           ///< validated, overrides applied
  std::string net;             ///< SUMO net
  PolicyKind policy = PolicyKind::Lawnmower;
  std::string model;           ///< PPO policy file; empty = the shipped one
  int episodes = 1;
  std::shared_ptr<const env::FixedDeck> features;  ///< every episode flies this deck's features and surface; null = drawn per episode
};

struct CellResult {
  CellSpec spec;
  std::vector<env::EpisodeResult> episodes;
  long forecast_misses = 0;  ///< oracle only: steps whose traffic differed from the recorded one (0 when it replayed exactly)
};

/// The seed range (rl/seeds.hpp) a master seed lies in: "training", "validation", "test", or "none".
std::string seedRangeName(std::uint64_t seed);

/// Seed of episode `i` of any cell: cells share episode seeds, so every scheme meets the same decks.
std::uint64_t episodeSeed(std::uint64_t master, int i);

/// Called after each episode with (episodes done, last result) for progress lines.
using EpisodeCallback = std::function<void(int, const env::EpisodeResult&)>;
/// Called after each episode (index from 0) with the env still holding it, for its crack map.
using EnvCallback = std::function<void(const env::InspectionEnv&, const env::EpisodeResult&, int)>;

/// Called after every step with the episodes done so far, the current one's surveyed share
/// counted as a fraction (e.g. 2.4): progress of a long survey.
using ProgressCallback = std::function<void(double)>;

/// Runs the cell's episodes one after another; `onFrame` (optional) sees every step of the
/// first episode, for recording video.
CellResult runCell(const CellSpec& spec, const EpisodeCallback& onEpisode = {}, const EnvCallback& onEnv = {},
                   const env::FrameCallback& onFrame = {}, const ProgressCallback& onProgress = {});

/// The summary.json object: the sweep values and the means (95 % intervals where they help); a
/// cell that takes close-ups (config::secondLook) adds their figures (kCloseUp), a "width_error"
/// group and the miss reason rejected_at_closeup.
nlohmann::json summaryJson(const CellResult& r);
/// core::Error("summary", ...) naming `where` and the key unless `run` holds every setting and
/// figure summaryJson writes, each of its kind (a figure may be null: a mean of no episodes).
void checkSummary(const nlohmann::json& run, const std::string& where);

/// The header of episodes.csv and one line per episode of a cell; with `closeups` (a sweep where
/// some cell takes close-ups, config::secondLook) two more columns, closeups and closeup_time_s.
std::string episodesCsvHeader(bool closeups = false);
std::string episodesCsvRows(const CellResult& r, bool closeups = false);

/// Mean and the half-width of its 95 % confidence interval (Student t) over `xs`.
struct MeanCi {
  double mean = 0.0;
  double half = 0.0;
};
MeanCi meanCi(const std::vector<double>& xs);

}  // namespace shm::experiment
