import json

import numpy as np
import pytest
import safetensors.torch
import torch

from ros_jackal_ext.config import from_dict
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.rl_algos import (
    TD3,
    Batch,
    ReplayBuffer,
    TD3Config,
    load_policy,
    save_policy,
    scale_action,
    soft_update,
)

TINY = {"obs_dim": 3, "stack_frame": 1, "action_dim": 2, "hidden": 8, "bf16": False}


def tiny(**changes) -> TD3:
    return TD3(from_dict(TD3Config, {**TINY, **changes}))


def batch(size: int = 2, **fields) -> Batch:
    base = {"observations": torch.zeros(size, 1, 3), "actions": torch.zeros(size, 2),
            "rewards": torch.zeros(size), "next_observations": torch.ones(size, 1, 3),
            "not_dones": torch.ones(size), "discounts": torch.full((size,), 0.99)}
    base.update({k: torch.as_tensor(v, dtype=torch.float32) for k, v in fields.items()})
    return Batch(**base)


class RecordingQ:
    """Stands in for the target critic: fixed (Q1', Q2') and a record of the target actions."""

    def __init__(self, q: list[list[float]]):
        self.q = torch.tensor(q)
        self.actions: list[torch.Tensor] = []

    def __call__(self, obs, actions):
        self.actions.append(actions.clone())
        return self.q


def zero_output(module) -> None:
    with torch.no_grad():
        if hasattr(module, "out"):
            module.out.weight.zero_()
            module.out.bias.zero_()
        else:
            module.weights[-1].zero_()
            module.biases[-1].zero_()


def test_defaults_are_the_thesis_config_and_validation_names_the_field():
    cfg = TD3Config()
    assert (cfg.actor_lr, cfg.critic_lr, cfg.batch_size, cfg.gamma, cfg.tau) == (
        1e-5, 2e-5, 128, 0.99, 0.005)
    assert (cfg.policy_noise, cfg.noise_clip, cfg.policy_freq, cfg.n_step) == (0.2, 0.5, 2, 4)
    assert (cfg.hidden, cfg.encoder_layers, cfg.head_layers, cfg.obs_dim) == (512, 2, 2, 724)
    assert cfg.buffer_size == 800_000
    assert cfg.exploration_noise(0.0) == 0.1
    assert cfg.exploration_noise(2.0) == pytest.approx(0.0999)
    with pytest.raises(ConfigError, match=r"td3.yaml: gamma: expected a float in \(0, 1\]"):
        from_dict(TD3Config, {"gamma": 1.5}, where="td3.yaml")


def test_td_target_uses_min_of_twin_targets_not_done_and_n_step_discount():
    td3 = tiny()
    zero_output(td3.critic)  # Q(s, a) = 0, so the critic loss is 2 * mean(y^2)
    td3.critic_target = RecordingQ([[1.0, 5.0], [3.0, 2.0]])  # min -> [1, 2]
    info = td3.update(batch(rewards=[0.5, 1.0], not_dones=[1.0, 0.0], discounts=[0.25, 0.125]))
    # y = [0.5 + 1 * 0.25 * 1, 1.0 + 0 * 0.125 * 2] = [0.75, 1.0]
    assert info["Target_Q_mean"] == pytest.approx(0.875)
    assert info["Critic_loss"] == pytest.approx(2 * (0.75**2 + 1.0) / 2)
    assert "Actor_loss" not in info  # first update: no delayed actor step


@pytest.mark.parametrize(("bias", "expected"), [(0.0, {-0.3, 0.3}),
                                                (0.9, {1.0, float(np.tanh(0.9)) - 0.3})])
def test_target_noise_is_clipped_then_the_action_is_clipped(bias, expected):
    td3 = tiny(policy_noise=1e4, noise_clip=0.3)
    zero_output(td3.actor_target)
    with torch.no_grad():
        td3.actor_target.out.bias.fill_(bias)
    td3.critic_target = RecordingQ([[0.0] * 64, [0.0] * 64])
    td3.update(batch(64))
    got = set(td3.critic_target.actions[0].double().numpy().ravel().round(5).tolist())
    assert got == {round(v, 5) for v in expected}


def test_target_noise_has_the_configured_spread():
    td3 = tiny(policy_noise=0.2, noise_clip=0.5)
    zero_output(td3.actor_target)
    td3.critic_target = RecordingQ([[0.0] * 4000, [0.0] * 4000])
    td3.update(batch(4000))
    noise = td3.critic_target.actions[0].numpy()
    assert noise.std() == pytest.approx(0.2 * 0.989, rel=0.05)  # N(0, .2) clipped at 2.5 sd
    assert abs(noise.mean()) < 0.02


def params(module) -> list[torch.Tensor]:
    return [p.detach().clone() for p in module.parameters()]


def test_actor_and_targets_move_only_every_policy_freq_updates_with_exact_polyak():
    td3 = tiny(policy_freq=3, tau=0.25)
    data = batch(8, rewards=torch.linspace(-1, 1, 8))
    for step in range(1, 7):
        actor, critic = params(td3.actor), params(td3.critic)
        targets = params(td3.actor_target) + params(td3.critic_target)
        info = td3.update(data)
        assert not all(torch.equal(a, b) for a, b in zip(critic, params(td3.critic), strict=True))
        after_targets = params(td3.actor_target) + params(td3.critic_target)
        if step % 3:
            assert "Actor_loss" not in info
            assert all(torch.equal(a, b) for a, b in zip(actor, params(td3.actor), strict=True))
            assert all(torch.equal(a, b) for a, b in zip(targets, after_targets, strict=True))
        else:
            assert "Actor_loss" in info
            assert not all(torch.equal(a, b) for a, b in zip(actor, params(td3.actor),
                                                              strict=True))
            sources = params(td3.actor) + params(td3.critic)
            for old, src, new in zip(targets, sources, after_targets, strict=True):
                torch.testing.assert_close(new, 0.25 * src + 0.75 * old, rtol=1e-6, atol=1e-7)


def test_soft_update_is_polyak_and_tau_one_copies():
    torch.manual_seed(0)
    src, tgt = torch.nn.Linear(4, 3), torch.nn.Linear(4, 3)
    before = params(tgt)
    soft_update(tgt, src, 0.1)
    for old, s, new in zip(before, params(src), params(tgt), strict=True):
        torch.testing.assert_close(new, 0.1 * s + 0.9 * old, rtol=1e-6, atol=1e-7)
    soft_update(tgt, src, 1.0)
    assert all(torch.equal(a, b) for a, b in zip(params(src), params(tgt), strict=True))


def test_exploration_noise_is_really_applied_and_clipped():
    td3 = tiny()
    zero_output(td3.actor)  # pi(s) = 0 everywhere
    obs = np.zeros((5000, 1, 3), dtype=np.float32)
    noisy = td3.act(obs, 0.1, np.random.default_rng(0))
    assert noisy.shape == (5000, 2)
    assert noisy.dtype == np.float32
    assert noisy.std() == pytest.approx(0.1, rel=0.05)
    np.testing.assert_array_equal(td3.act(obs[0], 0.0, np.random.default_rng(0)), [0.0, 0.0])
    wide = td3.act(obs, 10.0, np.random.default_rng(1))
    assert wide.min() == -1.0
    assert wide.max() == 1.0
    np.testing.assert_array_equal(noisy, td3.act(obs, 0.1, np.random.default_rng(0)))


def filled_buffer(seed: int = 0) -> ReplayBuffer:
    rng = np.random.default_rng(seed)
    buf = ReplayBuffer(500, (1, 3), 2, gamma=0.99, n_step=4)
    for _ in range(30):
        steps = int(rng.integers(1, 10))
        buf.add_episode(rng.normal(size=(steps + 1, 1, 3)), rng.uniform(-1, 1, (steps, 2)),
                        rng.normal(size=steps), terminated=bool(rng.integers(2)), truncated=True)
    return buf


def test_state_round_trip_through_safetensors_and_json_continues_identically():
    buf, rng = filled_buffer(), np.random.default_rng(0)
    td3 = tiny(seed=1)
    for _ in range(3):
        td3.update(buf.sample(16, rng))
    tensors, meta = td3.state_tensors()
    blob = safetensors.torch.save(tensors)
    restored = tiny(seed=2)
    restored.load_state_tensors(safetensors.torch.load(blob), json.loads(json.dumps(meta)))
    nxt = buf.sample(16, rng)
    assert td3.update(nxt) == restored.update(nxt)  # update 4: actor step too
    for name in ("actor", "critic", "actor_target", "critic_target"):
        a, b = getattr(td3, name), getattr(restored, name)
        assert all(torch.equal(x, y) for x, y in zip(params(a), params(b), strict=True)), name


def test_resuming_keeps_this_runs_learning_rates_and_init_leaves_the_global_rng_alone():
    tensors, meta = tiny(actor_lr=1e-3, critic_lr=1e-3).state_tensors()
    state = torch.random.get_rng_state()
    resumed = tiny(actor_lr=5e-4, critic_lr=2e-4)
    assert torch.equal(state, torch.random.get_rng_state())
    resumed.load_state_tensors(tensors, meta)
    assert resumed.actor_optimizer.param_groups[0]["lr"] == 5e-4
    assert resumed.critic_optimizer.param_groups[0]["lr"] == 2e-4


def test_act_shapes_single_and_batched():
    td3, rng = tiny(stack_frame=2), np.random.default_rng(0)
    assert td3.act(np.zeros((2, 3)), 0.1, rng).shape == (2,)
    assert td3.act(np.zeros((1, 2, 3)), 0.1, rng).shape == (1, 2)
    assert td3.act(np.zeros((5, 2, 3)), 0.1, rng).shape == (5, 2)


def test_loading_state_of_other_sizes_is_refused():
    tensors, meta = tiny().state_tensors()
    with pytest.raises(ConfigError, match="checkpoint metadata: config"):
        tiny(hidden=4).load_state_tensors(tensors, meta)


def test_actor_tensors_ship_weights_and_policy_file_round_trip(tmp_path):
    learner, actor_side = tiny(seed=1), tiny(seed=2)
    actor_side.load_actor_tensors(learner.actor_tensors())
    obs = np.random.default_rng(0).normal(size=(4, 1, 3)).astype(np.float32)
    rng = np.random.default_rng(0)
    np.testing.assert_array_equal(learner.act(obs, 0.0, rng), actor_side.act(obs, 0.0, rng))
    low, high = [-1.0, -3.14], [2.0, 3.14]
    path = tmp_path / "actor.safetensors"
    save_policy(path, learner.actor, low, high, 0.2)
    policy = load_policy(path)
    np.testing.assert_allclose(policy(obs[0]), scale_action(learner.act(obs[0], 0.0, rng),
                                                            np.array(low), np.array(high)))
    with pytest.raises(ConfigError, match="actor tensors: tensors: expected names"):
        tiny(hidden=4).load_actor_tensors({"bogus": torch.zeros(1)})


def _rewrite_meta(path, change):
    """Rewrite an actor file's JSON metadata with ``change(meta)`` (tensors kept)."""
    with safetensors.safe_open(str(path), framework="pt") as handle:
        meta = json.loads(handle.metadata()["ros_jackal_ext"])
        tensors = {k: handle.get_tensor(k) for k in handle.keys()}  # noqa: SIM118
    change(meta)
    safetensors.torch.save_file(tensors, str(path), metadata={"ros_jackal_ext": json.dumps(meta)})


def test_policy_file_carries_its_control_period(tmp_path):
    path = tmp_path / "actor.safetensors"
    save_policy(path, tiny(seed=1).actor, [-1.0, -3.14], [2.0, 3.14], 0.1)
    assert load_policy(path).time_step == 0.1
    _rewrite_meta(path, lambda meta: meta.pop("time_step"))  # a file from before the field
    assert load_policy(path).time_step == 0.2


@pytest.mark.parametrize("bad", [0.0, -0.1, "0.1", None, True, float("inf"), 1e-300, 1e9])
def test_load_policy_rejects_a_bad_control_period(tmp_path, bad):
    path = tmp_path / "actor.safetensors"
    save_policy(path, tiny(seed=1).actor, [-1.0, -3.14], [2.0, 3.14], 0.2)
    _rewrite_meta(path, lambda meta: meta.update(time_step=bad))
    with pytest.raises(ConfigError, match=r"actor.safetensors metadata: time_step: expected "
                                          r"seconds in \[0.001, 10\]"):
        load_policy(path)
    with pytest.raises(ConfigError, match=r"time_step: expected seconds in \[0.001, 10\]"):
        save_policy(path, tiny(seed=1).actor, [-1.0, -3.14], [2.0, 3.14], 0.0)


def test_load_policy_rejects_a_file_without_metadata(tmp_path):
    path = tmp_path / "plain.safetensors"
    safetensors.torch.save_file({"x": torch.zeros(1)}, str(path))
    with pytest.raises(ConfigError, match=r"plain.safetensors: metadata: expected JSON"):
        load_policy(path)


@pytest.mark.parametrize("bf16", [False, True])
def test_learns_a_one_step_bandit(bf16):
    """Reward -(a - 0.5)^2 on one-step episodes: the actor must move its action to 0.5."""
    rng = np.random.default_rng(0)
    td3 = TD3(from_dict(TD3Config, {"obs_dim": 2, "action_dim": 1, "hidden": 32, "bf16": bf16,
                                    "actor_lr": 1e-3, "critic_lr": 3e-3, "seed": 0}))
    buf = ReplayBuffer(4000, (1, 2), 1, gamma=0.99, n_step=4)
    for _ in range(1000):
        act = rng.uniform(-1, 1, size=(1, 1))
        buf.add_episode(rng.normal(size=(2, 1, 2)), act, -((act[:, 0] - 0.5) ** 2),
                        terminated=True, truncated=False)
    for _ in range(800):
        td3.update(buf.sample(64, rng), log=False)
    actions = td3.act(rng.normal(size=(100, 1, 2)), 0.0, rng)
    assert np.abs(actions - 0.5).mean() < 0.1


class PlainQ(torch.nn.Module):
    """One critic member as ordinary nn.Linear layers (copied from the stacked weights)."""

    def __init__(self, critic, member: int):
        super().__init__()
        self.n_encoder = critic.n_encoder
        self.layers = torch.nn.ModuleList()
        for w, b in zip(critic.weights, critic.biases, strict=True):
            layer = torch.nn.Linear(w.shape[2], w.shape[1])
            with torch.no_grad():
                layer.weight.copy_(w[member])
                layer.bias.copy_(b[member])
            self.layers.append(layer)

    def forward(self, obs, act):
        h = obs.flatten(1)
        for i, layer in enumerate(self.layers):
            if i == self.n_encoder:
                h = torch.cat([h, act], dim=1)
            h = layer(h)
            if i < len(self.layers) - 1:
                h = torch.relu(h)
        return h.squeeze(1)


def test_update_equals_a_plain_cleanrl_style_reference_in_fp32():
    """Stacked critic, Q1-only actor pass, autograd.grad and fused Adam change no maths."""
    import copy

    td3 = tiny(seed=3, actor_lr=1e-3, critic_lr=1e-3, tau=0.1)
    cfg = td3.config
    actor, actor_t = copy.deepcopy(td3.actor), copy.deepcopy(td3.actor_target)
    qs = [PlainQ(td3.critic, m) for m in range(2)]
    qs_t = [PlainQ(td3.critic_target, m) for m in range(2)]
    critic_params = [p for q in qs for p in q.parameters()]
    actor_opt = torch.optim.Adam(actor.parameters(), lr=1e-3, foreach=False)
    critic_opt = torch.optim.Adam(critic_params, lr=1e-3, foreach=False)
    gen = torch.Generator()
    gen.set_state(td3.generator.get_state())
    buf, rng = filled_buffer(4), np.random.default_rng(4)
    for step in range(1, 5):
        b = buf.sample(32, rng)
        td3.update(b, log=False)
        with torch.no_grad():
            noise = (torch.randn(b.actions.shape, generator=gen) * cfg.policy_noise).clamp(
                -cfg.noise_clip, cfg.noise_clip)
            a_next = (actor_t(b.next_observations) + noise).clamp(-1, 1)
            q_next = torch.min(qs_t[0](b.next_observations, a_next),
                               qs_t[1](b.next_observations, a_next))
            y = b.rewards + b.not_dones * b.discounts * q_next
        loss = sum(torch.nn.functional.mse_loss(q(b.observations, b.actions), y) for q in qs)
        critic_opt.zero_grad()
        loss.backward()
        critic_opt.step()
        if step % cfg.policy_freq == 0:
            actor_loss = -qs[0](b.observations, actor(b.observations)).mean()
            actor_opt.zero_grad()
            actor_loss.backward()
            actor_opt.step()
            for src, tgt in [(actor, actor_t), *zip(qs, qs_t, strict=True)]:
                for p, pt in zip(src.parameters(), tgt.parameters(), strict=True):
                    pt.data.copy_(cfg.tau * p.data + (1 - cfg.tau) * pt.data)
    for got, want in zip(params(td3.actor), params(actor), strict=True):
        torch.testing.assert_close(got, want, rtol=1e-5, atol=1e-6)
    for m in range(2):
        for i, layer in enumerate(qs[m].layers):
            torch.testing.assert_close(td3.critic.weights[i][m], layer.weight, rtol=1e-5,
                                       atol=1e-6)
            torch.testing.assert_close(td3.critic_target.biases[i][m], qs_t[m].layers[i].bias,
                                       rtol=1e-5, atol=1e-6)
