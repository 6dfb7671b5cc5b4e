"""The front LiDAR: exact ray casting against boxes and cylinders, in sensor_msgs/LaserScan terms.

Each obstacle is intersected only with the beams inside its angular interval as seen from the
sensor (a circle's centre bearing +- asin(r/d), a box's extreme corner bearings), written into a
z-buffer of ranges. The work is beams x depth complexity plus a constant per obstacle, not
beams x obstacles, and every hit is the analytic ray-circle or ray-slab intersection.

Range semantics (a documented departure from Gazebo's ray sensor, which reports +inf for misses):
a beam that hits nothing within ``range_max`` reads ``range_max``; a hit nearer than
``range_min`` reads ``range_min`` (an obstacle that close must never look like free space). The
footprint keeps obstacles >= 0.134 m from the sensor, so this only happens after a teleport into
an obstacle; a sensor inside an obstacle sees that obstacle's far wall from the inside.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import njit, prange

from ros_jackal_ext.config import spec
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.sim.collision import CompiledWorld
from ros_jackal_ext.sim.geometry import Pose2D

__all__ = ["LidarConfig", "cast_many", "cast_scan", "mount_point", "scan_robot",
           "sensor_pose"]


@dataclass(frozen=True)
class LidarConfig:
    """The front laser, as the upstream Jackal xacro declares it (ros_jackal's ``front/scan``).

    Sources: jackal_description ``accessories.urdf.xacro`` / LMS1xx gazebo plugin: 720 samples
    over +-2.35619 rad, range 0.1-30 m, frame ``front_laser``; Gaussian noise off by default
    (Gazebo uses sigma 0.001, enable it with ``noise_std``). Gazebo's ray sensor spaces the
    samples so that both ends are included: increment = (max - min) / (samples - 1).
    """

    num_beams: int = spec(720, doc="samples per scan", low=1)
    angle_min: float = spec(-2.35619, doc="first beam angle, sensor frame (rad)", low=-math.pi,
                            high=math.pi)
    angle_max: float = spec(2.35619, doc="last beam angle, sensor frame (rad)", low=-math.pi,
                            high=math.pi)
    range_min: float = spec(0.1, doc="nearest reported range (m)", low=0.0)
    range_max: float = spec(30.0, doc="farthest range; misses read this (m)", low=0.0,
                            low_open=True)
    mount_x: float = spec(0.12, doc="sensor position ahead of base_link (m)")
    mount_y: float = spec(0.0, doc="sensor position left of base_link (m)")
    noise_std: float = spec(0.0, doc="Gaussian range noise sigma on hits (m)", low=0.0)
    frame_id: str = spec("front_laser", doc="TF frame of the scan")

    def __post_init__(self) -> None:
        if self.angle_max < self.angle_min:
            msg = f"expected angle_max >= angle_min ({self.angle_min}), got {self.angle_max}"
            raise ConfigError(msg, where="LidarConfig", field="angle_max")
        if self.range_max <= self.range_min:
            msg = f"expected range_max > range_min ({self.range_min}), got {self.range_max}"
            raise ConfigError(msg, where="LidarConfig", field="range_max")

    @property
    def angle_increment(self) -> float:
        """Angle between beams (rad), Gazebo's convention."""
        if self.num_beams == 1:
            return 0.0
        return (self.angle_max - self.angle_min) / (self.num_beams - 1)

    def angles(self) -> np.ndarray:
        """Beam angles in the sensor frame (rad), float64 (num_beams,)."""
        return self.angle_min + self.angle_increment * np.arange(self.num_beams, dtype=np.float64)

    def base_points(self, ranges: np.ndarray, below: float) -> np.ndarray:
        """The returns nearer than ``below`` (m) as points [P, 2] in the robot's base frame.

        Misses read range_max (or a clip), dropouts inf or NaN: none of them passes ``below``.
        """
        ranges = np.asarray(ranges, dtype=np.float64)
        hits = np.isfinite(ranges) & (ranges < below)
        angles = self.angles()[hits]
        r = ranges[hits]
        points: np.ndarray = np.stack([self.mount_x + r * np.cos(angles),
                                       self.mount_y + r * np.sin(angles)], axis=1)
        return points


def sensor_pose(pose: Pose2D, lidar: LidarConfig) -> Pose2D:
    """The sensor's pose in the world frame, from the robot's."""
    x, y = mount_point(pose.x, pose.y, pose.yaw, lidar.mount_x, lidar.mount_y)
    return Pose2D(x, y, pose.yaw)


@njit(cache=True)
def mount_point(x: float, y: float, yaw: float, mount_x: float, mount_y: float
                ) -> tuple[float, float]:
    """The world point of a mount at (mount_x, mount_y) in the frame of the robot at (x, y, yaw).

    One function for :func:`sensor_pose` and :func:`cast_many`, so a batched scan starts where
    the single one does, bit for bit.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    return x + c * mount_x - s * mount_y, y + s * mount_x + c * mount_y


def cast_scan(compiled: CompiledWorld, pose: Pose2D, lidar: LidarConfig) -> np.ndarray:
    """Noise-free ranges (float64, num_beams) for the robot at ``pose`` (pure function)."""
    sensor = sensor_pose(pose, lidar)
    out = np.empty(lidar.num_beams, dtype=np.float64)
    angles = lidar.angles()
    cast(sensor.x, sensor.y, sensor.yaw, lidar.angle_min, lidar.angle_increment, lidar.range_min,
         lidar.range_max, compiled.boxes, compiled.cylinders, np.cos(angles), np.sin(angles), out)
    return out


@njit(cache=True)
def _pseudo_angle(y: float, x: float) -> float:
    # Monotone in atan2(y, x) over (-pi, pi], without the atan2: ranks corner bearings.
    p = y / (abs(x) + abs(y))
    if x < 0.0:
        return 2.0 - p if y >= 0.0 else -2.0 - p
    return p


@njit(cache=True)
def _ray_circle(ox: float, oy: float, dx: float, dy: float, cx: float, cy: float,
                r: float) -> float:
    fx, fy = cx - ox, cy - oy
    b = fx * dx + fy * dy
    c = fx * fx + fy * fy - r * r
    disc = b * b - c
    if disc < 0.0:
        return math.inf
    root = math.sqrt(disc)
    if c > 0.0:  # outside: the entry point, if it is ahead
        t = b - root
        return t if t >= 0.0 else math.inf
    return b + root  # inside: the exit point


@njit(cache=True)
def _ray_box(ox: float, oy: float, dx: float, dy: float, box: np.ndarray) -> float:
    # Slab test in the box frame.
    c, s, hx, hy = box[2], box[3], box[4], box[5]
    rx, ry = ox - box[0], oy - box[1]
    lo, hi = -math.inf, math.inf
    for axis in range(2):
        if axis == 0:
            o, d, h = rx * c + ry * s, dx * c + dy * s, hx
        else:
            o, d, h = -rx * s + ry * c, -dx * s + dy * c, hy
        if d == 0.0:
            if abs(o) > h:
                return math.inf
            continue
        t1, t2 = (-h - o) / d, (h - o) / d
        if t1 > t2:
            t1, t2 = t2, t1
        lo, hi = max(lo, t1), min(hi, t2)
    if hi < lo or hi < 0.0:
        return math.inf
    return lo if lo >= 0.0 else hi


@njit(cache=True)
def _fill(ox: float, oy: float, c: float, s: float, angle_min: float, inc: float,
          range_min: float, inside: bool, rel_lo: float, rel_hi: float, near: float,
          shape: np.ndarray, is_box: bool, beam_cos: np.ndarray, beam_sin: np.ndarray,
          out: np.ndarray) -> None:
    # Intersect one shape with the beams whose sensor-frame angle lies in [rel_lo, rel_hi]
    # (rel_lo in [-pi, pi), rel_hi >= rel_lo), or with every beam when the sensor is inside it.
    n = out.shape[0]
    for shift in (0.0, -2.0 * math.pi):  # rel_lo >= -pi, so only the -2pi image can wrap
        if inside:
            if shift != 0.0:
                break
            i0, i1 = 0, n - 1
        elif inc == 0.0:
            a = angle_min - shift
            i0, i1 = (0, 0) if rel_lo <= a <= rel_hi else (0, -1)
        else:  # widened by one beam each side for rounding; the exact test decides
            # numba: int() keeps the index an integer whatever floor/ceil return when compiled
            i0 = max(0, int(math.floor((rel_lo + shift - angle_min) / inc)))  # noqa: RUF046
            i1 = min(n - 1, int(math.ceil((rel_hi + shift - angle_min) / inc)))  # noqa: RUF046
        for i in range(i0, i1 + 1):
            if out[i] <= near:  # a hit no farther than this shape can offer
                continue
            dx = c * beam_cos[i] - s * beam_sin[i]
            dy = s * beam_cos[i] + c * beam_sin[i]
            if is_box:
                t = _ray_box(ox, oy, dx, dy, shape)
            else:
                t = _ray_circle(ox, oy, dx, dy, shape[0], shape[1], shape[2])
            if t < out[i]:
                out[i] = max(t, range_min)


@njit(cache=True)
def cast(ox: float, oy: float, yaw: float, angle_min: float, inc: float, range_min: float,
         range_max: float, boxes: np.ndarray, cylinders: np.ndarray, beam_cos: np.ndarray,
         beam_sin: np.ndarray, out: np.ndarray) -> None:
    """Fill ``out`` with the ranges seen from sensor pose (ox, oy, yaw).

    ``beam_cos``/``beam_sin`` are the cosines and sines of the beam angles in the sensor frame.
    """
    out[:] = range_max
    c, s = math.cos(yaw), math.sin(yaw)
    for k in range(boxes.shape[0]):
        b = boxes[k]
        rx, ry = ox - b[0], oy - b[1]  # sensor relative to the box centre
        lx = abs(rx * b[2] + ry * b[3]) - b[4]
        ly = abs(-rx * b[3] + ry * b[2]) - b[5]
        gx, gy = max(lx, 0.0), max(ly, 0.0)
        near = math.sqrt(gx * gx + gy * gy)
        if near > range_max:
            continue
        inside = lx <= 1e-12 and ly <= 1e-12
        rel_lo, rel_hi = 0.0, 0.0
        if not inside:
            # Outside, a box subtends < pi around its centre's bearing, so its two extreme
            # corners (ranked relative to that bearing) bound the beams that can hit it.
            p_lo, p_hi = math.inf, -math.inf
            lo_x, lo_y, hi_x, hi_y = 0.0, 0.0, 0.0, 0.0
            for sx in (-1.0, 1.0):
                for sy in (-1.0, 1.0):
                    kx = b[2] * sx * b[4] - b[3] * sy * b[5] - rx  # corner - sensor
                    ky = b[3] * sx * b[4] + b[2] * sy * b[5] - ry
                    p = _pseudo_angle(ry * kx - rx * ky, -rx * kx - ry * ky)
                    if p < p_lo:
                        p_lo, lo_x, lo_y = p, kx, ky
                    if p > p_hi:
                        p_hi, hi_x, hi_y = p, kx, ky
            rel_lo = math.atan2(c * lo_y - s * lo_x, c * lo_x + s * lo_y)
            rel_hi = math.atan2(c * hi_y - s * hi_x, c * hi_x + s * hi_y)
            if rel_hi < rel_lo:
                rel_hi += 2.0 * math.pi
        _fill(ox, oy, c, s, angle_min, inc, range_min, inside, rel_lo, rel_hi, near, b, True,
              beam_cos, beam_sin, out)
    for k in range(cylinders.shape[0]):
        q = cylinders[k]
        fx, fy = q[0] - ox, q[1] - oy
        d = math.sqrt(fx * fx + fy * fy)
        if d - q[2] > range_max:
            continue
        inside = d <= q[2]
        rel_lo, rel_hi = 0.0, 0.0
        if not inside:
            half = math.asin(q[2] / d)
            rel_lo = math.atan2(c * fy - s * fx, c * fx + s * fy) - half
            if rel_lo < -math.pi:
                rel_lo += 2.0 * math.pi
            rel_hi = rel_lo + 2.0 * half
        _fill(ox, oy, c, s, angle_min, inc, range_min, inside, rel_lo, rel_hi, d - q[2], q,
              False, beam_cos, beam_sin, out)


@njit(cache=True, parallel=True)
def cast_many(states: Any, active: np.ndarray, mount_x: float, mount_y: float,
              angle_min: float, inc: float, range_min: float, range_max: float, boxes: Any,
              cylinders: Any, beam_cos: np.ndarray, beam_sin: np.ndarray, ranges: np.ndarray,
              out: np.ndarray) -> None:
    """Scan for every active robot ``i`` in one call, the robots spread over the cores.

    ``states``, ``boxes`` and ``cylinders`` are numba typed lists: robot ``i``'s state array
    (x, y, yaw first) and the shapes its laser sees (each robot may be in its own world, with
    its own moving obstacles). Each robot's ranges are :func:`scan_robot`'s: :func:`cast`'s
    from :func:`mount_point` (float64 into ``ranges[i]``), written as float32 into ``out[i]``,
    exactly as a ``Simulator.scan`` of that robot returns them (with ``range_max`` the laser's).
    """
    for k in prange(active.shape[0]):
        i = np.int64(k)  # prange counts in uint64, which typed lists take only with a warning
        if active[i]:
            scan_robot(states[i], mount_x, mount_y, angle_min, inc, range_min, range_max,
                       boxes[i], cylinders[i], beam_cos, beam_sin, ranges[i], out[i])


@njit(cache=True)
def scan_robot(state: np.ndarray, mount_x: float, mount_y: float, angle_min: float, inc: float,
               range_min: float, range_max: float, boxes: np.ndarray, cylinders: np.ndarray,
               beam_cos: np.ndarray, beam_sin: np.ndarray, ranges: np.ndarray,
               out: np.ndarray) -> None:
    """One robot's scan of :func:`cast_many` and of ``SimulatorBatch``: ``ranges``, then ``out``.

    ``ranges`` (float64) gets :func:`cast`'s ranges from the sensor at :func:`mount_point` of
    ``state`` (x, y, yaw first), ``out`` the same as float32. A ``range_max`` below the laser's
    gives its scan clipped at that range, bit for bit: an obstacle beyond it can only offer
    longer ranges, so :func:`cast` skips it.
    """
    sx, sy = mount_point(state[0], state[1], state[2], mount_x, mount_y)
    cast(sx, sy, state[2], angle_min, inc, range_min, range_max, boxes, cylinders, beam_cos,
         beam_sin, ranges)
    for j in range(ranges.shape[0]):
        out[j] = ranges[j]
