"""The optimised TD3 update computes what the update computed before it was optimised.

Golden file: test/data/td3_update_golden.safetensors, recorded by td3_golden.py from the
unoptimised update (thesis config, batch 128, seed 14, four updates) on an Intel Xeon with AMX. The
check has to hold on any x86 CPU, and another CPU takes other GEMM kernels, so it compares what
survives a change of kernel:

- Adam's first steps move each weight by about lr * sign(gradient), so a reordered sum can flip
  the sign of a near-zero gradient. The comparison is therefore on the norm of each parameter's
  change (1e-3 relative in fp32), plus the median entry (1e-4 relative), which a flip of a few
  entries cannot move but a changed learning rate or loss moves for every entry.
- A target network moves by tau * (online - target), a few ulps of the weight itself, so fp32
  rounding of the weight alone is a percent of that change. The norm check allows that rounding
  (4 ulps of the weight's norm) on top of the relative tolerance.
- Under bf16 autocast the 8-bit mantissa rounds differently when the kernel changes (AMX on the
  recording Xeon, AVX512-BF16 on an AMD EPYC moves a bias's change by up to 8 %), so the norm gets
  15 %, while the median entry still has to agree to 1 %.
- The logged losses and Q means agree to 1e-5 relative in fp32 and 1e-2 in bf16. The actor
  loss is -Q(s, pi(s)), a mean of values the size of the Q means, which can come out near 0
  (7e-4 against Q means of 0.13 in the fourth bf16 update): its error scales with the Q values,
  not with itself, so it is measured against the Q means (an AVX2-only EPYC's bf16 kernels put
  it 2 % off itself, 1e-4 of the Q means).
"""

from dataclasses import dataclass

import pytest
import safetensors.torch
import torch
from td3_golden import GOLDEN, INFO_KEYS, parameters, run_updates, subset

from ros_jackal_ext.rl_algos import TD3, TD3Config


@dataclass(frozen=True)
class Tolerance:
    norm: float
    """Relative error allowed in the norm of a parameter's change (over the golden subset)."""
    median: float
    """Relative error allowed in the median entry of that change."""
    info: float
    """Relative error allowed in each logged loss and Q mean."""


TOLERANCE = {"fp32": Tolerance(norm=1e-3, median=1e-4, info=1e-5),
             "bf16": Tolerance(norm=0.15, median=1e-2, info=1e-2)}
ROUNDING_ULPS = 4


def initial_parameters(bf16: bool) -> dict[str, torch.Tensor]:
    """The seeded parameters the updates start from (the init does not depend on the CPU)."""
    return parameters(TD3(TD3Config(bf16=bf16, seed=14, device="cpu")))


def change_error(got: torch.Tensor, want: torch.Tensor, weight: torch.Tensor,
                 tol: Tolerance) -> str | None:
    """Why ``got`` is not ``want`` (changes of one parameter, golden subset), or None."""
    got, want = got.double(), want.double()
    rounding = ROUNDING_ULPS * torch.finfo(torch.float32).eps * weight.double().norm().item()
    if (got - want).norm().item() > tol.norm * want.norm().item() + rounding:
        return f"norm of the change off by {(got - want).norm().item():.3g}"
    moved = want.abs() > 1e-12
    relative = ((got - want).abs() / want.abs())[moved]
    if relative.numel() and relative.median().item() > tol.median:
        return f"median entry off by {relative.median().item():.3g} relative"
    return None


@pytest.fixture(scope="module")
def golden() -> dict[str, torch.Tensor]:
    return safetensors.torch.load_file(str(GOLDEN))


@pytest.mark.parametrize("tag", ["fp32", "bf16"])
def test_update_matches_the_golden_tensors(golden, tag):
    tol = TOLERANCE[tag]
    deltas, infos = run_updates(bf16=(tag == "bf16"))
    weights = initial_parameters(bf16=(tag == "bf16"))
    names = {k.split("/", 2)[2] for k in golden if k.startswith(f"{tag}/delta/")}
    assert names == set(deltas), "parameter names changed"
    for name in sorted(names):
        keep = subset(name, deltas[name].numel())
        error = change_error(deltas[name][keep], golden[f"{tag}/delta/{name}"],
                             weights[name][keep], tol)
        assert error is None, f"{name}: {error}"
        want_norm = golden[f"{tag}/norm/{name}"].item()
        rounding = ROUNDING_ULPS * torch.finfo(torch.float32).eps * weights[name].double().norm()
        got_norm = deltas[name].double().norm().item()
        assert abs(got_norm - want_norm) <= tol.norm * want_norm + rounding.item(), name
    q_scale = max(golden[f"{tag}/info/{key}"].abs().max().item() for key in ("Q1_mean", "Q2_mean"))
    for key in INFO_KEYS:
        want, got = golden[f"{tag}/info/{key}"], infos[key]
        atol = tol.info * q_scale if key == "Actor_loss" else 1e-7
        torch.testing.assert_close(got, want, rtol=tol.info, atol=atol, equal_nan=True,
                                   msg=lambda m, key=key: f"{key}: {m}")


@pytest.mark.parametrize("tag", ["fp32", "bf16"])
def test_golden_comparison_detects_a_changed_update(golden, monkeypatch, tag):
    """The check is not vacuous: a 10 % larger critic learning rate fails it in both precisions."""
    import td3_golden

    original = td3_golden.TD3Config
    monkeypatch.setattr(td3_golden, "TD3Config",
                        lambda **kw: original(**kw, critic_lr=1.1 * original().critic_lr))
    deltas, _ = run_updates(bf16=(tag == "bf16"))
    weights = initial_parameters(bf16=(tag == "bf16"))
    name = "critic.weights.0"
    keep = subset(name, deltas[name].numel())
    assert change_error(deltas[name][keep], golden[f"{tag}/delta/{name}"], weights[name][keep],
                        TOLERANCE[tag]) is not None
