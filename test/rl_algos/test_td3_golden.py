"""The optimised TD3 update computes what the update computed before it was optimised.

Golden file: test/data/td3_update_golden.safetensors, recorded by td3_golden.py from the
unoptimised update (thesis config, batch 128, seed 14, four updates). Adam's first steps move each
weight by about lr * sign(gradient), so a reordered sum can flip the sign of a near-zero gradient;
the comparison is therefore on the norm of the whole change (1e-3 relative in fp32, 3e-2 under
bf16 autocast, whose 8-bit mantissa rounds differently when a kernel changes), plus the logged
losses and Q means (1e-5 relative in fp32, 1e-2 in bf16).
"""

import pytest
import safetensors.torch
import torch
from td3_golden import GOLDEN, INFO_KEYS, run_updates, subset

TOLERANCE = {"fp32": (1e-3, 1e-5), "bf16": (3e-2, 1e-2)}


@pytest.fixture(scope="module")
def golden() -> dict[str, torch.Tensor]:
    return safetensors.torch.load_file(str(GOLDEN))


@pytest.mark.parametrize("tag", ["fp32", "bf16"])
def test_update_matches_the_golden_tensors(golden, tag):
    delta_tol, info_tol = TOLERANCE[tag]
    deltas, infos = run_updates(bf16=(tag == "bf16"))
    names = {k.split("/", 2)[2] for k in golden if k.startswith(f"{tag}/delta/")}
    assert names == set(deltas), "parameter names changed"
    for name in sorted(names):
        want = golden[f"{tag}/delta/{name}"].double()
        got = deltas[name][subset(name, deltas[name].numel())].double()
        scale = max(want.norm().item(), 1e-12)
        assert (got - want).norm().item() <= delta_tol * scale, name
        want_norm = golden[f"{tag}/norm/{name}"].item()
        assert deltas[name].double().norm().item() == pytest.approx(want_norm, rel=delta_tol), name
    for key in INFO_KEYS:
        want, got = golden[f"{tag}/info/{key}"], infos[key]
        torch.testing.assert_close(got, want, rtol=info_tol, atol=1e-7, equal_nan=True,
                                   msg=lambda m, key=key: f"{key}: {m}")


def test_golden_comparison_detects_a_changed_update(golden, monkeypatch):
    """The check is not vacuous: a slightly different learning rate fails it."""
    import td3_golden

    original = td3_golden.TD3Config
    monkeypatch.setattr(td3_golden, "TD3Config",
                        lambda **kw: original(**kw, critic_lr=2.2e-5))
    deltas, _ = run_updates(bf16=False)
    name = "critic.weights.0"
    want = golden[f"fp32/delta/{name}"].double()
    got = deltas[name][subset(name, deltas[name].numel())].double()
    assert (got - want).norm().item() > TOLERANCE["fp32"][0] * want.norm().item()
