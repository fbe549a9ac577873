#include "rl/buffer.hpp"

#include "core/error.hpp"
#include "rl/gae.hpp"

namespace shm::rl {

RolloutBuffer::RolloutBuffer(int capacity, int obs_size, int num_actions)
    : obs_(obs_size, capacity), masks_(num_actions, capacity), actions_(std::size_t(capacity)),
      teacher_(std::size_t(capacity), -1),
      log_probs_(capacity), values_(capacity), rewards_(capacity), end_values_(capacity),
      ends_(std::size_t(capacity)) {
  if (capacity < 1 || obs_size < 1 || num_actions < 1)
    throw core::Error("rl", "buffer: capacity, observation size and action count must be >= 1");
}

void RolloutBuffer::add(const Observation& obs, const ActionMask& mask, int action, float log_prob, float value,
                        float reward, bool episode_end, float end_value, int teacher_action) {
  if (full()) throw core::Error("rl", "buffer: add() on a full buffer of " + std::to_string(capacity()) + " steps");
  if (obs.size() != obs_.rows() || Eigen::Index(mask.size()) != masks_.rows())
    throw core::Error("rl", "buffer: observation of " + std::to_string(obs.size()) + " values / mask of " +
                                std::to_string(mask.size()) + " flags, expected " + std::to_string(obs_.rows()) +
                                " / " + std::to_string(masks_.rows()));
  if (action < 0 || action >= masks_.rows() || !mask[std::size_t(action)])
    throw core::Error("rl", "buffer: action " + std::to_string(action) + " is not valid under its mask");
  if (teacher_action != -1 &&
      (teacher_action < 0 || teacher_action >= masks_.rows() || !mask[std::size_t(teacher_action)]))
    throw core::Error("rl", "buffer: teacher action " + std::to_string(teacher_action) + " is not valid under its mask");
  const Eigen::Index i = size_;
  obs_.col(i) = obs;
  for (std::size_t a = 0; a < mask.size(); ++a) masks_(Eigen::Index(a), i) = mask[a];
  actions_[std::size_t(i)] = action;
  teacher_[std::size_t(i)] = teacher_action;
  log_probs_[i] = log_prob;
  values_[i] = value;
  rewards_[i] = reward;
  ends_[std::size_t(i)] = episode_end;
  end_values_[i] = episode_end ? end_value : 0.0f;
  ++size_;
  finished_ = false;
}

void RolloutBuffer::finish(float last_value, double gamma, double lambda) {
  if (size_ == 0) throw core::Error("rl", "buffer: finish() on an empty buffer");
  const std::vector<bool> ends(ends_.begin(), ends_.begin() + size_);
  GaeResult g = computeGae(rewards_.head(size_), values_.head(size_), ends, end_values_.head(size_), last_value, gamma,
                           lambda);
  advantages_ = std::move(g.advantages);
  returns_ = std::move(g.returns);
  finished_ = true;
}

}  // namespace shm::rl
