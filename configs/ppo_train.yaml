# PPO training settings of the reward-convergence runs of scripts/make_results.sh and of the plain-PPO
# policy shipped before the current one (configs/ppo_kickstart.yaml adds learning from the rule).
# Only the keys that differ from configs/default.yaml (the paper's Table II) are here, each with the
# reason.

env:
  reward:
    # With Canny reporting ~9 detections per cell at +10 each, returns are in the thousands and the
    # value loss in the tens of thousands. The global gradient-norm clip (0.5) is shared by actor and
    # critic, so the critic's huge gradient scaled the actor's below Adam's eps: a run at full scale
    # kept its initial policy (approx_kl ~1e-4, clip fraction 0 over 28 updates). At 0.01 the value
    # loss is ~1 and the actor moves (approx_kl ~5e-3, clip fraction ~5 %); SB3 users get the same
    # from VecNormalize's reward scaling. Every Sec. IV-C term is scaled alike, so the optimal
    # policy is the same, and the learning curve's mean_episode_reward stays in Sec. IV-C units.
    scale: 0.01
  # Training only: truncation is bootstrapped, not terminal, and the observation holds no step
  # counter, so the policy solves the same MDP; more, shorter episodes early on, and greedy
  # evaluations that loop cost at most 2000 steps each.
  max_steps: 2000

ppo:
  epochs: 10                   # instead of 20: with so few rollouts, half the passes halve the update
                               # time while approx_kl and the clip fraction show each update still moving
  learning_rate: 3.0e-4        # CleanRL / SB3 default instead of 1e-4, which barely leaves the initial
  anneal_lr: true              # policy in ~100 updates; annealing to 0 keeps the late updates small
  entropy_coef: 0.01           # instead of 0: keeps the policy exploring the grid in so short a run
