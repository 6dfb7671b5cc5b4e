import numpy as np
import pytest
import torch
import torch.nn.functional as F  # noqa: N812

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.rl_algos.actions import scale_action, unscale_action
from ros_jackal_ext.rl_algos.nets import Actor, NetSizes, TwinCritic, features
from ros_jackal_ext.rl_algos.serialize import load_policy, save_policy

SIZES = NetSizes(obs_dim=7, stack_frame=3, action_dim=2, hidden=16, encoder_layers=2,
                 head_layers=2)


def plain_q(critic: TwinCritic, member: int, obs: torch.Tensor, act: torch.Tensor):
    """The reference: one ordinary MLP per member, layer by layer with F.linear (and
    F.layer_norm before each hidden ReLU when the critic has LayerNorms)."""
    h = features(obs, critic.sizes)
    layers = list(zip(critic.weights, critic.biases, strict=True))
    for i, (w, b) in enumerate(layers):
        if i == critic.n_encoder:
            h = torch.cat([h, act], dim=1)
        h = F.linear(h, w[member], b[member])
        if i < len(layers) - 1:
            if critic.sizes.layer_norm:
                h = F.layer_norm(h, (h.shape[1],), critic.norm_gains[i][member],
                                 critic.norm_biases[i][member])
            h = torch.relu(h)
    return h.squeeze(1)


def test_stacked_twin_critic_equals_two_plain_mlps_values_and_gradients():
    torch.manual_seed(0)
    critic = TwinCritic(SIZES)
    obs = torch.randn(9, 3, 7)
    act = torch.rand(9, 2) * 2 - 1
    fused = critic(obs, act)  # [2, 9]
    (fused * torch.tensor([[1.0], [2.0]])).sum().backward()
    fused_grads = [p.grad.clone() for p in critic.parameters()]
    critic.zero_grad()
    ref = torch.stack([plain_q(critic, m, obs, act) for m in range(2)])
    (ref * torch.tensor([[1.0], [2.0]])).sum().backward()
    torch.testing.assert_close(fused, ref, rtol=1e-5, atol=1e-6)
    for got, want in zip(fused_grads, [p.grad for p in critic.parameters()], strict=True):
        torch.testing.assert_close(got, want, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(critic(obs, act, members=1), fused[:1])


def test_members_have_independent_weights_and_default_linear_init_bounds():
    critic = TwinCritic(SIZES)
    w0 = critic.weights[0]
    assert not torch.equal(w0[0], w0[1])
    for w, b in zip(critic.weights, critic.biases, strict=True):
        bound = 1 / np.sqrt(w.shape[2])
        assert w.abs().max() <= bound
        assert b.abs().max() <= bound
    # own encoder per member: 21 -> 16 -> 16, then (16 + 2) -> 16 -> 16 -> 1
    assert [tuple(w.shape) for w in critic.weights] == [
        (2, 16, 21), (2, 16, 16), (2, 16, 18), (2, 16, 16), (2, 1, 16)]


def test_actor_architecture_and_range():
    actor = Actor(NetSizes())
    linears = [m for m in actor.modules() if isinstance(m, torch.nn.Linear)]
    assert [(m.in_features, m.out_features) for m in linears] == [
        (724, 512), (512, 512), (512, 512), (512, 512), (512, 2)]
    out = actor(torch.randn(5, 1, 724) * 100)
    assert out.shape == (5, 2)
    assert out.abs().max() <= 1.0


def test_bf16_autocast_stays_close_to_fp32():
    torch.manual_seed(1)
    critic = TwinCritic(NetSizes())
    obs, act = torch.rand(64, 1, 724), torch.rand(64, 2) * 2 - 1
    ref = critic(obs, act)
    with torch.autocast("cpu", dtype=torch.bfloat16):
        low = critic(obs, act)
        actions = Actor(NetSizes())(obs)
    assert low.dtype == torch.float32  # output layers run in fp32 inside autocast
    assert actions.dtype == torch.float32
    assert (low - ref).abs().max() < 0.05 * ref.abs().max() + 1e-2


@pytest.mark.parametrize("low_high", [([-1.0, -3.14], [2.0, 3.14]), ([0.0], [0.5])])
def test_scale_and_unscale_are_inverse_affine_maps(low_high):
    low, high = (np.array(v, dtype=np.float32) for v in low_high)
    np.testing.assert_allclose(scale_action(-np.ones_like(low), low, high), low)
    np.testing.assert_allclose(scale_action(np.ones_like(low), low, high), high)
    a = np.random.default_rng(0).uniform(-1, 1, size=(10, low.size)).astype(np.float32)
    np.testing.assert_allclose(unscale_action(scale_action(a, low, high), low, high), a,
                               atol=1e-6)


POOLED = NetSizes(obs_dim=10, stack_frame=2, action_dim=2, hidden=16, laser_beams=6,
                  laser_pool=3)


def test_laser_pool_takes_the_nearest_return_of_each_sector_and_keeps_the_rest():
    obs = torch.arange(40, dtype=torch.float32).reshape(2, 2, 10).flip(-1)  # [batch, frames, 10]
    got = features(obs, POOLED)
    assert got.shape == (2, POOLED.features_dim) == (2, 2 * (2 + 4))
    frame = obs[1, 0]
    want = torch.cat([frame[:3].min().reshape(1), frame[3:6].min().reshape(1), frame[6:]])
    torch.testing.assert_close(got[1, :6], want)
    assert torch.equal(features(obs, NetSizes(obs_dim=10, stack_frame=2)), obs.flatten(1))


def test_pooled_networks_read_raw_observations():
    actor, critic = Actor(POOLED), TwinCritic(POOLED)
    assert actor.encoder[0].in_features == 12
    assert critic.weights[0].shape[2] == 12
    obs, act = torch.rand(5, 2, 10), torch.rand(5, 2) * 2 - 1
    assert actor(obs).shape == (5, 2)
    assert critic(obs, act).shape == (2, 5)
    # beam 1 is its sector's nearest: moving beam 0 farther changes nothing, nearer does
    obs[:, :, 1] = -1.5
    far, near = obs.clone(), obs.clone()
    far[:, :, 0] = 2.0
    near[:, :, 0] = -2.0
    assert torch.equal(actor(far), actor(obs))
    assert not torch.equal(actor(near), actor(obs))


def test_pool_must_divide_the_beams():
    with pytest.raises(ConfigError, match="laser_pool"):
        NetSizes(obs_dim=724, laser_pool=7)


def test_layer_norm_twin_critic_equals_two_plain_layer_normed_mlps():
    torch.manual_seed(3)
    sizes = NetSizes(obs_dim=10, stack_frame=2, hidden=16, laser_beams=6, laser_pool=3,
                     layer_norm=True)
    critic = TwinCritic(sizes)
    with torch.no_grad():  # non-trivial gains and biases
        for g, b in zip(critic.norm_gains, critic.norm_biases, strict=True):
            g.uniform_(0.5, 1.5)
            b.uniform_(-0.2, 0.2)
    obs, act = torch.randn(7, 2, 10), torch.rand(7, 2) * 2 - 1
    fused = critic(obs, act)
    fused.sum().backward()
    grads = [p.grad.clone() for p in critic.parameters()]
    critic.zero_grad()
    ref = torch.stack([plain_q(critic, m, obs, act) for m in range(2)])
    ref.sum().backward()
    torch.testing.assert_close(fused, ref, rtol=1e-5, atol=1e-5)
    for got, want in zip(grads, [p.grad for p in critic.parameters()], strict=True):
        torch.testing.assert_close(got, want, rtol=1e-4, atol=1e-5)
    assert len(critic.norm_gains) == 4  # every hidden layer, not the output
    assert sum(isinstance(m, torch.nn.LayerNorm) for m in Actor(sizes).modules()) == 4


def test_policy_file_describes_its_architecture(tmp_path):
    sizes = NetSizes(hidden=32, laser_pool=8, layer_norm=True)
    torch.manual_seed(5)
    actor = Actor(sizes)
    path = tmp_path / "fast.safetensors"
    save_policy(path, actor, [-1.0, -3.14], [2.0, 3.14], 0.2)
    loaded = load_policy(path)  # no config beside the file
    assert loaded.sizes == sizes
    obs = np.random.default_rng(0).uniform(-1, 1, (4, 724)).astype(np.float32)
    np.testing.assert_array_equal(loaded.normalized(obs), actor.infer(obs))
