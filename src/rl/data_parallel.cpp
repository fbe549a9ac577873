#include "rl/data_parallel.hpp"

#include "core/error.hpp"

#include <cmath>
#include <cstring>
#include <span>

namespace shm::rl {
namespace {

std::span<float> span(nn::Vec<float>& v) { return {v.data(), std::size_t(v.size())}; }

// The recent-episode means over every rank's episodes: sums and counts are reduced, then divided.
void groupMeans(const Collective& group, const Collector& col, const std::vector<std::string>& keys, UpdateLog& log) {
  std::vector<double> s(3 + 2 * keys.size(), 0.0);
  for (const EpisodeRecord& e : col.recent()) {
    s[0] += 1;
    s[1] += e.reward;
    s[2] += e.length;
    for (std::size_t k = 0; k < keys.size(); ++k)
      if (const auto it = e.info.find(keys[k]); it != e.info.end()) {
        s[3 + 2 * k] += it->second;
        s[4 + 2 * k] += 1;
      }
  }
  group.allreduceSum(s);
  const auto mean = [](double sum, double n) { return n > 0 ? sum / n : std::nan(""); };
  log.mean_reward = mean(s[1], s[0]);
  log.mean_length = mean(s[2], s[0]);
  for (std::size_t k = 0; k < keys.size(); ++k) log.info[keys[k]] = mean(s[3 + 2 * k], s[4 + 2 * k]);
}

// The update's losses and diagnostics averaged over the ranks (grad_norm is already common to all).
void groupStats(const Collective& group, UpdateStats& st) {
  std::array<double, 7> v{st.policy_loss, st.value_loss, st.entropy_loss, st.approx_kl, st.clip_fraction,
                          st.explained_variance, st.kickstart_loss};
  group.allreduceSum(v);
  for (double& x : v) x /= group.size();
  st.policy_loss = v[0];
  st.value_loss = v[1];
  st.entropy_loss = v[2];
  st.approx_kl = v[3];
  st.clip_fraction = v[4];
  st.explained_variance = v[5];
  st.kickstart_loss = v[6];
}

}  // namespace

void DataParallel::join(Ppo& ppo) const {
  if (!group_) return;
  nn::Vec<float> p = ppo.model().flatParams();
  group_->broadcast(span(p));
  ppo.model().setFlatParams(p);
  ppo.setCollective(group_);
  ppo.setGradientHook([group = group_](Eigen::VectorXf& g) {
    group->allreduceSum(std::span<float>(g.data(), std::size_t(g.size())));
    g /= float(group->size());
  });
}

void DataParallel::checkInSync(const ActorCritic<float>& model, std::int64_t updates) const {
  if (!group_) return;
  const nn::Vec<float> mine = model.flatParams();
  nn::Vec<float> root = mine;
  group_->broadcast(span(root));
  std::array<double, 1> differ{std::memcmp(mine.data(), root.data(), sizeof(float) * std::size_t(mine.size())) ? 1.0 : 0.0};
  group_->allreduceSum(differ);
  if (differ[0] > 0)
    throw core::Error("train", "ranks diverged: " + std::to_string(int(differ[0])) + " of " +
                                   std::to_string(group_->size()) + " ranks hold other parameters than rank 0 after update " +
                                   std::to_string(updates));
}

void DataParallel::summarise(const Collector& col, const std::vector<std::string>& info_keys, UpdateLog& log) const {
  if (group_) {
    groupStats(*group_, log.stats);
    groupMeans(*group_, col, info_keys, log);
    return;
  }
  log.mean_reward = col.meanReward();
  log.mean_length = col.meanLength();
  for (const std::string& k : info_keys) log.info[k] = col.meanInfo(k);
}

std::vector<std::string> DataParallel::gatherStates(const Collector& col) const {
  return group_ ? group_->gather(col.saveState()) : std::vector<std::string>{col.saveState()};
}

}  // namespace shm::rl
