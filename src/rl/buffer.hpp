#pragma once
// The rollout buffer: one update's worth of transitions (PpoConfig.buffer, Table II's 3072), stored
// column-wise so a minibatch of observations is a matrix the networks take in one GEMM.

#include "rl/env.hpp"

#include <Eigen/Core>

#include <vector>

namespace shm::rl {

/// Action masks of a batch: numActions rows, one column per sample.
using MaskMatrix = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>;

class RolloutBuffer {
public:
  /// An empty buffer for `capacity` steps of `obs_size` observations and `num_actions` actions.
  RolloutBuffer(int capacity, int obs_size, int num_actions);

  /// Appends one transition taken in state `obs` under `mask`: the action, its log-probability and
  /// V(obs) at collection time, the reward, whether the episode ended with this step and, if so, the
  /// value to bootstrap from (0 when terminated, V(s_final) when truncated), and the teacher's action
  /// in that state (-1: none). Throws core::Error("rl") when full, on a size mismatch or on an action
  /// (the teacher's too) that the mask forbids.
  void add(const Observation& obs, const ActionMask& mask, int action, float log_prob, float value, float reward,
           bool episode_end, float end_value, int teacher_action = -1);
  /// Fills advantages() and returns() by GAE; `last_value` is V of the state after the last step.
  void finish(float last_value, double gamma, double lambda);
  /// Empties the buffer for the next rollout (storage is kept).
  void clear() { size_ = 0; finished_ = false; }

  int size() const { return size_; }
  int capacity() const { return int(obs_.cols()); }
  bool full() const { return size_ == capacity(); }
  /// True once finish() ran on the current contents.
  bool finished() const { return finished_; }

  const Eigen::MatrixXf& observations() const { return obs_; }  ///< obs_size x capacity
  const MaskMatrix& masks() const { return masks_; }             ///< num_actions x capacity
  const std::vector<int>& actions() const { return actions_; }
  const std::vector<int>& teacherActions() const { return teacher_; }  ///< -1 where no teacher acted
  const Eigen::VectorXf& logProbs() const { return log_probs_; }
  const Eigen::VectorXf& values() const { return values_; }
  const Eigen::VectorXf& rewards() const { return rewards_; }
  const std::vector<bool>& episodeEnds() const { return ends_; }
  const Eigen::VectorXf& advantages() const { return advantages_; }  ///< valid after finish()
  const Eigen::VectorXf& returns() const { return returns_; }        ///< valid after finish()

private:
  Eigen::MatrixXf obs_;
  MaskMatrix masks_;
  std::vector<int> actions_, teacher_;
  Eigen::VectorXf log_probs_, values_, rewards_, end_values_, advantages_, returns_;
  std::vector<bool> ends_;
  int size_ = 0;
  bool finished_ = false;
};

}  // namespace shm::rl
