#include "deck/misses.hpp"

#include "deck/surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace shm::deck {

namespace {

constexpr double kUnhiddenShare = 0.5;  // of the part in view, for "seen unoccluded"
constexpr double kWholeShare = 0.95;    // of the crack in the frame, for "seen whole" (jags reach past the spine)
constexpr double kResolveSigmas = 3.0;  // darkening a pixel must show over the sensor noise

std::string num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::string toString(MissReason reason) {
  switch (reason) {
    case MissReason::NeverSeen: return "never_seen_unoccluded";
    case MissReason::TooNarrow: return "narrower_than_resolved";
    case MissReason::Merged: return "merged_into_other_report";
    case MissReason::OutsideTolerance: return "matched_outside_tolerance";
    case MissReason::FrameBorder: return "at_frame_border_only";
    case MissReason::UnderThreshold: return "scored_under_threshold";
    case MissReason::RejectedAtCloseup: return "rejected_at_closeup";
  }
  return "unknown";
}

bool seesUnoccluded(const CrackView& v) { return v.in_frame > 0.0 && v.visible >= kUnhiddenShare * v.in_frame; }

bool seesWhole(const CrackView& v) { return seesUnoccluded(v) && v.in_frame >= kWholeShare; }

std::vector<core::Vec2> spineSamples(const Crack& crack, double step_m) {
  std::vector<core::Vec2> out;
  for (const core::Polyline& line : crack.spine) {
    if (line.size() == 1) out.push_back(line[0]);
    for (size_t i = 1; i < line.size(); ++i) {
      const core::Vec2 a = line[i - 1], d = line[i] - a;
      const int n = std::max(1, int(std::ceil(d.norm() / step_m)));
      for (int k = i == 1 ? 0 : 1; k <= n; ++k) out.push_back(a + d * (double(k) / n));
    }
  }
  return out;
}

bool cameraResolves(double width_m, double gsd_m, double noise_sigma) {
  const double darkening = kCrackAlpha * std::min(1.0, width_m / gsd_m) * (kConcreteGrey - kCrackTone);
  return width_m >= gsd_m && darkening >= std::max(1.0, kResolveSigmas * noise_sigma);
}

MissReason missReason(const CrackEvidence& e, bool resolvable) {
  if (e.frames_unoccluded == 0) return MissReason::NeverSeen;
  if (e.closeups > 0) return MissReason::RejectedAtCloseup;
  if (!resolvable) return MissReason::TooNarrow;
  if (e.reported_in_tolerance) return MissReason::Merged;
  if (e.reported_near) return MissReason::OutsideTolerance;
  if (e.frames_whole == 0) return MissReason::FrameBorder;
  return MissReason::UnderThreshold;
}

std::string missesCsv(const std::vector<MissRow>& rows) {
  std::ostringstream s;
  s << "id,kind,length_m,width_m,width_px,frames_unoccluded,best_score,reason\n";
  for (const MissRow& r : rows)
    s << r.id << ',' << toString(r.kind) << ',' << num(r.length_m, 3) << ',' << num(r.width_m, 3) << ','
      << num(r.width_px, 3) << ',' << r.evidence.frames_unoccluded << ',' << num(r.evidence.best_score, 4) << ','
      << toString(r.reason) << '\n';
  return s.str();
}

}  // namespace shm::deck
