"""A small DQN in plain PyTorch trained through skyroute's vector environment, until its
greedy route earns the exact optimum's return (skyroute.optimum) on the scenario.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/dqn_torch.py

Double DQN (van Hasselt et al. 2016) with a target network and a uniform replay memory
(one-step targets by default, --n-step for more) at the scenario's gamma, on the deep
learners' observations (docs/python.md) and a one-hot of the cell; rewards shaped by
the distance to the destination (potential-based, so the optimum stays the optimum) and
divided by the reward table's largest magnitude. Every --eval-every batch steps the
greedy policy flies one episode in a single environment; the script stops, exit 0, when
that episode's return is the optimum's, and exits 1 if the step budget runs out first.
Everything is seeded (numpy, torch on one thread, the environments), so a seed gives the
same run. On the paper's map (2026-12-24, this machine): seeds 1-4 reach the optimum
after 52,800 / 118,400 / 49,600 / 118,400 environment steps, 12-33 s.
"""
import argparse
import os
import sys
import time

import numpy as np
import torch
from torch import nn

import skyroute

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class Replay:
    """The last `capacity` n-step transitions, drawn uniformly."""

    def __init__(self, capacity, size):
        self.obs = np.zeros((capacity, size), np.float32)
        self.next_obs = np.zeros((capacity, size), np.float32)
        self.action = np.zeros(capacity, np.int64)
        self.reward = np.zeros(capacity, np.float32)
        self.discount = np.zeros(capacity, np.float32)  # gamma^n, 0 after a termination
        self.capacity, self.count, self.at = capacity, 0, 0

    def add(self, obs, action, reward, discount, next_obs):
        i = self.at
        self.obs[i], self.action[i], self.reward[i] = obs, action, reward
        self.discount[i], self.next_obs[i] = discount, next_obs
        self.at = (self.at + 1) % self.capacity
        self.count = min(self.count + 1, self.capacity)

    def sample(self, rng, batch):
        i = rng.integers(0, self.count, size=batch)
        return (torch.from_numpy(self.obs[i]), torch.from_numpy(self.action[i]),
                torch.from_numpy(self.reward[i]), torch.from_numpy(self.discount[i]),
                torch.from_numpy(self.next_obs[i]))


# Where the destination offset (dx, dy, over the map's longer side) sits in an
# observation (docs/python.md): after x, y, layer and the 16 entries of the position code.
OFFSET = slice(19, 21)


def potential(obs, side):
    """Minus the cells to the destination (Manhattan), so that the shaping reward
    potential(s') - potential(s) (Ng et al. 1999, gamma 1) leaves the optimum as it is:
    every route to the destination earns the same total shaping."""
    return -np.abs(obs[..., OFFSET]).sum(-1) * side


class Features:
    """The observation and a one-hot of its cell (recovered from the observation's x and
    y, 2 (i + 0.5) / n - 1): the position code alone leaves neighbouring cells too alike
    for the last tenths of the return, which hang on which cells are reliable."""

    def __init__(self, grid_shape):
        self.cols, self.rows = grid_shape

    def size(self, inputs):
        return inputs + self.cols * self.rows

    def __call__(self, obs):
        obs = np.atleast_2d(obs)
        one_hot = np.zeros((len(obs), self.cols * self.rows), np.float32)
        one_hot[np.arange(len(obs)), skyroute.state_of(obs, (self.cols, self.rows))] = 1.0
        return np.concatenate([obs, one_hot], axis=1)


def network(inputs, actions, hidden):
    return nn.Sequential(nn.Linear(inputs, hidden), nn.ReLU(), nn.Linear(hidden, hidden),
                         nn.ReLU(), nn.Linear(hidden, actions))


def greedy_return(q, features, env, max_steps):
    obs, _ = env.reset()
    total = 0.0
    for _ in range(max_steps):
        with torch.no_grad():
            action = int(q(torch.from_numpy(features(obs))).argmax())
        obs, reward, terminated, truncated, _ = env.step(action)
        total += reward
        if terminated or truncated:
            return total, terminated
    return total, False


class NStep:
    """Per environment, the last n steps, folded into n-step transitions."""

    def __init__(self, envs, n, gamma):
        self.pending = [[] for _ in range(envs)]
        self.n, self.gamma = n, gamma

    def push(self, replay, env, obs, action, reward, next_obs, terminated, truncated):
        steps = self.pending[env]
        steps.append((obs, action, reward))
        ended = terminated or truncated
        while steps and (len(steps) == self.n or ended):
            ret = sum(r * self.gamma ** k for k, (_, _, r) in enumerate(steps))
            discount = 0.0 if terminated else self.gamma ** len(steps)
            replay.add(steps[0][0], steps[0][1], ret, discount, next_obs)
            steps.pop(0)
            if not ended:
                break


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=os.path.join(SOURCE, "scenarios", "paper.yaml"))
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--envs", type=int, default=16)
    parser.add_argument("--batch-steps", type=int, default=70000, help="the step budget")
    parser.add_argument("--eval-every", type=int, default=100)
    parser.add_argument("--hidden", type=int, default=128)
    parser.add_argument("--n-step", type=int, default=1)
    parser.add_argument("--learning-rate", type=float, default=5e-4)
    parser.add_argument("--updates", type=int, default=1,
                        help="gradient steps per batch step")
    args = parser.parse_args()

    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    rng = np.random.default_rng(args.seed)
    envs = skyroute.make_vector(args.scenario, num_envs=args.envs, seed=args.seed,
                                render_mode=None)
    check = skyroute.make(args.scenario, seed=args.seed, render_mode=None)
    best = skyroute.optimum(args.scenario)
    gamma, scale = 1.0, 10.0  # the paper's gamma; its largest reward
    inputs, actions = envs.single_observation_space.shape[0], envs.single_action_space.n
    side = max(envs.grid_shape)
    features = Features(envs.grid_shape)
    q = network(features.size(inputs), actions, args.hidden)
    target = network(features.size(inputs), actions, args.hidden)
    target.load_state_dict(q.state_dict())
    optimiser = torch.optim.Adam(q.parameters(), lr=args.learning_rate)
    replay = Replay(200000, features.size(inputs))
    nstep = NStep(args.envs, args.n_step, gamma)
    print(f"optimum: return {best['return']:.2f} in {best['steps']} steps", flush=True)

    obs, _ = envs.reset(seed=args.seed)
    obs_features = features(obs)
    autoreset = np.zeros(args.envs, dtype=bool)
    start = time.time()
    for step in range(1, args.batch_steps + 1):
        epsilon = max(0.1, 1.0 - step / (0.4 * args.batch_steps))
        with torch.no_grad():
            greedy = q(torch.from_numpy(obs_features)).argmax(1).numpy()
        explore = rng.random(args.envs) < epsilon
        action = np.where(explore, rng.integers(0, actions, size=args.envs), greedy)
        next_obs, reward, terminated, truncated, _ = envs.step(action)
        next_features = features(next_obs)
        shaped = reward + potential(next_obs, side) - potential(obs, side)
        shaped[terminated] = reward[terminated] - potential(obs, side)[terminated]
        for e in range(args.envs):
            if not autoreset[e]:  # the step after an end only resets (next-step autoreset)
                nstep.push(replay, e, obs_features[e], action[e], shaped[e] / scale,
                           next_features[e], terminated[e], truncated[e])
        autoreset = terminated | truncated
        obs, obs_features = next_obs, next_features
        for _ in range(args.updates if replay.count >= 5000 else 0):
            o, a, r, d, o2 = replay.sample(rng, 256)
            with torch.no_grad():
                next_a = q(o2).argmax(1, keepdim=True)
                y = r + d * target(o2).gather(1, next_a).squeeze(1)
            loss = nn.functional.smooth_l1_loss(q(o).gather(1, a.unsqueeze(1)).squeeze(1), y)
            for group in optimiser.param_groups:  # down to a fifth, for the last tenths
                group["lr"] = args.learning_rate * max(0.2, 1.0 - step / args.batch_steps)
            optimiser.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(q.parameters(), 10.0)
            optimiser.step()
        if step % 250 == 0:
            target.load_state_dict(q.state_dict())
        if step % args.eval_every == 0:
            ret, reached = greedy_return(q, features, check, 4 * best["steps"])  # no longer route is best
            if step % (10 * args.eval_every) == 0 or ret == best["return"]:
                print(f"\rstep {step * args.envs:>8} epsilon {epsilon:.2f} greedy return "
                      f"{ret:8.2f} (optimum {best['return']:.2f}) {time.time() - start:5.0f} s",
                      end="", flush=True)
            if reached and ret == best["return"]:
                print(f"\nreached the optimum's return after {step * args.envs} "
                      f"environment steps, {time.time() - start:.0f} s")
                return 0
    print("\nthe step budget ran out before the optimum's return")
    return 1


if __name__ == "__main__":
    sys.exit(main())
