"""The per-step reward of thesis eq. 4.1 (ros_jackal's ``JackalGazebo.step``), term by term."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Reward", "nearest_range", "nearest_ranges"]


@dataclass(frozen=True)
class Reward:
    """The reward terms' weights, and the sum of the terms a step earned.

    ``r = slack + goal * progress + collision * 1[collided] + success * 1[success]
    + failure * 1[episode ends without success]
    + clearance * max(0, 1 - nearest / clearance_distance)``.

    ``progress`` is how many metres closer to the goal the step brought the robot (negative when
    moving away). "Ends" covers both termination and the max_step time limit, as upstream.
    The thesis text quotes slack -0.1 and failure -10; its code and ros_jackal's configs, whose
    values are our defaults, use 0 and 0.

    The clearance term is not the thesis's (its weight defaults to 0, which leaves eq. 4.1 as it
    is). It charges a step for the nearest laser return inside ``clearance_distance``, linearly
    from 0 at that distance to ``clearance`` at the sensor: the BARN model's failures are
    collisions in dense clusters that the contact penalty teaches only after the contact, which
    ends the episode, while the scan shows the approach on every step before it.
    """

    slack: float = 0.0
    goal: float = 1.0
    collision: float = -1.0
    success: float = 20.0
    failure: float = 0.0
    clearance: float = 0.0
    clearance_distance: float = 0.3
    """m from the laser: within it the clearance term grows (the Jackal's sides are 0.22 m
    from its centre line)."""

    def __call__(self, progress: float, collided: bool, success: bool, ended: bool,
                 nearest: float = math.inf) -> float:
        """The step's reward; failure is paid only when the episode ends without success.

        ``nearest`` is the shortest laser range of the step (m; inf when nothing is seen).
        """
        reward = self.slack + self.goal * progress
        if self.clearance and nearest < self.clearance_distance:
            reward += self.clearance * (1.0 - max(nearest, 0.0) / self.clearance_distance)
        if collided:
            reward += self.collision
        if success:
            reward += self.success
        elif ended:
            reward += self.failure
        return reward

    def batch(self, progress: np.ndarray, collided: np.ndarray, success: np.ndarray,
              ended: np.ndarray, nearest: np.ndarray | None = None) -> np.ndarray:
        """:meth:`__call__` elementwise over robots (the vector env), bit for bit.

        The same terms added in the same order, each only where it applies (adding a 0 would
        turn a -0.0 into 0.0); ``nearest`` may be None when the clearance weight is 0.
        """
        reward: np.ndarray = self.slack + self.goal * progress
        if self.clearance and nearest is not None:
            close = nearest < self.clearance_distance
            floored = np.where(nearest < 0.0, 0.0, nearest)  # max(nearest, 0.0)
            term = reward + self.clearance * (1.0 - floored / self.clearance_distance)
            reward = np.where(close, term, reward)
        reward = np.where(collided, reward + self.collision, reward)
        return np.where(success, reward + self.success,
                        np.where(ended, reward + self.failure, reward))


def nearest_range(scan: np.ndarray) -> float:
    """The shortest finite range of a scan (m); inf when every beam is a dropout (inf or NaN)."""
    finite = scan[np.isfinite(scan)]
    return float(finite.min()) if finite.size else math.inf


def nearest_ranges(scans: np.ndarray) -> np.ndarray:
    """:func:`nearest_range` of each scan (rows of ``scans`` [N, beams]), as float64 (N,)."""
    finite = np.where(np.isfinite(scans), scans, np.inf)
    nearest: np.ndarray = finite.min(axis=1, initial=np.inf).astype(np.float64)
    return nearest
