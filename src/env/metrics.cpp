#include "env/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shm::env {

void MetricsTracker::begin(int cracks_total) {
  m_ = EpisodeMetrics{};
  m_.cracks_total = cracks_total;
  found_.assign(size_t(cracks_total), 0);
  tracked_.clear();
  traffic_ = traffic::TrafficStats{};
}

namespace {

constexpr double kSampleStepM = 0.1;  // spine sampling for the share of a crack in view, m
constexpr double kNearFactor = 2.0;   // "near" a crack: within this many match tolerances

}  // namespace

void MetricsTracker::trackMisses(const std::vector<deck::Crack>& cracks, double gsd_m, double noise_sigma,
                                 double tolerance_m) {
  tolerance_m_ = tolerance_m;
  tracked_.clear();
  for (size_t i = 0; i < cracks.size(); ++i) {
    const deck::Crack& c = cracks[i];
    Tracked t;
    t.spine = c.spine;
    t.samples = deck::spineSamples(c, kSampleStepM);
    const auto [lo, hi] = core::bounds(t.samples);
    t.lo = lo, t.hi = hi;
    t.row.id = int(i);
    t.row.kind = c.kind;
    t.row.length_m = c.length_m;
    t.row.width_m = c.width_m;
    t.row.width_px = c.width_m / gsd_m;
    t.resolvable = deck::cameraResolves(c.width_m, gsd_m, noise_sigma);
    tracked_.push_back(std::move(t));
  }
}

deck::CrackView MetricsTracker::viewOf(const Tracked& t, const deck::Frame& f, const core::Mask& hidden) {
  const core::Vec2 flo = f.origin, fhi = f.origin + core::Vec2(f.image.width * f.gsd_m, f.image.height * f.gsd_m);
  if (t.hi.x() < flo.x() || t.lo.x() > fhi.x() || t.hi.y() < flo.y() || t.lo.y() > fhi.y()) return {};
  int in = 0, seen = 0;
  for (const core::Vec2& p : t.samples) {
    const int c = int(std::floor((p.x() - flo.x()) / f.gsd_m)), r = int(std::floor((p.y() - flo.y()) / f.gsd_m));
    if (c < 0 || r < 0 || c >= f.image.width || r >= f.image.height) continue;
    ++in;
    seen += hidden.data.empty() || hidden.at(r, c) == 0;
  }
  const double n = double(t.samples.size());
  return {in / n, seen / n};
}

void MetricsTracker::closeUp(const deck::Frame& closeup, const core::Mask& hidden, double time_s) {
  ++m_.closeups;
  m_.closeup_time_s += time_s;
  for (size_t i = 0; i < tracked_.size(); ++i)
    if (!found_[i] && deck::seesUnoccluded(viewOf(tracked_[i], closeup, hidden))) ++tracked_[i].row.evidence.closeups;
}

void MetricsTracker::frame(const deck::Frame& f, const core::Mask& hidden, const std::vector<detect::Detection>& reported,
                           const std::function<std::vector<detect::Detection>()>& candidates) {
  bool scored = false;
  std::vector<detect::Detection> all;
  for (size_t i = 0; i < tracked_.size(); ++i) {
    Tracked& t = tracked_[i];
    if (found_[i]) continue;
    const deck::CrackView view = viewOf(t, f, hidden);
    if (!deck::seesUnoccluded(view)) continue;
    deck::CrackEvidence& e = t.row.evidence;
    ++e.frames_unoccluded;
    e.frames_whole += deck::seesWhole(view);
    const auto gapTo = [&](const detect::Detection& d) {
      double g = std::numeric_limits<double>::infinity();
      for (const core::Polyline& l : t.spine) g = std::min(g, detect::distanceToRegion(d, l));
      return g;
    };
    bool within = false;
    for (const detect::Detection& d : reported) {
      const double gap = gapTo(d);
      if (gap <= tolerance_m_) within = true, e.best_score = std::max(e.best_score, d.confidence);
      e.reported_near = e.reported_near || gap <= kNearFactor * tolerance_m_;
    }
    e.reported_in_tolerance = e.reported_in_tolerance || within;
    if (within || !candidates) continue;
    if (!scored) all = candidates(), scored = true;
    for (const detect::Detection& d : all)
      if (gapTo(d) <= tolerance_m_) e.best_score = std::max(e.best_score, d.confidence);
  }
}

std::vector<deck::MissRow> MetricsTracker::misses() const {
  std::vector<deck::MissRow> out;
  for (size_t i = 0; i < tracked_.size(); ++i) {
    if (found_[i]) continue;
    deck::MissRow r = tracked_[i].row;
    r.reason = deck::missReason(r.evidence, tracked_[i].resolvable);
    out.push_back(r);
  }
  return out;
}

void MetricsTracker::step(const Control& control, bool revisit, double reward) {
  ++m_.steps;
  m_.total_reward += reward;
  if (control.action == Action::Pause) {
    ++m_.pauses;
    m_.forced_pauses += control.forced;
  } else {
    ++m_.moves;
  }
  m_.skips += control.skip;
  m_.revisits += revisit;
}

void MetricsTracker::detection(const detect::Match& match, const detect::Detection& d, double true_width_m) {
  ++m_.detections;
  constexpr double kWidePx = 2.0, kWithin = 0.3;  // the width figures' crack and their tolerance
  if (true_width_m > 0.0 && d.m_per_px > 0.0 && true_width_m > kWidePx * d.m_per_px) {
    const double err = std::abs(d.width_m - true_width_m) / true_width_m;
    ++m_.widths_measured;
    m_.width_error_sum += err;
    m_.widths_within_30pct += err <= kWithin;
  }
  if (match.kind == detect::MatchKind::TrueCrack && match.index >= 0 && size_t(match.index) < found_.size()) {
    if (!found_[size_t(match.index)]) ++m_.cracks_detected;
    found_[size_t(match.index)] = 1;
  } else {
    ++m_.false_detections;
    ++(match.kind == detect::MatchKind::FalseCrack ? m_.false_on_false_cracks
       : match.kind == detect::MatchKind::Vehicle  ? m_.false_on_vehicles
                                                   : m_.false_other);
  }
}

EpisodeMetrics MetricsTracker::snapshot(double time_s, double coverage, bool completed, bool truncated) const {
  EpisodeMetrics m = m_;
  m.completion_time_s = time_s;
  m.coverage = coverage;
  m.completed = completed;
  m.truncated = truncated;
  m.mean_vehicles_on_deck = traffic_.meanVehicles();
  m.mean_occupancy = traffic_.meanOccupancy();
  for (const deck::MissRow& r : misses()) ++m.miss_reasons[size_t(r.reason)];
  return m;
}

}  // namespace shm::env
