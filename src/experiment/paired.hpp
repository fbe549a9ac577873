#pragma once
// Paired comparison of two policies flown over the same episodes (the sweep gives episode i the same
// seed in every cell, so both met the same deck and the same traffic): per episode the ratio of the
// policy's completion time to the reference's, summarised by its mean with a percentile bootstrap
// interval, its interquartile mean and the share of episodes where the policy was faster. Ratios
// per episode take the deck-to-deck spread out of the comparison, which unpaired means over a
// handful of episodes drown in. Pure functions of their inputs (the bootstrap draws from its seed).

#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

namespace shm::experiment {

/// Mean of the middle half: the mean after dropping floor(n / 4) values from each end of the
/// sorted values (scipy.stats.trim_mean(x, 0.25), as rliable reports it). 0 for no values.
double interquartileMean(std::vector<double> xs);

/// The q-quantile (0-1) of `xs` by linear interpolation between order statistics (numpy's default).
/// `xs` must not be empty.
double quantile(std::vector<double> xs, double q);

/// An interval, both ends included.
struct Interval {
  double low = 0.0;
  double high = 0.0;
};

/// The percentile bootstrap interval at `level` (e.g. 0.95) of the mean of `xs`: `resamples` means
/// of n values drawn with replacement from core::Rng(seed), their (1 - level) / 2 and (1 + level) / 2
/// quantiles. {0, 0} for no values.
Interval bootstrapMeanInterval(const std::vector<double>& xs, int resamples, std::uint64_t seed, double level = 0.95);

/// Resamples and seed of every paired figure in the outputs, so a rerun gives the same interval.
inline constexpr int kBootstrapResamples = 10000;
inline constexpr std::uint64_t kBootstrapSeed = 20240601;

/// A policy's completion times against a reference's over the same episodes.
struct Paired {
  int episodes = 0;
  std::vector<double> ratios;  ///< per episode: policy / reference
  double mean_ratio = 0.0;
  Interval ci95;               ///< percentile bootstrap interval of mean_ratio
  double iqm_ratio = 0.0;      ///< interquartile mean of the ratios
  double share_faster = 0.0;   ///< share of the episodes with a ratio below 1
};

/// The paired figures of `times` over `reference` (same length, episode by episode, every
/// reference time > 0); core::Error("paired", ...) otherwise.
Paired pairedRatios(const std::vector<double>& times, const std::vector<double>& reference,
                    int resamples = kBootstrapResamples, std::uint64_t seed = kBootstrapSeed);

/// The summary.json object: {"reference", "episodes", "mean_ratio", "ci95_low", "ci95_high",
/// "iqm_ratio", "share_faster", "faster_holds", "slower_holds"}. faster_holds: the whole
/// interval lies below 1 (the policy is faster in the paired sense), slower_holds above 1.
nlohmann::json pairedJson(const Paired& p, const std::string& reference);

}  // namespace shm::experiment
