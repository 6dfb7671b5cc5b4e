"""PPO on the native vector env, CleanRL style: one file, the maths line by line, torch on CPU.

An easy task (world_0, goals 1-2 m away, 60-step episodes) that a random policy reaches now and
then and PPO learns within a few CPU minutes:

    .venv/bin/python examples/ppo_vector.py --total-steps 60000

Gymnasium 1.x vector envs autoreset on the NEXT step: the step after an episode ended ignores
its action and returns the new episode's first observation with reward 0. Those steps are
masked out of the loss, and the advantage does not run across an episode's end. The last line
printed is ``final success rate: <share of the last 100 episodes that reached the goal>``.
"""

from __future__ import annotations

import argparse
import time
from collections import deque
from typing import Any

import gymnasium as gym
import numpy as np
import torch
from torch import nn
from torch.distributions.normal import Normal

import ros_jackal_ext  # noqa: F401  (registers the envs)

ENV_ID = "ros_jackal_ext/MotionControlContinuousLaser-v0"
EASY: dict[str, Any] = {"world_name": "world_0", "task_min_distance": 1.0,
                        "task_max_distance": 2.0,
                        "max_step": 60}


def parse_args() -> argparse.Namespace:
    """CleanRL's PPO flags, with a robot-step budget."""
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--total-steps", type=int, default=60_000, help="robot-steps to train for")
    p.add_argument("--num-envs", type=int, default=16)
    p.add_argument("--num-steps", type=int, default=64, help="steps per robot per rollout")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--learning-rate", type=float, default=3e-4)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--gae-lambda", type=float, default=0.95)
    p.add_argument("--num-minibatches", type=int, default=4)
    p.add_argument("--update-epochs", type=int, default=4)
    p.add_argument("--clip-coef", type=float, default=0.2)
    p.add_argument("--ent-coef", type=float, default=0.0)
    p.add_argument("--vf-coef", type=float, default=0.5)
    p.add_argument("--max-grad-norm", type=float, default=0.5)
    return p.parse_args()


def layer_init(layer: nn.Linear, std: float = float(np.sqrt(2)), bias: float = 0.0) -> nn.Linear:
    """Orthogonal weights, constant bias: PPO's usual initialisation."""
    torch.nn.init.orthogonal_(layer.weight, std)
    torch.nn.init.constant_(layer.bias, bias)
    return layer


class Agent(nn.Module):
    """Separate actor and critic MLPs; a state-independent log-std, in [-1, 1] action units."""

    def __init__(self, obs_dim: int, act_dim: int) -> None:
        super().__init__()
        self.critic = nn.Sequential(
            layer_init(nn.Linear(obs_dim, 64)), nn.Tanh(),
            layer_init(nn.Linear(64, 64)), nn.Tanh(),
            layer_init(nn.Linear(64, 1), std=1.0))
        self.actor_mean = nn.Sequential(
            layer_init(nn.Linear(obs_dim, 64)), nn.Tanh(),
            layer_init(nn.Linear(64, 64)), nn.Tanh(),
            layer_init(nn.Linear(64, act_dim), std=0.01))
        self.actor_logstd = nn.Parameter(torch.zeros(1, act_dim))

    def get_value(self, x: torch.Tensor) -> torch.Tensor:
        """V(x)."""
        value: torch.Tensor = self.critic(x)
        return value

    def get_action_and_value(self, x: torch.Tensor, action: torch.Tensor | None = None
                             ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        """(action, log-prob, entropy, value); the action is sampled unless given."""
        action_mean = self.actor_mean(x)
        action_std = torch.exp(self.actor_logstd.expand_as(action_mean))
        probs = Normal(action_mean, action_std)
        # torch.distributions leaves these unannotated
        if action is None:
            action = probs.sample()  # type: ignore[no-untyped-call]
        logprob = probs.log_prob(action).sum(1)  # type: ignore[no-untyped-call]
        entropy = probs.entropy().sum(1)  # type: ignore[no-untyped-call]
        return action, logprob, entropy, self.critic(x)


def main() -> None:
    """Train for --total-steps robot-steps, printing the success rate per iteration."""
    args = parse_args()
    batch_size = args.num_envs * args.num_steps
    minibatch_size = batch_size // args.num_minibatches
    num_iterations = max(1, args.total_steps // batch_size)
    rng = np.random.default_rng(args.seed)
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)  # the env's kernels use the cores

    envs = gym.make_vec(ENV_ID, num_envs=args.num_envs, vectorization_mode="vector_entry_point",
                        **EASY)
    space = envs.single_action_space
    assert isinstance(space, gym.spaces.Box)
    centre, half = (space.high + space.low) / 2.0, (space.high - space.low) / 2.0
    obs_dim = int(np.prod(envs.single_observation_space.shape or (1,)))
    act_dim = int(np.prod(space.shape))
    agent = Agent(obs_dim, act_dim)
    optimizer = torch.optim.Adam(agent.parameters(), lr=args.learning_rate, eps=1e-5)

    obs = torch.zeros((args.num_steps, args.num_envs, obs_dim))
    actions = torch.zeros((args.num_steps, args.num_envs, act_dim))
    logprobs = torch.zeros((args.num_steps, args.num_envs))
    rewards = torch.zeros((args.num_steps, args.num_envs))
    terminations = torch.zeros((args.num_steps, args.num_envs))
    ends = torch.zeros((args.num_steps, args.num_envs))
    valid = torch.zeros((args.num_steps, args.num_envs))
    values = torch.zeros((args.num_steps, args.num_envs))

    next_obs_np, _ = envs.reset(seed=args.seed)
    next_obs = torch.tensor(next_obs_np)
    autoreset = np.zeros(args.num_envs, dtype=bool)  # this step only resets those robots
    outcomes: deque[float] = deque(maxlen=100)
    global_step, start = 0, time.time()

    for iteration in range(1, num_iterations + 1):
        frac = 1.0 - (iteration - 1.0) / num_iterations  # learning-rate annealing
        optimizer.param_groups[0]["lr"] = frac * args.learning_rate

        for step in range(args.num_steps):
            global_step += args.num_envs
            obs[step] = next_obs
            valid[step] = torch.tensor(~autoreset, dtype=torch.float32)
            with torch.no_grad():
                action, logprob, _, value = agent.get_action_and_value(next_obs)
                values[step] = value.flatten()
            actions[step] = action
            logprobs[step] = logprob
            env_action = centre + half * np.clip(action.numpy(), -1.0, 1.0)
            next_obs_np, reward, terminated, truncated, infos = envs.step(env_action)
            rewards[step] = torch.tensor(reward, dtype=torch.float32)
            terminations[step] = torch.tensor(terminated, dtype=torch.float32)
            ends[step] = torch.tensor(terminated | truncated, dtype=torch.float32)
            next_obs = torch.tensor(next_obs_np)
            for i in np.flatnonzero(terminated | truncated):
                outcomes.append(float(infos["success"][i]))
            autoreset = terminated | truncated

        # Generalized advantage estimation; the obs after a last step is its final obs
        # (NEXT_STEP), so truncations bootstrap from it and terminations from zero.
        with torch.no_grad():
            next_value = agent.get_value(next_obs).reshape(1, -1)
            advantages = torch.zeros_like(rewards)
            lastgaelam = torch.zeros(args.num_envs)
            for t in reversed(range(args.num_steps)):
                nextvalues = next_value if t == args.num_steps - 1 else values[t + 1]
                delta = rewards[t] + args.gamma * nextvalues * (1.0 - terminations[t]) - values[t]
                lastgaelam = delta + args.gamma * args.gae_lambda * (1.0 - ends[t]) * lastgaelam
                advantages[t] = lastgaelam
            returns = advantages + values

        keep = valid.reshape(-1) > 0.5  # drop the autoreset steps (their action did nothing)
        b_obs = obs.reshape((-1, obs_dim))[keep]
        b_logprobs = logprobs.reshape(-1)[keep]
        b_actions = actions.reshape((-1, act_dim))[keep]
        b_advantages = advantages.reshape(-1)[keep]
        b_returns = returns.reshape(-1)[keep]
        b_values = values.reshape(-1)[keep]

        n = len(b_obs)
        minibatch = max(1, min(minibatch_size, n))
        b_inds = np.arange(n)
        for _epoch in range(args.update_epochs):
            rng.shuffle(b_inds)
            for begin in range(0, n, minibatch):
                mb_inds = b_inds[begin:begin + minibatch]
                _, newlogprob, entropy, newvalue = agent.get_action_and_value(
                    b_obs[mb_inds], b_actions[mb_inds])
                logratio = newlogprob - b_logprobs[mb_inds]
                ratio = logratio.exp()

                mb_advantages = b_advantages[mb_inds]
                mb_advantages = (mb_advantages - mb_advantages.mean()) / (
                    mb_advantages.std() + 1e-8)

                # Policy loss
                pg_loss1 = -mb_advantages * ratio
                pg_loss2 = -mb_advantages * torch.clamp(ratio, 1 - args.clip_coef,
                                                        1 + args.clip_coef)
                pg_loss = torch.max(pg_loss1, pg_loss2).mean()

                # Value loss (unclipped)
                v_loss = 0.5 * ((newvalue.view(-1) - b_returns[mb_inds]) ** 2).mean()

                entropy_loss = entropy.mean()
                loss = pg_loss - args.ent_coef * entropy_loss + v_loss * args.vf_coef

                optimizer.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), args.max_grad_norm)
                optimizer.step()

        explained = 1.0 - float(torch.var(b_returns - b_values) / (torch.var(b_returns) + 1e-8))
        rate = float(np.mean(outcomes)) if outcomes else 0.0
        print(f"iteration {iteration}/{num_iterations} step {global_step} "
              f"success {rate:.2f} ({len(outcomes)} episodes) explained variance "
              f"{explained:.2f} {global_step / (time.time() - start):.0f} steps/s", flush=True)

    envs.close()
    print(f"final success rate: {float(np.mean(outcomes)) if outcomes else 0.0:.3f}")


if __name__ == "__main__":
    main()
