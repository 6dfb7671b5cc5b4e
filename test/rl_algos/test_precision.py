"""td3.bf16: auto picks bf16 only where the device has it natively and it measured faster."""

from __future__ import annotations

import pytest
import torch

from ros_jackal_ext.rl_algos import precision
from ros_jackal_ext.rl_algos.precision import Precision, choose_precision, measure_rates
from ros_jackal_ext.rl_algos.td3 import TD3, TD3Config

CPU = torch.device("cpu")
TINY = {"obs_dim": 6, "hidden": 8, "batch_size": 16}


def _never(config: TD3Config, device: torch.device) -> dict[str, float]:
    msg = "a forced precision must not be measured"
    raise AssertionError(msg)


def _rates(fp32: float, bf16: float):
    def measure(config: TD3Config, device: torch.device) -> dict[str, float]:
        return {"fp32": fp32, "bf16": bf16}
    return measure


@pytest.mark.parametrize("forced", [True, False])
def test_true_and_false_force_the_precision_without_measuring(forced: bool) -> None:
    choice = choose_precision(TD3Config(**TINY, bf16=forced), CPU, measure=_never)
    assert choice.bf16 is forced
    assert choice.setting == str(forced).lower()
    assert choice.rates == {}


@pytest.mark.parametrize(("native", "fp32", "bf16", "expected"), [
    (False, 30.0, 60.0, False),  # emulated: never bf16, whatever a noisy measurement says
    (True, 30.0, 60.0, True),    # native and faster (the thesis network on AMX)
    (True, 96.0, 70.0, False),   # native but slower (the 128-wide fast network)
])
def test_auto_takes_bf16_only_where_native_and_faster(monkeypatch: pytest.MonkeyPatch,
                                                      native: bool, fp32: float, bf16: float,
                                                      expected: bool) -> None:
    monkeypatch.setattr(precision, "native_bf16", lambda device: native)
    choice = choose_precision(TD3Config(**TINY), CPU, measure=_rates(fp32, bf16))
    assert choice.bf16 is expected
    assert (choice.setting, choice.native_bf16) == ("auto", native)
    assert choice.rates == {"fp32": fp32, "bf16": bf16}
    line = choice.line()
    assert f"fp32 {fp32:.1f}" in line
    assert f"bf16 {bf16:.1f}" in line
    assert line.startswith(f"learner precision: {'bf16' if expected else 'fp32'} ")
    assert ("no native bf16" in choice.reason) is (not native)


def test_td3_autocasts_as_its_precision_says(monkeypatch: pytest.MonkeyPatch) -> None:
    """The choice reaches the update: bf16 autocast changes the losses, fp32 does not."""
    monkeypatch.setattr(precision, "native_bf16", lambda device: True)
    from ros_jackal_ext.rl_algos.replay import Batch

    gen = torch.Generator().manual_seed(1)
    batch = Batch(torch.rand(16, 1, 6, generator=gen), torch.rand(16, 2, generator=gen) * 2 - 1,
                  torch.randn(16, generator=gen), torch.rand(16, 1, 6, generator=gen),
                  torch.ones(16), torch.full((16,), 0.96))
    losses = {}
    for name, rates in (("fp32", _rates(2.0, 1.0)), ("bf16", _rates(1.0, 2.0))):
        monkeypatch.setattr(precision, "measure_rates", rates)
        td3 = TD3(TD3Config(**TINY, seed=4))
        assert td3.precision.name == name
        losses[name] = td3.update(batch)["Critic_loss"]
    fp32 = TD3(TD3Config(**TINY, seed=4, bf16=False)).update(batch)["Critic_loss"]
    assert losses["fp32"] == fp32
    assert losses["bf16"] != fp32


def test_measure_rates_times_both_and_leaves_the_global_rng_alone() -> None:
    state = torch.get_rng_state()
    rates = measure_rates(TD3Config(**TINY), CPU)
    assert set(rates) == {"fp32", "bf16"}
    assert all(rate > 0 for rate in rates.values())
    assert torch.equal(torch.get_rng_state(), state)


def test_a_record_round_trips_and_a_resume_keeps_the_first_reason() -> None:
    choice = Precision(bf16=True, setting="auto", reason="measured bf16 faster", device="cpu x",
                       native_bf16=True, rates={"fp32": 1.0, "bf16": 2.0})
    again = Precision.from_dict(choice.to_dict()).resumed("auto").resumed("auto")
    assert again.bf16
    assert again.rates == choice.rates
    assert again.reason == "resumed (measured bf16 faster)"
