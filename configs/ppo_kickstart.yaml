# PPO that learns from the queue-aware rule first (kickstarting, Schmitt et al. 2018): behaviour
# cloning on the rule's own surveys, then PPO with a cross-entropy to the rule's action whose weight
# falls to 0 (ppo.teacher .. ppo.kickstart_steps, docs/configuration.md; rl/trainer.hpp). The other
# keys are those of configs/ppo_train.yaml, the shipped policy's training settings, for the reasons
# given there. The shipped policy's training settings (scripts/train_ppo.sh; docs/evaluation.md,
# "Learning from the rule").

env:
  reward:
    scale: 0.01                # configs/ppo_train.yaml: keeps the value loss near 1 so the actor moves
  max_steps: 2000              # configs/ppo_train.yaml: training only, truncation is bootstrapped

ppo:
  epochs: 10                   # configs/ppo_train.yaml
  learning_rate: 3.0e-4        # configs/ppo_train.yaml
  anneal_lr: true
  entropy_coef: 0.01
  # The rule is the observation's own way to work (env/observation.hpp): its action follows from the
  # way-to-work flags and the move mask, so a network can match it, and it flew jam in 0.67x the
  # lawnmower's time where plain PPO from a random start flew 0.94x after 800,000 steps
  # (docs/evaluation.md, test seeds). Cloning its surveys starts PPO at the rule; the cross-entropy
  # keeps PPO near it while the critic and the advantages settle, and falls to 0 so PPO may then
  # leave the rule where that pays.
  teacher: queue-aware
  bc_steps: 12288              # 4 rollouts of the rule's surveys
  bc_epochs: 40                # 640 Adam steps: 10 epochs of 2 rollouts left 7 % of the rule's actions
                               # unmatched (cross-entropy 0.28 on a 9-variant, two-bridge mix)
  kickstart_coef: 1.0          # the teacher term about as large as the clipped surrogate at the start
  kickstart_steps: 12288       # falls to 0 at 12,288 PPO steps; scripts/train_ppo.sh's one update of
                               # 3,072 steps has weight 1
