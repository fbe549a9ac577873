#include "experiment/paired.hpp"

#include "core/error.hpp"
#include "core/rng.hpp"

#include <algorithm>
#include <cmath>

namespace shm::experiment {

double interquartileMean(std::vector<double> xs) {
  if (xs.empty()) return 0.0;
  std::sort(xs.begin(), xs.end());
  const size_t cut = xs.size() / 4;
  double sum = 0.0;
  for (size_t i = cut; i < xs.size() - cut; ++i) sum += xs[i];
  return sum / double(xs.size() - 2 * cut);
}

double quantile(std::vector<double> xs, double q) {
  if (xs.empty()) throw core::Error("paired", "the quantile of no values");
  std::sort(xs.begin(), xs.end());
  const double pos = std::clamp(q, 0.0, 1.0) * double(xs.size() - 1);
  const size_t lo = size_t(std::floor(pos));
  const size_t hi = std::min(lo + 1, xs.size() - 1);
  return xs[lo] + (pos - double(lo)) * (xs[hi] - xs[lo]);
}

Interval bootstrapMeanInterval(const std::vector<double>& xs, int resamples, std::uint64_t seed, double level) {
  if (xs.empty() || resamples < 1) return {};
  core::Rng rng(seed);
  std::vector<double> means(static_cast<size_t>(resamples));
  for (double& m : means) {
    double sum = 0.0;
    for (size_t i = 0; i < xs.size(); ++i) sum += xs[rng.index(xs.size())];
    m = sum / double(xs.size());
  }
  return {quantile(means, 0.5 * (1.0 - level)), quantile(means, 0.5 * (1.0 + level))};
}

Paired pairedRatios(const std::vector<double>& times, const std::vector<double>& reference, int resamples,
                    std::uint64_t seed) {
  if (times.size() != reference.size())
    throw core::Error("paired", std::to_string(times.size()) + " episodes against " + std::to_string(reference.size()) +
                                    " of the reference: a paired comparison needs the same episodes");
  Paired p;
  p.episodes = int(times.size());
  for (size_t i = 0; i < times.size(); ++i) {
    if (!(reference[i] > 0.0))
      throw core::Error("paired", "the reference's episode " + std::to_string(i) + " took " + std::to_string(reference[i]) +
                                      " s; a ratio needs a time > 0");
    p.ratios.push_back(times[i] / reference[i]);
  }
  if (p.ratios.empty()) return p;
  for (double r : p.ratios) {
    p.mean_ratio += r;
    p.share_faster += r < 1.0;
  }
  p.mean_ratio /= double(p.ratios.size());
  p.share_faster /= double(p.ratios.size());
  p.iqm_ratio = interquartileMean(p.ratios);
  p.ci95 = bootstrapMeanInterval(p.ratios, resamples, seed);
  return p;
}

nlohmann::json pairedJson(const Paired& p, const std::string& reference) {
  return {{"reference", reference},
          {"episodes", p.episodes},
          {"mean_ratio", p.mean_ratio},
          {"ci95_low", p.ci95.low},
          {"ci95_high", p.ci95.high},
          {"iqm_ratio", p.iqm_ratio},
          {"share_faster", p.share_faster},
          {"faster_holds", p.episodes > 0 && p.ci95.high < 1.0},
          {"slower_holds", p.episodes > 0 && p.ci95.low > 1.0}};
}

}  // namespace shm::experiment
