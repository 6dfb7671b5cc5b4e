"""Map actions between the learner's [-1, 1] and the env's Box, at the env boundary only.

The Jackal's bounds differ per component (v in [-1, 2] m/s, w in [-3.14, 3.14] rad/s), so a
single clamp to the first dimension's bounds (CleanRL's shortcut) would be wrong here.
"""

from __future__ import annotations

import numpy as np

__all__ = ["explore", "scale_action", "unscale_action"]


def explore(action: np.ndarray, noise_std: float, rng: np.random.Generator) -> np.ndarray:
    """Exploration: pi(s) + N(0, noise_std) per component, clipped to [-1, 1] (float32).

    The noise is really added (ros_jackal's actor computes it, then returns the noiseless
    action). Rollout actors and :meth:`TD3.act` both call this, so there is one definition.
    """
    if noise_std > 0.0:
        action = action + rng.normal(0.0, noise_std, size=np.shape(action))
    return np.clip(action, -1.0, 1.0).astype(np.float32)


def scale_action(action: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """[-1, 1] -> [low, high], componentwise (affine; -1 -> low, 1 -> high)."""
    low = np.asarray(low, dtype=np.float32)
    high = np.asarray(high, dtype=np.float32)
    return (low + (np.asarray(action, dtype=np.float32) + 1.0) * 0.5 * (high - low)).astype(
        np.float32)


def unscale_action(action: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """[low, high] -> [-1, 1], the inverse of :func:`scale_action`."""
    low = np.asarray(low, dtype=np.float32)
    high = np.asarray(high, dtype=np.float32)
    return (2.0 * (np.asarray(action, dtype=np.float32) - low) / (high - low) - 1.0).astype(
        np.float32)
