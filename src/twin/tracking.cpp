#include "twin/tracking.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace shm::twin {

namespace {

constexpr double kDaysPerYear = 365.25;

double pointSegment(const core::Vec2& p, const core::Vec2& a, const core::Vec2& b) {
  const core::Vec2 ab = b - a;
  const double n = ab.squaredNorm();
  const double t = n > 0 ? std::clamp((p - a).dot(ab) / n, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double headingGap(double a, double b) { return std::abs(std::remainder(a - b, M_PI)); }

void refresh(Track& t, int survey, const TrackerConfig& cfg) {
  double longest = 0.0;
  for (const Sighting& s : t.history) longest = std::max(longest, s.length_m);
  std::vector<double> years, lengths, widthYears, widths;
  for (const Sighting& s : t.history) {
    if (s.length_m < cfg.partial_share * longest) continue;
    years.push_back(s.day / kDaysPerYear);
    lengths.push_back(s.length_m);
    if (s.width_m < cfg.resolvable_width_m) continue;
    widthYears.push_back(s.day / kDaysPerYear);
    widths.push_back(s.width_m);
  }
  t.width_rate_per_year = logSlope(widthYears, widths);
  t.width_sightings = int(widths.size());
  t.length_rate_per_year = logSlope(years, lengths);
  const Sighting& last = t.history.back();
  if (last.survey != survey) t.state = TrackState::NotSeen;
  else if (t.history.size() == 1) t.state = TrackState::New;
  else {
    const Sighting& before = t.history[t.history.size() - 2];
    const bool stepped = before.width_m > 0 && last.width_m >= (1.0 + cfg.growing_step) * before.width_m;
    const bool rate = t.history.size() >= 3 && t.width_rate_per_year >= cfg.growing_rate_per_year;
    t.state = stepped || rate ? TrackState::Growing : TrackState::Stable;
  }
}

}  // namespace

const char* toString(TrackState s) {
  switch (s) {
    case TrackState::New: return "new";
    case TrackState::Growing: return "growing";
    case TrackState::Stable: return "stable";
    case TrackState::NotSeen: break;
  }
  return "not_seen";
}

TrackState parseTrackState(const std::string& s) {
  for (TrackState t : {TrackState::New, TrackState::Growing, TrackState::Stable, TrackState::NotSeen})
    if (s == toString(t)) return t;
  throw core::Error("twin", "crack state '" + s + "' must be one of new, growing, stable, not_seen");
}

double axisGap(const core::Vec2& a, double heading_a, double length_a, const core::Vec2& b, double heading_b,
               double length_b) {
  const core::Vec2 ua = core::direction(heading_a) * (0.5 * length_a), ub = core::direction(heading_b) * (0.5 * length_b);
  const core::Vec2 a0 = a - ua, a1 = a + ua, b0 = b - ub, b1 = b + ub;
  // Crossing segments touch.
  const auto side = [](const core::Vec2& p, const core::Vec2& q, const core::Vec2& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  if (side(a0, a1, b0) * side(a0, a1, b1) < 0 && side(b0, b1, a0) * side(b0, b1, a1) < 0) return 0.0;
  return std::min({pointSegment(a0, b0, b1), pointSegment(a1, b0, b1), pointSegment(b0, a0, a1), pointSegment(b1, a0, a1)});
}

double logSlope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0;
  int n = 0;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (y[i] > 0) sx += x[i], sy += std::log(y[i]), ++n;
  if (n < 2) return 0.0;
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (y[i] > 0) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (std::log(y[i]) - my);
  return sxx > 0 ? sxy / sxx : 0.0;
}

std::vector<int> trackSurvey(std::vector<Track>& tracks, const std::vector<SurveyDetection>& detections, int survey,
                             double day, int& next_id, const TrackerConfig& cfg, std::vector<Merge>* merges) {
  const double maxAngle = cfg.max_angle_deg * M_PI / 180.0;
  const auto gapOf = [&](const Track& t, const SurveyDetection& d) {
    double best = std::numeric_limits<double>::infinity();
    for (const Sighting& s : t.history) {
      if (s.length_m > cfg.short_m && d.length_m > cfg.short_m && headingGap(s.heading_rad, d.heading_rad) > maxAngle)
        continue;
      best = std::min(best, axisGap(s.centre, s.heading_rad, s.length_m, d.centre, d.heading_rad, d.length_m));
    }
    return best;
  };
  std::vector<std::tuple<double, size_t, size_t>> pairs;  // (gap, track, detection)
  for (size_t t = 0; t < tracks.size(); ++t)
    for (size_t d = 0; d < detections.size(); ++d) {
      const double g = gapOf(tracks[t], detections[d]);
      if (g <= cfg.gate_m) pairs.emplace_back(g, t, d);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> trackOf(detections.size(), -1);  // index into tracks
  std::vector<char> taken(tracks.size(), 0);
  for (const auto& [g, t, d] : pairs)
    if (!taken[t] && trackOf[d] < 0) taken[t] = 1, trackOf[d] = int(t);
  // Pieces of a crack taken in this survey join it.
  for (const auto& [g, t, d] : pairs)
    if (trackOf[d] < 0 && taken[t]) trackOf[d] = int(t);

  // Each taken crack's sighting is its longest piece in this survey.
  std::vector<int> best(tracks.size(), -1);
  for (size_t d = 0; d < detections.size(); ++d) {
    const int t = trackOf[d];
    if (t >= 0 && (best[size_t(t)] < 0 || detections[d].length_m > detections[size_t(best[size_t(t)])].length_m))
      best[size_t(t)] = int(d);
  }
  const size_t existing = tracks.size();
  for (size_t t = 0; t < existing; ++t)
    if (best[t] >= 0) {
      const SurveyDetection& d = detections[size_t(best[t])];
      tracks[t].history.push_back({survey, day, d.centre, d.heading_rad, d.length_m, d.width_m});
    }
  std::vector<int> ids(detections.size());
  for (size_t d = 0; d < detections.size(); ++d) {
    // A second piece of a crack first seen in this survey joins it.
    for (size_t t = existing; t < tracks.size() && trackOf[d] < 0; ++t)
      if (gapOf(tracks[t], detections[d]) <= cfg.gate_m) {
        trackOf[d] = int(t);
        Sighting& s = tracks[t].history.back();
        const SurveyDetection& p = detections[d];
        if (p.length_m > s.length_m) s = {survey, day, p.centre, p.heading_rad, p.length_m, p.width_m};
      }
    if (trackOf[d] < 0) {
      Track t;
      t.id = next_id++;
      const SurveyDetection& s = detections[d];
      t.history.push_back({survey, day, s.centre, s.heading_rad, s.length_m, s.width_m});
      trackOf[d] = int(tracks.size());
      tracks.push_back(std::move(t));
    }
    ids[d] = tracks[size_t(trackOf[d])].id;
  }
  // Cracks not seen now but within the gate of a detection another crack took: pieces of it.
  std::vector<int> into(existing, -1);
  for (const auto& [g, t, d] : pairs)
    if (!taken[t] && into[t] < 0 && trackOf[d] >= 0 && size_t(trackOf[d]) < existing && size_t(trackOf[d]) != t)
      into[t] = trackOf[d];
  for (size_t t = 0; t < existing; ++t) {
    if (into[t] < 0) continue;
    Track& keep = tracks[size_t(into[t])];
    for (const Sighting& s : tracks[t].history) {
      auto at = std::find_if(keep.history.begin(), keep.history.end(), [&](const Sighting& k) { return k.survey >= s.survey; });
      if (at != keep.history.end() && at->survey == s.survey) {
        if (s.length_m > at->length_m) *at = s;
      } else {
        keep.history.insert(at, s);
      }
    }
    if (merges) merges->push_back({tracks[t].id, keep.id});
  }
  std::vector<Track> kept;
  for (size_t t = 0; t < tracks.size(); ++t)
    if (t >= existing || into[t] < 0) kept.push_back(std::move(tracks[t]));
  tracks = std::move(kept);
  for (Track& t : tracks) refresh(t, survey, cfg);
  return ids;
}

}  // namespace shm::twin
