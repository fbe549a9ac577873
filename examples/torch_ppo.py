#!/usr/bin/python3
"""A short PPO in PyTorch on shm_traffic.BridgeInspectionEnv, with Alg. 1's action mask.

The same algorithm and settings as the C++ trainer (Table II of the paper; the unnamed pieces as in
Stable-Baselines3 / CleanRL): 2 x 256 ReLU actor and critic, rollouts of 3072 steps, minibatches of
768, 20 epochs, Adam 1e-4 (eps 1e-5), gamma 0.99, GAE 0.95, clip 0.2, value coefficient 0.5,
gradient-norm clip 0.5, orthogonal init (head gains 0.01 and 1), advantages normalised per minibatch;
masked-out actions get logit -inf. Truncated episodes bootstrap from V(s_final).

  PYTHONPATH=build/python /usr/bin/python3 examples/torch_ppo.py --steps 6144 --density high

Prints one line per update (steps, steps/s, mean reward of the last 100 episodes) and a final JSON
line with the same figures; --out saves the networks as a PyTorch state dict.
"""
import argparse
import collections
import json
import time

import numpy as np
import torch
from torch import nn

import shm_traffic


def layer(n_in, n_out, gain):
    lin = nn.Linear(n_in, n_out)
    nn.init.orthogonal_(lin.weight, gain)
    nn.init.zeros_(lin.bias)
    return lin


def mlp(n_in, hidden, n_out, head_gain):
    layers, width = [], n_in
    for h in hidden:
        layers += [layer(width, h, np.sqrt(2)), nn.ReLU()]
        width = h
    return nn.Sequential(*layers, layer(width, n_out, head_gain))


class ActorCritic(nn.Module):
    def __init__(self, n_obs, n_act, hidden):
        super().__init__()
        self.actor = mlp(n_obs, hidden, n_act, 0.01)
        self.critic = mlp(n_obs, hidden, 1, 1.0)

    def dist(self, obs, mask):
        logits = self.actor(obs).masked_fill(mask == 0, float("-inf"))
        return torch.distributions.Categorical(logits=logits)

    def value(self, obs):
        return self.critic(obs).squeeze(-1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=6144)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--density", default="high")
    ap.add_argument("--cars", type=int, default=-1)
    ap.add_argument("--detector", default="canny")
    ap.add_argument("--traffic-mode", default="recorded", help="per-episode, recorded (shm_train's default), continuing")
    ap.add_argument("--buffer", type=int, default=3072)
    ap.add_argument("--minibatch", type=int, default=768)
    ap.add_argument("--epochs", type=int, default=20)
    ap.add_argument("--lr", type=float, default=1e-4)
    ap.add_argument("--out", help="save the trained networks here (torch state dict)")
    args = ap.parse_args()

    torch.manual_seed(args.seed)
    torch.set_num_threads(1)  # one core, as shm_train's figures assume
    shm_traffic.set_image_threads(1)
    env = shm_traffic.BridgeInspectionEnv(density=args.density, cars=args.cars, detector=args.detector,
                                          traffic_mode=args.traffic_mode, seed=args.seed)
    n_obs, n_act = env.observation_space.shape[0], env.action_space.n
    model = ActorCritic(n_obs, n_act, [256, 256])
    opt = torch.optim.Adam(model.parameters(), lr=args.lr, eps=1e-5)
    gamma, lam, clip, vcoef, max_norm = 0.99, 0.95, 0.2, 0.5, 0.5

    T = args.buffer
    obs_b = torch.zeros(T, n_obs)
    mask_b = torch.zeros(T, n_act, dtype=torch.int8)
    act_b = torch.zeros(T, dtype=torch.long)
    logp_b, rew_b, val_b = torch.zeros(T), torch.zeros(T), torch.zeros(T)
    done_b, boot_b = torch.zeros(T), torch.zeros(T)  # episode ended at t; V(s_final) of a truncation

    obs, info = env.reset(seed=args.seed)
    returns = collections.deque(maxlen=100)
    episode_reward, steps, t0 = 0.0, 0, time.perf_counter()
    updates = (args.steps + T - 1) // T
    for update in range(1, updates + 1):
        for t in range(T):
            o = torch.from_numpy(obs)  # the env's array, no copy
            m = torch.from_numpy(info["action_mask"])
            with torch.no_grad():
                d = model.dist(o, m)
                a = d.sample()
                obs_b[t], mask_b[t], act_b[t] = o, m, a
                logp_b[t], val_b[t] = d.log_prob(a), model.value(o)
            obs, r, term, trunc, info = env.step(int(a))
            rew_b[t], done_b[t], boot_b[t] = r, float(term or trunc), 0.0
            episode_reward += r
            if trunc and not term:
                with torch.no_grad():
                    boot_b[t] = model.value(torch.from_numpy(obs))
            if term or trunc:
                returns.append(episode_reward)
                episode_reward = 0.0
                obs, info = env.reset()
        steps += T
        with torch.no_grad():
            next_v = model.value(torch.from_numpy(obs))
        adv = torch.zeros(T)
        gae = 0.0
        for t in reversed(range(T)):
            nv = next_v if t == T - 1 else val_b[t + 1]
            nv = boot_b[t] if done_b[t] else nv
            delta = rew_b[t] + gamma * nv - val_b[t]
            gae = delta + gamma * lam * (1.0 - done_b[t]) * gae
            adv[t] = gae
        ret = adv + val_b
        for _ in range(args.epochs):
            for idx in torch.randperm(T).split(args.minibatch):
                d = model.dist(obs_b[idx], mask_b[idx])
                ratio = torch.exp(d.log_prob(act_b[idx]) - logp_b[idx])
                a_n = (adv[idx] - adv[idx].mean()) / (adv[idx].std() + 1e-8)
                pg = -torch.min(ratio * a_n, torch.clamp(ratio, 1 - clip, 1 + clip) * a_n).mean()
                vloss = 0.5 * ((model.value(obs_b[idx]) - ret[idx]) ** 2).mean()
                opt.zero_grad()
                (pg + vcoef * vloss).backward()
                nn.utils.clip_grad_norm_(model.parameters(), max_norm)
                opt.step()
        sps = steps / (time.perf_counter() - t0)
        mean = float(np.mean(returns)) if returns else float("nan")
        print(f"update {update}/{updates}  steps {steps}  {sps:.0f} steps/s  mean reward {mean:.1f} "
              f"over {len(returns)} episodes", flush=True)
    env.close()
    if args.out:
        torch.save(model.state_dict(), args.out)
    print(json.dumps({"steps": steps, "steps_per_second": round(sps, 1), "mean_reward": mean,
                      "episodes": len(returns)}))


if __name__ == "__main__":
    main()
