"""Which arithmetic the learner's updates use: bf16 autocast only where this machine does it fast.

bf16 autocast doubled the thesis network's update rate on CPUs with native bf16 (AMX,
AVX512-BF16), but CPUs without it (AVX2-only: most laptops, many cloud VMs, every AMD before
Zen 4) emulate it and ran the same update 24 times slower than fp32 (issue 25). So ``td3.bf16``
takes ``auto`` (the default), ``true`` or ``false``. ``auto`` picks bf16 only when the device
reports native bf16 *and* a short measurement on the config's own network finds it faster; the
measurement, not a rule of thumb, decides, because on narrow networks (128 wide) the casts cost
more than bf16 saves even on AMX.

The choice is one :class:`Precision` value: the learner logs its :meth:`Precision.line`, writes
:meth:`Precision.to_dict` into ``progress.json`` and every checkpoint, and a resumed run takes the
checkpoint's choice back instead of measuring again.
"""

from __future__ import annotations

import logging
import platform
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import torch

from ros_jackal_ext.rl_algos.replay import Batch

if TYPE_CHECKING:
    from ros_jackal_ext.rl_algos.td3 import TD3Config

__all__ = ["MEASURE_BUDGET_S", "Precision", "choose_precision", "device_name", "measure_rates",
           "native_bf16"]

log = logging.getLogger(__name__)

MEASURE_BUDGET_S = 1.5
"""Timed seconds per precision; with one warm-up update each, ``auto`` costs under 5 s even where
bf16 is emulated (about 1 thesis-network update per second on a 2-core AVX2 EPYC)."""
MEASURE_MAX_UPDATES = 20
"""Enough updates for a stable rate where they are fast; the budget ends slow ones first."""
CPU_BF16_FLAGS = ("avx512_bf16", "amx_bf16")
"""/proc/cpuinfo flags of x86 CPUs that run bf16 matrix products natively."""

Measure = Callable[["TD3Config", torch.device], dict[str, float]]
"""(config, device) -> updates/s by precision name ("fp32", "bf16")."""


@dataclass(frozen=True)
class Precision:
    """The learner's arithmetic and why it was chosen."""

    bf16: bool
    """Run the hidden layers under bf16 autocast (losses, Adam and targets stay fp32)."""
    setting: str
    """``td3.bf16`` as configured: "auto", "true" or "false"."""
    reason: str
    """One phrase: forced, measured, no native bf16, or resumed."""
    device: str
    """The CPU's model name or the GPU's name."""
    native_bf16: bool
    """The device reports native bf16 arithmetic."""
    rates: dict[str, float] = field(default_factory=dict)
    """Measured updates/s per precision ("fp32", "bf16"); empty when nothing was measured."""

    @property
    def name(self) -> str:
        """"bf16" or "fp32"."""
        return "bf16" if self.bf16 else "fp32"

    def line(self) -> str:
        """The one log line: the choice, the two rates and the device."""
        rates = ", ".join(f"{k} {v:.1f}" for k, v in sorted(self.rates.items())) or "not measured"
        native = "native bf16" if self.native_bf16 else "no native bf16"
        return (f"learner precision: {self.name} (td3.bf16 {self.setting}: {self.reason}; "
                f"updates/s {rates}; {self.device}, {native})")

    def to_dict(self) -> dict[str, Any]:
        """JSON-able, for progress.json and the checkpoint."""
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Precision:
        """Inverse of :meth:`to_dict` (a checkpoint's record); KeyError/TypeError if malformed."""
        return cls(bf16=bool(data["bf16"]), setting=str(data["setting"]),
                   reason=str(data["reason"]), device=str(data["device"]),
                   native_bf16=bool(data["native_bf16"]),
                   rates={str(k): float(v) for k, v in dict(data["rates"]).items()})

    def resumed(self, setting: str) -> Precision:
        """This choice, carried into a resumed run whose config says ``setting``."""
        first = self.reason.removeprefix("resumed (").removesuffix(")")
        return replace(self, setting=setting, reason=f"resumed ({first})")


def _setting(value: bool | str) -> str:
    return value if isinstance(value, str) else str(value).lower()


def device_name(device: torch.device) -> str:
    """The GPU's name, else the CPU's model name from /proc/cpuinfo (else platform's)."""
    if device.type == "cuda":
        return torch.cuda.get_device_name(device)
    for line in _cpuinfo().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or platform.machine()


def native_bf16(device: torch.device) -> bool:
    """Does ``device`` compute bf16 natively (not emulated in fp32 with conversions)?

    On x86 Linux the CPU flags say it; elsewhere oneDNN's own check (the kernels autocast uses).
    """
    if device.type == "cuda":
        return bool(torch.cuda.is_bf16_supported())
    text = _cpuinfo()
    if "flags" in text:
        flags = set(next(line for line in text.splitlines() if line.startswith("flags"))
                    .split(":", 1)[1].split())
        return any(flag in flags for flag in CPU_BF16_FLAGS)
    return bool(torch.ops.mkldnn._is_mkldnn_bf16_supported())


def _cpuinfo() -> str:
    try:
        return Path("/proc/cpuinfo").read_text(encoding="utf-8", errors="replace")
    except OSError:
        return ""


def measure_rates(config: TD3Config, device: torch.device) -> dict[str, float]:
    """Updates/s of ``config``'s own network in fp32 and in bf16, on random data.

    Each precision gets one warm-up update (kernel creation, Adam state) and then updates until
    :data:`MEASURE_BUDGET_S` or :data:`MEASURE_MAX_UPDATES`. Nothing global is consumed: the
    networks are seeded inside TD3 and the batch comes from a private generator.
    """
    from ros_jackal_ext.rl_algos.td3 import TD3  # deferred: import cycle (td3 imports this module)

    gen = torch.Generator().manual_seed(0)
    n, shape = config.batch_size, (config.batch_size, config.stack_frame, config.obs_dim)
    batch = Batch(observations=torch.rand(shape, generator=gen),
                  actions=torch.rand((n, config.action_dim), generator=gen) * 2 - 1,
                  rewards=torch.randn(n, generator=gen),
                  next_observations=torch.rand(shape, generator=gen),
                  not_dones=torch.ones(n),
                  discounts=torch.full((n,), config.gamma ** config.n_step))
    rates: dict[str, float] = {}
    for bf16 in (False, True):
        forced = _forced(config, bf16, device, reason="measuring")
        td3 = TD3(replace(config, bf16=bf16), precision=forced)
        td3.update(batch, log=False)
        done, start = 0, time.perf_counter()
        while done < MEASURE_MAX_UPDATES and (done == 0 or
                                              time.perf_counter() - start < MEASURE_BUDGET_S):
            td3.update(batch, log=False)
            done += 1
        rates[forced.name] = done / (time.perf_counter() - start)
    return rates


def _forced(config: TD3Config, bf16: bool, device: torch.device, reason: str) -> Precision:
    return Precision(bf16=bf16, setting=_setting(config.bf16), reason=reason,
                     device=device_name(device), native_bf16=native_bf16(device))


def choose_precision(config: TD3Config, device: torch.device,
                     measure: Measure | None = None) -> Precision:
    """``td3.bf16`` -> the learner's precision.

    ``true``/``false`` are taken as they are (no measurement). ``auto`` measures both on this
    device (``measure``, default :func:`measure_rates`) and takes bf16 only if the device has
    native bf16 and bf16 measured faster.
    """
    if isinstance(config.bf16, bool):
        return _forced(config, config.bf16, device, reason="set in the config")
    native = native_bf16(device)
    rates = (measure or measure_rates)(config, device)
    faster = rates.get("bf16", 0.0) > rates.get("fp32", 0.0)
    bf16 = native and faster
    if not native:
        reason = "no native bf16 on this device"
    else:
        reason = f"measured {'bf16' if faster else 'fp32'} faster"
    return Precision(bf16=bf16, setting="auto", reason=reason, device=device_name(device),
                     native_bf16=native, rates=rates)
