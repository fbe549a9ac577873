#include "experiment/claims.hpp"

#include "core/number_text.hpp"

#include <algorithm>
#include <cmath>

namespace shm::experiment {
namespace {

using core::fixed;
using nlohmann::json;
using Key = ReportCells::Key;

struct Stat {
  double mean = 0, half = 0;
};

Stat stat(const json& run, const std::string& key) { return {figure(run, key), figure(run, key + "_ci95")}; }

/// Whether two 95 % intervals do not overlap.
bool separated(const Stat& a, const Stat& b) { return std::abs(a.mean - b.mean) > a.half + b.half; }

std::string setting(const Key& k) {
  return (std::get<0>(k) == "cars" ? std::to_string(std::get<1>(k)) + " cars" : "density " + std::get<0>(k)) + ", " +
         std::to_string(std::get<2>(k)) + " cracks, " + std::to_string(std::get<3>(k)) + " false";
}

std::string signedFixed(double v, int digits) { return (std::signbit(v) ? "" : "+") + fixed(v, digits); }

double time(const json& run) { return figure(run, "mean_completion_time_s"); }
double reward(const json& run) { return figure(run, "mean_reward"); }
double recall(const json& run) { return figure(run, "detection_recall"); }

struct Pair {
  Key key;
  const json* canny;
  const json* cnn;
};

/// Canny/CNN cells of the same setting flown by the PPO policy, for the detector claims.
std::vector<Pair> detectorPairs(const ReportCells& cells) {
  std::vector<Pair> out;
  for (const auto& [key, run] : cells.all()) {
    if (std::get<4>(key) != "canny" || std::get<5>(key) != "ppo") continue;
    Key other = key;
    std::get<4>(other) = "cnn";
    if (const json* cnn = cells.find(other)) out.push_back({key, &run, cnn});
  }
  return out;
}

void detectorClaims(const std::vector<Pair>& pairs, std::vector<Claim>& out) {
  if (pairs.empty()) return;
  struct Reduction {
    double share;
    const Pair* pair;
  };
  std::vector<Reduction> reductions, separate;
  for (const Pair& p : pairs) {
    reductions.push_back({1 - time(*p.canny) / time(*p.cnn), &p});
    if (separated(stat(*p.canny, "mean_completion_time_s"), stat(*p.cnn, "mean_completion_time_s")))
      separate.push_back(reductions.back());
  }
  std::vector<double> shares;
  for (const Reduction& r : reductions) shares.push_back(r.share);
  std::sort(shares.begin(), shares.end());
  const double median = shares[shares.size() / 2];
  const Reduction* best = nullptr;  // the first of the largest
  for (const Reduction& r : separate)
    if (!best || r.share > best->share) best = &r;
  out.push_back({"Canny up to 40 % lower task completion time than CNN",
                 "median reduction " + fixed(100 * median, 1) + " % over " + std::to_string(reductions.size()) +
                     " settings; intervals separate in " + std::to_string(separate.size()) +
                     (best ? ", the largest of those " + fixed(100 * best->share, 1) + " % (" + setting(best->pair->key) + ")"
                           : ""),
                 best && best->share >= 0.3 ? "holds" : "does not hold",
                 "Task completion time is simulated flight and pause time: a move takes cell / speed, a pause one SUMO "
                 "step. A detector's compute time does not enter it, so the detectors differ only through what the "
                 "policy does with their reports (the crack channel of the observation)."});

  const Pair* gainBest = nullptr;
  double gain = 0;
  for (const Pair& p : pairs) {
    const double g = recall(*p.cnn) - recall(*p.canny);
    if (!gainBest || g > gain) gainBest = &p, gain = g;
  }
  out.push_back({"CNN up to 12 % better damage detection",
                 "largest gain " + signedFixed(100 * gain, 1) + " points of cracks found (" + setting(gainBest->key) +
                     ": Canny " + fixed(100 * recall(*gainBest->canny), 0) + " %, CNN " +
                     fixed(100 * recall(*gainBest->cnn), 0) + " %)",
                 gain > 0 ? "holds" : "does not hold",
                 "Detection is counted against the ground truth (a report within the match tolerance of a real crack). "
                 "The columns 'false detections' show the price each detector pays for its recall."});

  const Pair* ratioBest = nullptr;
  double ratio = 0;
  for (const Pair& p : pairs) {
    if (!(reward(*p.canny) > 0)) continue;
    const double q = reward(*p.cnn) / reward(*p.canny);
    if (std::isnan(q)) continue;
    // The largest ratio; on a tie the later setting in key order, as a comparison of (ratio, key) picks.
    if (!ratioBest || q > ratio || (q == ratio && p.key > ratioBest->key)) ratioBest = &p, ratio = q;
  }
  if (ratioBest)
    out.push_back({"CNN 1.8x the reward of Canny", "largest ratio " + fixed(ratio, 2) + "x (" + setting(ratioBest->key) + ")",
                   ratio >= 1.8 ? "holds" : (ratio > 1 ? "in kind (CNN higher)" : "does not hold"),
                   "The reward pays r_c = +10 for every new report, true or false (a UAV cannot know the truth), so a "
                   "detector's reward follows how much it reports."});
}

void policyClaims(const ReportCells& cells, std::vector<Claim>& out) {
  int higher = 0, beat = 0, total = 0;
  double episodes = 0, truncated = 0;
  for (const auto& [key, run] : cells.all()) {
    if (std::get<5>(key) != "ppo") continue;
    episodes += figure(run, "episodes");
    truncated += truncatedShare(run) * figure(run, "episodes");
    Key other = key;
    std::get<5>(other) = "random";
    const json* rnd = cells.find(other);
    if (!rnd) continue;
    ++total;
    const bool above = reward(run) > reward(*rnd);
    higher += above;
    beat += above && separated(stat(run, "mean_reward"), stat(*rnd, "mean_reward"));
  }
  if (total)
    out.push_back({"PPO beats a random policy",
                   "PPO's mean reward higher in " + std::to_string(higher) + " of " + std::to_string(total) +
                       " settings, with separated intervals in " + std::to_string(beat) +
                       " (a random cell has few, widely spread episodes); " + fixed(truncated, 0) + " of " +
                       fixed(episodes, 0) + " PPO episodes ran into env.max_steps",
                   beat == total ? "holds" : (higher >= 0.75 * total ? "mostly, in the means" : "does not hold"),
                   "Random flight revisits cells many times (r_v = -1 and r_m = -1 per step) before the deck is complete. "
                   "A policy flown by its most likely action can circle where its observation repeats, which costs a "
                   "whole episode of moves; the count of episodes that ran into env.max_steps says whether it did."});

  double worst = 0;
  int n = 0;
  for (const std::string& density : reportDensities())
    for (const std::string& detector : reportDetectors()) {
      const json* p = cells.find({density, -1, kTableCracks, 0, detector, "ppo"});
      const json* l = cells.find({density, -1, kTableCracks, 0, detector, "lawnmower"});
      if (!p || !l) continue;
      ++n;
      worst = std::max(worst, time(*p) / time(*l));
    }
  if (n)
    out.push_back({"(this tool's target) PPO completion time at most 1.3x the lawnmower's",
                   "largest ratio " + fixed(worst, 2) + "x over " + std::to_string(n) + " density/detector settings",
                   worst <= 1.3 ? "holds" : "does not hold",
                   "The lawnmower flies the serpentine sweep (n - 1 moves on an n-cell grid, the lower bound) and waits "
                   "where Alg. 1 makes it; the policy must learn a sweep from the egocentric observation."});
}

}  // namespace

std::vector<Claim> tableClaims(const ReportCells& cells) {
  std::vector<Claim> out;
  detectorClaims(detectorPairs(cells), out);
  policyClaims(cells, out);
  return out;
}

namespace {

// Standing traffic: queues at the deck exits (density jam) or vehicles stopped in a lane. The
// other settings of the congestion sweep are free flow, its control.
bool standing(const CongestionCells::Setting& s) { return s.first == "jam" || s.second > 0; }

std::string settingName(const CongestionCells::Setting& s) {
  return s.first + "+" + std::to_string(s.second) + " incidents";
}

// PPO's completion time over `other`'s in each setting with standing traffic (or each in free
// flow): "name 0.86x, ..." and the range of the ratios.
struct Ratios {
  std::string measured;
  double lo = 1e300, hi = -1e300;
};

Ratios ppoOver(const CongestionCells& cells, const std::string& other, bool keep_standing) {
  Ratios r;
  for (const CongestionCells::Setting& s : cells.settings()) {
    const json *ppo = cells.find(s, "ppo"), *base = cells.find(s, other);
    if (!ppo || !base || standing(s) != keep_standing) continue;
    const double q = time(*ppo) / time(*base);
    r.lo = std::min(r.lo, q), r.hi = std::max(r.hi, q);
    r.measured += (r.measured.empty() ? "" : ", ") + settingName(s) + " " + fixed(q, 2) + "x";
  }
  return r;
}

std::string verdict(const Ratios& r, double bound) {
  return r.hi <= bound ? "holds" : (r.lo <= bound ? "in part" : "does not hold");
}

}  // namespace

std::vector<Claim> congestionClaims(const CongestionCells& cells) {
  std::vector<Claim> out;
  std::vector<const json*> mower;
  std::string free_flow_skips;
  for (const CongestionCells::Setting& s : cells.settings())
    if (const json* m = cells.find(s, "lawnmower")) {
      if (standing(s))
        mower.push_back(m);
      else
        free_flow_skips += (free_flow_skips.empty() ? "" : ", ") + settingName(s) + " " + fixed(figure(*m, "skips"), 1);
    }
  if (!mower.empty()) {
    double pLo = 1e300, pHi = -1e300, sLo = 1e300, sHi = -1e300, back = 0, lost = 0;
    size_t skipped = 0;
    for (const json* r : mower) {
      pLo = std::min(pLo, figure(*r, "pauses")), pHi = std::max(pHi, figure(*r, "pauses"));
      sLo = std::min(sLo, figure(*r, "skips")), sHi = std::max(sHi, figure(*r, "skips"));
      skipped += figure(*r, "skips") > 0;
      back += figure(*r, "cells_revisited");
      lost += figure(*r, "cells_given_up");
    }
    out.push_back({"Alg. 1: the UAV pauses while traffic covers an unfinished cell and skips it after delta pauses",
                   "lawnmower: pauses " + fixed(pLo, 0) + "-" + fixed(pHi, 0) + " and skips " + fixed(sLo, 1) + "-" +
                       fixed(sHi, 1) + " per episode over " + std::to_string(mower.size()) +
                       " settings with standing traffic" +
                       (free_flow_skips.empty() ? "" : "; skips in free flow: " + free_flow_skips),
                   skipped == mower.size() ? "holds" : "in part",
                   "Standing queues (density jam: a signal at every deck exit; incidents: a vehicle stopped in its lane) "
                   "hold a cell for longer than delta pauses, which free-flowing traffic never does."});
    out.push_back({"Alg. 1: a skipped cell is surveyed later",
                   "lawnmower: " + fixed(back, 1) + " cells per episode completed on a revisit, " + fixed(lost, 1) +
                       " given up (still blocked on the revisit), summed over the settings with standing traffic",
                   back > 0 ? "holds" : "does not hold",
                   "This tool's rule for a cell still blocked on its revisit: wait delta pauses again, then give it up "
                   "(reported as not inspected because of traffic), so the survey ends."});
  }
  struct RatioClaim {
    const char* other;  ///< the policy PPO is timed against
    bool standing;      ///< standing traffic, or free flow
    double bound;       ///< PPO's time over the other's, at most
    const char* claim;  ///< as results/README.md states it
    const char* why;    ///< the reason beside the verdict
  };
  static const RatioClaim kRatioClaims[] = {
      {"lawnmower", true, 0.85, "(this tool's target) under standing traffic PPO takes at most 0.85x the lawnmower's time",
       "A policy can leave a queued cell for later and come back when the queue has moved on; the lawnmower waits "
       "wherever its sweep meets a queue."},
      {"greedy", true, 1.0, "(this tool's target) under standing traffic PPO is no slower than greedy",
       "Greedy flies to the nearest cell with no traffic now and leaves every occupied one for last, queues and "
       "passing traffic alike; the policy's way to work goes round cells where a vehicle stands, and it learned from "
       "episodes with standing queues when to take it."},
      {"lawnmower", false, 1.02, "(this tool's target) in free flow PPO takes at most 1.02x the lawnmower's time",
       "Free-flowing vehicles leave a cell within seconds: pausing costs little, and a fixed sweep is already close to "
       "the shortest survey."}};
  for (const RatioClaim& c : kRatioClaims)
    if (const Ratios r = ppoOver(cells, c.other, c.standing); !r.measured.empty())
      out.push_back({c.claim, r.measured, verdict(r, c.bound), c.why});
  return out;
}

nlohmann::json toJson(const std::vector<Claim>& claims) {
  json out = json::array();
  for (const Claim& c : claims)
    out.push_back({{"claim", c.claim}, {"measured", c.measured}, {"verdict", c.verdict}, {"why", c.why}});
  return out;
}

}  // namespace shm::experiment
