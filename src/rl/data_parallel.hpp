#pragma once
// Data-parallel PPO over an rl::Collective (DD-PPO / OpenAI baselines' MpiAdam): every rank starts
// from rank 0's parameters, the minibatch gradients are summed over the ranks and divided by their
// number, so every rank takes the same Adam step, and the ranks are checked to hold equal parameters
// every kSyncCheckEvery updates and at the end. The logged figures are over all ranks, and decisions
// taken on rank 0 (stop, checkpoint now) reach every rank. With no group, or a group of one rank,
// every call is what single-process training does, with no communication.

#include "rl/collective.hpp"
#include "rl/collector.hpp"
#include "rl/ppo.hpp"
#include "rl/training_log.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace shm::rl {

/// Updates between the checks that every rank holds rank 0's parameters.
inline constexpr std::int64_t kSyncCheckEvery = 10;

class DataParallel {
public:
  /// `group` may be null (this process alone); it must outlive this object.
  explicit DataParallel(const Collective* group) : group_(group && group->size() > 1 ? group : nullptr) {}

  int rank() const { return group_ ? group_->rank() : 0; }
  int size() const { return group_ ? group_->size() : 1; }
  bool root() const { return rank() == 0; }

  /// Gives `ppo` rank 0's parameters and installs the gradient all-reduce and the shared minibatch
  /// statistics (collective).
  void join(Ppo& ppo) const;
  /// Throws core::Error("train") when a rank holds other parameters than rank 0 after update
  /// `updates`: identical gradients and Adam steps keep the ranks equal bit for bit, so a difference
  /// is a bug that must stop the run rather than train N different models (collective).
  void checkInSync(const ActorCritic<float>& model, std::int64_t updates) const;
  /// Fills the log's episode means from every rank's recent episodes and averages the update's
  /// losses and diagnostics over the ranks (collective).
  void summarise(const Collector& col, const std::vector<std::string>& info_keys, UpdateLog& log) const;
  /// Rank 0's flags, the same on every rank (collective).
  template <std::size_t N>
  std::array<bool, N> rootFlags(std::array<bool, N> flags) const {
    if (!group_) return flags;
    std::array<float, N> f{};
    for (std::size_t i = 0; i < N; ++i) f[i] = flags[i] ? 1.0f : 0.0f;
    group_->broadcast(f);
    for (std::size_t i = 0; i < N; ++i) flags[i] = f[i] != 0.0f;
    return flags;
  }
  /// Every rank's collector state in rank order on rank 0, an empty vector elsewhere (collective).
  std::vector<std::string> gatherStates(const Collector& col) const;

private:
  const Collective* group_;
};

}  // namespace shm::rl
