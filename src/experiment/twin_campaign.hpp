#pragma once
// A survey campaign for the bridge's digital twin (twin/): K surveys of the same deck over its
// life, `interval_days` apart, each under its own traffic and seed. The deck's cracks grow between
// surveys by twin/growth.hpp's law (new ones appear), each survey is flown as shm_cosim flies one
// sweep cell (its run folder in --out/surveys/), ingested into the twin file, and at the end the
// twin is scored against the ground truth the campaign kept (never shown to the tracker):
// --out/tracking.json and --out/truth.json.

#include "dist/communicator.hpp"
#include "experiment/inspection_run.hpp"
#include "experiment/settings.hpp"
#include "twin/growth.hpp"
#include "twin/tracking.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace shm::experiment {

struct CampaignPlan {
  Settings settings;               ///< validated; seed: the campaign's master seed; twin_growth, twin_tracker
  std::string net;
  PolicyKind policy = PolicyKind::Lawnmower;
  std::string model;               ///< PPO policy file; empty = the shipped one
  int surveys = 6;
  int interval_days = 90;
  std::string start_date = "2026-01-05";  ///< date of the first survey, YYYY-MM-DD
  bool progress = true;
};

/// What the campaign scores: one survey's truth and its detections with the crack the twin gave each.
struct ScoredSurvey {
  twin::DeckState truth;
  std::vector<core::Vec2> centres;  ///< detections' centres, deck m
  std::vector<double> lengths_m;    ///< detections' measured lengths, m
  std::vector<int> crack_ids;       ///< the twin's crack per detection
};

/// The tracking figures of `surveys` given the twin's final cracks `tracks`: a detection is of the
/// real crack whose spine is nearest its centre, within max(tolerance_m, 0.3 x its length), else of
/// none. Keys: identity_switch_fraction (real cracks found in 2+ surveys whose detections do not
/// all carry one crack id of their own), new_crack_recall (cracks born after the first survey and
/// found: share whose first detection started a new twin crack), false_new_cracks_per_survey (new
/// twin cracks in surveys 2.. that are no crack born since the survey before, per such survey),
/// growth_rate_error (median |estimated - true| / true width growth rate over real cracks found in
/// 3+ surveys under one identity whose width rate was fitted through 3+ full, resolvable sightings;
/// growth_rate_error_all_widths: the same over all of them, narrow ones included), with their
/// counts and the per-crack growth figures.
nlohmann::json trackingScore(const std::vector<ScoredSurvey>& surveys, const std::vector<twin::Track>& tracks,
                             double tolerance_m);

/// Flies the campaign, ingesting into `twin_path`, and writes `out` (staged, replaced whole at the
/// end, core/output_dir.hpp; the twin file is written survey by survey, each ingest one transaction).
void runCampaign(const CampaignPlan& plan, const dist::Communicator& comm, const std::string& twin_path,
                 const std::filesystem::path& out);

}  // namespace shm::experiment
