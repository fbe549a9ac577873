#include "experiment/twin_campaign.hpp"

#include "core/error.hpp"
#include "core/output_dir.hpp"
#include "core/seed_mix.hpp"
#include "experiment/env_factory.hpp"
#include "experiment/run_sweep.hpp"
#include "twin/run_folder.hpp"
#include "twin/store.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace fs = std::filesystem;

namespace shm::experiment {

namespace {

constexpr std::uint64_t kSurveyStream = 0x5457494E53525659ULL;  // "TWINSRVY": each survey's run seed
constexpr std::uint64_t kGrowthStream = 0x5457494E47524F57ULL;  // "TWINGROW": the deck's growth

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::json truthJson(const twin::DeckState& s, int survey, const std::string& date) {
  nlohmann::json cracks = nlohmann::json::array();
  for (const twin::TrueCrack& c : s.cracks) {
    const auto [lo, hi] = core::bounds(c.crack.spine.front());
    cracks.push_back({{"id", c.id},
                      {"kind", deck::toString(c.crack.kind)},
                      {"length_m", c.crack.length_m},
                      {"width_m", c.crack.width_m},
                      {"width_rate_per_year", c.width_rate_per_year},
                      {"length_rate_per_year", c.length_rate_per_year},
                      {"born_day", c.born_day},
                      {"deck_x", 0.5 * (lo.x() + hi.x())},
                      {"deck_y", 0.5 * (lo.y() + hi.y())}});
  }
  return {{"survey", survey}, {"date", date}, {"day", s.day}, {"cracks", cracks}};
}

}  // namespace

nlohmann::json trackingScore(const std::vector<ScoredSurvey>& surveys, const std::vector<twin::Track>& tracks,
                             double tolerance_m) {
  std::map<int, std::set<int>> surveysOf, idsOf;  // real crack -> surveys found in, twin ids given
  std::map<int, std::set<int>> realOf;             // twin id -> real cracks it was given to
  std::map<int, const twin::TrueCrack*> real;
  std::map<int, int> firstSurveyOf;                // twin id -> survey of its first sighting
  for (const twin::Track& t : tracks) firstSurveyOf[t.id] = t.history.front().survey;
  int falseNew = 0, detections = 0, falseDetections = 0;
  for (size_t k = 0; k < surveys.size(); ++k) {
    const ScoredSurvey& s = surveys[k];
    const double previousDay = k > 0 ? surveys[k - 1].truth.day : -1.0;
    std::map<int, bool> newIsReal;  // twin ids first seen in survey k -> some detection is a crack born since k-1
    for (size_t d = 0; d < s.centres.size(); ++d) {
      ++detections;
      int best = -1;
      double bestDist = std::max(tolerance_m, 0.3 * s.lengths_m[d]);
      for (const twin::TrueCrack& c : s.truth.cracks) {
        const double dist = deck::distanceTo(c.crack, s.centres[d]);
        if (dist <= bestDist) bestDist = dist, best = c.id;
      }
      const int id = s.crack_ids[d];
      if (best >= 0) {
        surveysOf[best].insert(int(k));
        idsOf[best].insert(id);
        realOf[id].insert(best);
        for (const twin::TrueCrack& c : s.truth.cracks)
          if (c.id == best) real[best] = &c;
      } else {
        ++falseDetections;
      }
      if (firstSurveyOf[id] == int(k)) {
        bool born = false;
        if (best >= 0)
          for (const twin::TrueCrack& c : s.truth.cracks)
            if (c.id == best && c.born_day > previousDay) born = true;
        newIsReal[id] = newIsReal[id] || born;
      }
    }
    if (k > 0)
      for (const auto& [id, isReal] : newIsReal) falseNew += !isReal;
  }

  int multi = 0, switched = 0, bornFound = 0, bornRecalled = 0, bornTotal = 0;
  std::set<int> bornIds;
  for (const ScoredSurvey& s : surveys)
    for (const twin::TrueCrack& c : s.truth.cracks)
      if (c.born_day > 0) bornIds.insert(c.id);
  bornTotal = int(bornIds.size());
  nlohmann::json growth = nlohmann::json::array();
  std::vector<double> errors, errorsAll;
  for (const auto& [crack, found] : surveysOf) {
    const std::set<int>& ids = idsOf[crack];
    const bool one = ids.size() == 1 && realOf[*ids.begin()].size() == 1;
    if (found.size() >= 2) {
      ++multi;
      switched += !one;
    }
    if (bornIds.count(crack)) {
      ++bornFound;
      // Its first detection started a new twin crack in that survey.
      const int first = *found.begin();
      bool started = false;
      for (int id : ids) started = started || firstSurveyOf[id] == first;
      bornRecalled += started;
    }
    if (found.size() >= 3 && one) {
      const twin::Track& t = *std::find_if(tracks.begin(), tracks.end(), [&](const twin::Track& x) { return x.id == *ids.begin(); });
      const double truth = real[crack]->width_rate_per_year;
      const double err = truth > 0 ? std::abs(t.width_rate_per_year - truth) / truth : std::nan("");
      if (std::isfinite(err)) {
        errorsAll.push_back(err);
        if (t.width_sightings >= 3) errors.push_back(err);
      }
      growth.push_back({{"crack", crack},
                        {"twin_crack", t.id},
                        {"surveys", found.size()},
                        {"width_sightings", t.width_sightings},
                        {"true_width_rate_per_year", truth},
                        {"estimated_width_rate_per_year", t.width_rate_per_year},
                        {"relative_error", err}});
    }
  }
  const int later = std::max<int>(1, int(surveys.size()) - 1);
  const auto share = [](int a, int b) { return b > 0 ? double(a) / b : std::nan(""); };
  nlohmann::json j = {{"surveys", surveys.size()},
                      {"detections", detections},
                      {"false_detections", falseDetections},
                      {"twin_cracks", tracks.size()},
                      {"real_cracks_found", surveysOf.size()},
                      {"real_cracks_found_in_2_or_more_surveys", multi},
                      {"identity_switches", switched},
                      {"identity_switch_fraction", share(switched, multi)},
                      {"new_cracks_born", bornTotal},
                      {"new_cracks_found", bornFound},
                      {"new_crack_recall", share(bornRecalled, bornFound)},
                      {"false_new_cracks", falseNew},
                      {"false_new_cracks_per_survey", surveys.size() > 1 ? double(falseNew) / later : 0.0},
                      {"growth_cracks", errors.size()},
                      {"growth_rate_error", median(errors)},
                      {"growth_cracks_all_widths", errorsAll.size()},
                      {"growth_rate_error_all_widths", median(errorsAll)},
                      {"growth", growth}};
  // JSON has no NaN: an undefined figure (nothing to count) is null.
  for (auto& [key, value] : j.items())
    if (value.is_number_float() && !std::isfinite(value.get<double>())) value = nullptr;
  return j;
}

void runCampaign(const CampaignPlan& plan, const dist::Communicator& comm, const std::string& twin_path,
                 const fs::path& out) {
  if (plan.surveys < 1) throw core::Error("--surveys", std::to_string(plan.surveys) + " must be at least 1");
  if (plan.interval_days < 1) throw core::Error("--interval-days", std::to_string(plan.interval_days) + " must be at least 1");
  twin::validate(plan.settings.twin_growth);
  const int startDay = twin::dayNumber(plan.start_date, "--start");
  core::OutputDir dir(out, "shm_twin campaign");

  // The deck the surveys fly, for placing and growing its cracks.
  EnvBundle bundle = makeEnv(plan.settings, plan.net);
  const deck::DeckModel& model = bundle.env->deck();
  core::Rng growth(core::mixSeed(plan.settings.seed, kGrowthStream, 0));
  twin::DeckState state = twin::initialState(deck::placeFeatures(model, plan.settings.cracks, growth), plan.settings.twin_growth, growth);

  const std::uint64_t surfaceSeed = core::mixSeed(plan.settings.seed, kGrowthStream, 1);
  std::vector<ScoredSurvey> scored;
  nlohmann::json truth = nlohmann::json::array();
  for (int k = 0; k < plan.surveys; ++k) {
    if (k > 0) state = twin::grown(state, plan.interval_days, model, plan.settings.cracks, plan.settings.twin_growth, growth);
    const std::string date = twin::dateOf(startDay + k * plan.interval_days);
    char name[32];
    std::snprintf(name, sizeof name, "surveys/survey_%02d", k);
    SweepPlan survey;
    survey.settings = {plan.settings};
    survey.settings.front().seed = core::mixSeed(plan.settings.seed, kSurveyStream, std::uint64_t(k));
    survey.policies = {plan.policy};
    survey.net = plan.net;
    survey.model = plan.model;
    survey.episodes = 1;
    survey.progress = plan.progress;
    // The same concrete every survey: its stains and marks are where they were.
    survey.features = std::make_shared<const env::FixedDeck>(env::FixedDeck{twin::truthOf(state), surfaceSeed});
    const fs::path staged = dir.stage(name);
    runSweep(survey, comm, staged);
    if (comm.rank() != 0) continue;
    twin::RunFolder run = twin::readRunFolder(staged.string());
    run.path = (out / name).string();  // where it will be once the campaign's --out is in place
    const twin::IngestResult r = twin::ingest(twin_path, run, date, plan.settings.twin_tracker);
    if (!r.added)
      throw core::Error("campaign", twin_path + " already holds survey " + std::to_string(k) +
                                        "'s run: start a campaign with a new twin file");
    if (plan.progress)
      std::fprintf(stderr, "survey %d/%d (%s): %zu detections, %d new cracks in the twin\n", k + 1, plan.surveys,
                   date.c_str(), run.detections.size(), r.new_cracks);
    ScoredSurvey s{state, {}, {}, r.crack_of_detection};
    for (const twin::RunDetection& d : run.detections) s.centres.push_back(d.centre_deck), s.lengths_m.push_back(d.length_m);
    scored.push_back(std::move(s));
    truth.push_back(truthJson(state, k, date));
  }
  if (comm.rank() != 0) return;
  // Scored by the twin's final ids: a later survey may have merged two pieces into one crack.
  const twin::TwinSnapshot final = twin::readTwin(twin_path);
  for (size_t k = 0; k < scored.size(); ++k) {
    const size_t id = final.surveys.size() - scored.size() + k;
    if (final.detection_cracks[id].size() == scored[k].crack_ids.size()) scored[k].crack_ids = final.detection_cracks[id];
  }
  nlohmann::json score = trackingScore(scored, final.cracks, plan.settings.detect.match_tolerance_m);
  score["twin"] = twin_path;
  score["interval_days"] = plan.interval_days;
  score["seed"] = plan.settings.seed;
  dir.writeText("truth.json", nlohmann::json{{"surveys", truth}}.dump(2) + "\n");
  dir.writeText("tracking.json", score.dump(2) + "\n");
  dir.commit();
}

}  // namespace shm::experiment
