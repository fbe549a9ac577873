#pragma once
// The main job's orchestration: a sweep's cells dealt round-robin over the ranks of an MPI run
// (one rank: all of them), each rank's results gathered on rank 0 in sweep order, and the outputs of
// --out written there through the crash-safe protocol of OutputDir: summary.json, episodes.csv,
// tables.md, plots/*.png, a crack map per cell and optionally a video. A failure on any rank stops
// every rank the same way (failure.hpp) once all have reached the gather, and leaves --out as it was.

#include "experiment/settings.hpp"
#include "dist/communicator.hpp"
#include "experiment/inspection_run.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace shm::experiment {

/// What a sweep runs.
struct SweepPlan {
  std::vector<Settings> settings;          ///< one per combination of the swept flags, validated
  std::vector<PolicyKind> policies;        ///< every setting is flown by every policy, in this order
  PolicyKind reference = PolicyKind::Lawnmower;  ///< the paired comparisons' reference (when it is among `policies`)
  std::string net;                         ///< SUMO net of every cell
  std::string model;                       ///< PPO policy file; empty = the shipped one
  int episodes = 1;                        ///< inspection episodes per cell
  double duration_s = 0.0;                 ///< > 0: traffic only, this many simulated s after warm-up
  std::string record;                      ///< .mp4 of the first cell's first episode; empty = none
  bool progress = true;                    ///< progress lines on stderr (rank 0 only)
  std::shared_ptr<const env::FixedDeck> features;  ///< every episode flies this deck's features and surface; null = drawn per episode
};

/// Folder of a sweep cell inside --out: "density-high_cars-2_cracks-5_false-0_canny_lawnmower".
std::string cellName(const CellSpec& cell);

/// Adds the paired figures (paired.hpp) to the inspection cells of one setting, flown by `policies`
/// in that order over the same episodes: `cells[k]` is {"summary", "times", "bounds"} of policies[k]
/// (per-episode completion times and lower bounds). Each summary gets "paired" against `reference`
/// when it was flown, "over_oracle" against the oracle when it was flown, and "over_bound": its times
/// over the episodes' lower bounds (when every bound is > 0).
void addPairedFigures(std::vector<nlohmann::json*>& cells, const std::vector<PolicyKind>& policies, PolicyKind reference);

/// Runs `plan` on the ranks of `comm` and writes its results into `out` on rank 0. Every rank calls it.
/// Throws on every rank if any rank failed (std::runtime_error, std::bad_alloc or std::logic_error with
/// the first failure's message, in rank order), or core::Error("--out", ...) / ("--record", ...) before
/// anything runs when those cannot be written.
void runSweep(const SweepPlan& plan, const dist::Communicator& comm, const std::filesystem::path& out);

}  // namespace shm::experiment
