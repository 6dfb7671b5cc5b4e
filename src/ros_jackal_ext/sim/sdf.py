"""Gazebo SDF worlds <-> :class:`World`: import of box/cylinder primitives, export Gazebo can load.

Gazebo saves a world with every model twice: once as ``<world><model>`` (its definition) and once
as ``<world><state><model>`` (the pose, link poses and scale at the time of saving). Gazebo applies
the state when it loads the file, so the state wins here too; each collision is counted once, from
its definition. Parsing uses defusedxml because world files come from other people.

Moving obstacles are Gazebo's own form, ``<actor>`` with a ``<script><trajectory>`` of
``<waypoint>`` (time, pose) and one box or cylinder collision (:func:`read_actor`,
:func:`actor_sdf`); they load into ``World.actors`` as ``waypoints`` obstacles
(sim/dynamic.py). A malformed script is an error, never a silent static obstacle.

DynaBARN's moving cylinders are static models that a ``<plugin filename='easylibobs_<k>.so'/>``
moves: with ``plugins=DIR`` each becomes a ``keyframes`` obstacle with the trajectory read from
``DIR/<filename>`` (sim/gazebo_plugins.py, docs/dynamic.md "DynaBARN"); without it such a model
is unsupported, never a cylinder standing where its ``<pose>`` says. The stock includes
``model://ground_plane`` and ``model://sun`` hold no obstacle (a plane, a light) and are skipped.
Gazebo (TinyXML) also accepts one malformation these files have, ``<pose frame=>`` (an
attribute without its quoted value): :func:`_tolerated` repairs exactly that text to
``frame=""`` (TinyXML reads the empty value) before defusedxml parses the bytes, so every other
malformed file stays an error. Their stray backslash after ``<static>1</static>`` is
well-formed XML, text inside ``<model>``, which Gazebo and this reader ignore.
"""

from __future__ import annotations

import logging
import math
import re
import warnings
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from xml.etree.ElementTree import Element, ParseError
from xml.sax.saxutils import quoteattr

import defusedxml
import defusedxml.ElementTree as SafeET
import numpy as np

from ros_jackal_ext.atomic import atomic_write_text
from ros_jackal_ext.errors import ConfigError, WorldError
from ros_jackal_ext.files import NotRegularFileError, read_regular_bytes
from ros_jackal_ext.sim.gazebo_plugins import read_plugin
from ros_jackal_ext.sim.geometry import Box, Cylinder, DynamicObstacle, Shape, World

__all__ = ["STOCK_INCLUDES", "actor_sdf", "load_world", "read_actor", "read_animated_model",
           "save_world", "world_to_sdf"]

_LOG = logging.getLogger(__name__)
_UNSUPPORTED = ("mesh", "sphere", "polyline", "heightmap", "capsule", "ellipsoid", "image")
_MAX_TILT = 1e-2  # rad; a more tilted shape no longer has a vertical extruded cross-section
MAX_EXTENT_M = 10_000.0
"""Largest accepted |coordinate| and size (m): worlds are tens of metres, not a typo's 1e30."""
MAX_WORLD_BYTES = 256 << 20
"""Largest world file read (BARN worlds are a few hundred kB)."""
STOCK_INCLUDES = ("model://ground_plane", "model://sun")
"""Gazebo's stock models that hold no obstacle: a plane the LiDAR never meets, a light."""
_UNQUOTED_FRAME = re.compile(rb"<pose frame=>")


@dataclass(frozen=True)
class _Pose:
    """A rigid 3-D transform: rotation matrix and translation (parent <- child)."""

    rot: np.ndarray
    pos: np.ndarray

    def __mul__(self, child: _Pose) -> _Pose:
        return _Pose(self.rot @ child.rot, self.pos + self.rot @ child.pos)

    @property
    def yaw(self) -> float:
        return math.atan2(float(self.rot[1, 0]), float(self.rot[0, 0]))

    @property
    def tilt(self) -> float:
        return math.acos(max(-1.0, min(1.0, float(self.rot[2, 2]))))


def _pose_from_xyzrpy(x: float, y: float, z: float, roll: float, pitch: float,
                      yaw: float) -> _Pose:
    cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    rot = np.array([  # SDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])
    return _Pose(rot, np.array([x, y, z], dtype=float))


_IDENTITY = _pose_from_xyzrpy(0, 0, 0, 0, 0, 0)


class _Reader:
    """Walks one parsed SDF file; collects shapes and the names of models it cannot represent."""

    def __init__(self, path: Path, plugins: Path | None = None) -> None:
        self.path = path
        self.plugins = plugins
        self.shapes: list[Shape] = []
        self.moving: list[DynamicObstacle] = []  # models a plugin moves
        self.unsupported: dict[str, str] = {}  # model name -> reason

    def floats(self, elem: Element, tag: str, count: int) -> list[float]:
        text = (elem.text or "").split()
        try:
            values = [float(v) for v in text]
        except ValueError as err:
            msg = f"expected {count} numbers, got {elem.text!r}"
            raise WorldError(msg, where=self.path, field=tag) from err
        if len(values) != count:
            msg = f"expected {count} numbers, got {elem.text!r}"
            raise WorldError(msg, where=self.path, field=tag)
        if not all(math.isfinite(v) and abs(v) <= MAX_EXTENT_M for v in values):
            msg = f"expected {count} finite numbers within +-{MAX_EXTENT_M:g}, got {elem.text!r}"
            raise WorldError(msg, where=self.path, field=tag)
        return values

    def sizes(self, values: list[float], names: tuple[str, ...], where: str) -> None:
        """Sizes (after scaling) must be positive and at most MAX_EXTENT_M metres."""
        for value, name in zip(values, names, strict=True):
            if not (0.0 < value <= MAX_EXTENT_M):
                msg = f"expected a size in (0, {MAX_EXTENT_M:g}] m, got {value!r}"
                raise WorldError(msg, where=self.path, field=f"{where}/{name}")

    def pose(self, parent: Element, where: str) -> _Pose | None:
        elem = parent.find("pose")
        if elem is None:
            return None
        frame = elem.get("relative_to") or elem.get("frame")
        if frame:
            msg = f"expected a pose relative to its parent, got relative_to/frame={frame!r}"
            raise WorldError(msg, where=self.path, field=f"{where}/pose")
        return _pose_from_xyzrpy(*self.floats(elem, f"{where}/pose", 6))

    def scale(self, state: Element | None, where: str) -> tuple[float, float, float]:
        elem = None if state is None else state.find("scale")
        if elem is None:
            return (1.0, 1.0, 1.0)
        sx, sy, sz = self.floats(elem, f"{where}/scale", 3)
        return (sx, sy, sz)

    def model(self, model: Element, prefix: str, parent: _Pose, parent_static: bool,
              states: dict[str, Element]) -> None:
        name = prefix + model.get("name", "")
        if model.find("plugin") is not None:
            animated = read_animated_model(self, model, name)
            if animated is not None:
                self.moving.append(animated)
            return
        state = states.get(name)
        static = parent_static or _flag(model, "static")
        model_pose = (self.pose(state, f"state/model[{name}]") if state is not None else None)
        if model_pose is None:
            model_pose = parent * (self.pose(model, f"model[{name}]") or _IDENTITY)
        scale = self.scale(state, f"state/model[{name}]")
        link_states = {} if state is None else {s.get("name", ""): s for s in state.findall("link")}
        for link in model.findall("link"):
            link_name = link.get("name", "")
            link_state = link_states.get(link_name)
            link_pose = None
            if link_state is not None:  # Gazebo stores link state poses in the world frame
                link_pose = self.pose(link_state, f"state/model[{name}]/link[{link_name}]")
            if link_pose is None:
                link_pose = model_pose * (self.pose(link, f"model[{name}]/link") or _IDENTITY)
            for collision in link.findall("collision"):
                self.collision(collision, name, link_name, link_pose, static, scale)
        for nested in model.findall("model"):
            self.model(nested, f"{name}::", model_pose, static, states)

    def collision(self, collision: Element, model: str, link: str, link_pose: _Pose,
                  static: bool, scale: tuple[float, float, float]) -> None:
        label = f"{link}::{collision.get('name', '')}"
        where = f"model[{model}]/{label}"
        pose = link_pose * (self.pose(collision, where) or _IDENTITY)
        geometry = collision.find("geometry")
        kinds = [] if geometry is None else [child.tag for child in geometry]
        if "plane" in kinds:
            return  # the ground plane: the LiDAR plane never meets it
        if "box" in kinds and geometry is not None:
            sx, sy, sz = self.floats(_child(geometry, "box", "size"), f"{where}/box/size", 3)
            self.sizes([sx * scale[0], sy * scale[1], sz * scale[2]],
                       ("box/size[x]", "box/size[y]", "box/size[z]"), where)
            shape: Shape = Box(model, float(pose.pos[0]), float(pose.pos[1]), pose.yaw,
                               sx * scale[0], sy * scale[1], sz * scale[2],
                               z=float(pose.pos[2]), static=static, name=label)
        elif "cylinder" in kinds and geometry is not None:
            cyl = geometry.find("cylinder")
            assert cyl is not None
            radius = self.floats(_child(cyl, None, "radius"), f"{where}/cylinder/radius", 1)[0]
            length = self.floats(_child(cyl, None, "length"), f"{where}/cylinder/length", 1)[0]
            self.sizes([radius * max(scale[0], scale[1]), length * scale[2]],
                       ("cylinder/radius", "cylinder/length"), where)
            # Gazebo's CylinderShape::SetScale scales the radius by max(sx, sy).
            shape = Cylinder(model, float(pose.pos[0]), float(pose.pos[1]),
                             radius * max(scale[0], scale[1]), length * scale[2],
                             z=float(pose.pos[2]), static=static, name=label)
        else:
            self.unsupported.setdefault(model, f"{'/'.join(kinds) or 'no'} geometry")
            return
        if pose.tilt > _MAX_TILT:
            self.unsupported.setdefault(model, f"tilted by {pose.tilt:.3f} rad")
            return
        self.shapes.append(shape)


def _flag(elem: Element, tag: str) -> bool:
    child = elem.find(tag)
    return child is not None and (child.text or "").strip().lower() in ("1", "true")


def _child(parent: Element, tag: str | None, leaf: str) -> Element:
    node = parent if tag is None else parent.find(tag)
    found = None if node is None else node.find(leaf)
    if found is None:
        return Element(leaf)  # empty text: floats() reports the missing field
    return found


def _tolerated(data: bytes) -> bytes:
    """The world's bytes with the one malformation Gazebo accepts repaired: ``<pose frame=>``.

    TinyXML, which Gazebo's sdformat parses with, reads an attribute's unquoted value up to the
    tag's end, here the empty string; ``frame=""`` is that, in XML. Nothing else is changed.
    """
    return _UNQUOTED_FRAME.sub(b'<pose frame="">', data)


def load_world(path: str | Path, *, skip_unsupported: bool = False,
               plugins: str | Path | None = None) -> World:
    """Read the box and cylinder collision shapes of a Gazebo ``.world`` (SDF) file.

    Args:
        path: the world file.
        skip_unsupported: drop models with mesh/sphere/... geometry, tilted shapes,
            ``<include>``d database models and (without ``plugins``) plugin-moved models with a
            warning instead of failing.
        plugins: the folder of the model plugins the world names (DynaBARN's
            ``easylibobs_<k>.so``): their models load as moving obstacles (``World.actors``).

    Returns:
        The world, named after the file stem, with bounds = bounding box of the obstacles.

    Raises:
        WorldError: missing or malformed file, unsupported models (all of them are named), or a
            plugin that is missing or not a keyframe animation (naming the model and the file).
    """
    source = Path(path)
    try:  # read first, never through the parser's open(): a FIFO would block it for good
        root = SafeET.fromstring(_tolerated(read_regular_bytes(source, limit=MAX_WORLD_BYTES)))
    except FileNotFoundError as err:
        msg = "expected an existing SDF world file, got no such file"
        raise WorldError(msg, where=source) from err
    except NotRegularFileError as err:
        raise WorldError(str(err).removeprefix(f"{source}: "), where=source) from err
    except defusedxml.DefusedXmlException as err:  # DTD entities, external references (XXE)
        msg = (f"expected SDF XML without DTD entities or external references, got "
               f"{type(err).__name__} ({err}); refused for safety")
        raise WorldError(msg, where=source) from err
    except (ParseError, OSError) as err:
        msg = f"expected well-formed SDF XML, got {err}"
        raise WorldError(msg, where=source) from err
    world = root.find("world") if root.tag == "sdf" else None
    if world is None:
        msg = f"expected <sdf><world>, got <{root.tag}>"
        raise WorldError(msg, where=source, field="world")
    states: dict[str, Element] = {}
    for state in world.findall("state"):
        states.update({m.get("name", ""): m for m in state.findall("model")})
    reader = _Reader(source, None if plugins is None else Path(plugins))
    for model in world.findall("model"):
        reader.model(model, "", _IDENTITY, False, states)
    for include in world.findall("include"):
        uri = (include.findtext("uri") or "").strip()
        if uri not in STOCK_INCLUDES:
            reader.unsupported[(include.findtext("name") or uri).strip()] = f"<include> of {uri}"
    actors = tuple(a for a in (read_actor(reader, actor) for actor in world.findall("actor"))
                   if a is not None) + tuple(reader.moving)
    if reader.unsupported:
        listing = ", ".join(f"{name} ({why})" for name, why in sorted(reader.unsupported.items()))
        msg = (f"expected box/cylinder/plane primitives, got unsupported models: {listing}")
        if any(why.startswith("moved by plugin") for why in reader.unsupported.values()):
            msg += " (models a plugin moves need the plugins' folder: plugins=DIR, --plugins DIR)"
        if not skip_unsupported:
            raise WorldError(msg, where=source, field="model")
        warnings.warn(f"{source}: skipping {len(reader.unsupported)} models: {listing}",
                      stacklevel=2)
        _LOG.warning("%s: skipped unsupported models: %s", source, listing)
    boxes = tuple(s for s in reader.shapes if isinstance(s, Box))
    cylinders = tuple(s for s in reader.shapes if isinstance(s, Cylinder))
    return World(source.stem, boxes=boxes, cylinders=cylinders, source=source, actors=actors)


def _moving_shape(reader: _Reader, elem: Element, where: str) -> dict[str, Any] | None:
    """The one box or cylinder collision of a moving body, as DynamicObstacle keywords.

    Returns None (recorded in ``reader.unsupported``) for other geometry or several collisions.

    Raises:
        WorldError: a collision off the body's origin, or a bad size.
    """
    collisions = [(link, c) for link in elem.findall("link") for c in link.findall("collision")]
    geometries = [c.find("geometry") for _, c in collisions]
    kinds = [child.tag for g in geometries if g is not None for child in g]
    if len(collisions) != 1 or kinds not in (["box"], ["cylinder"]):
        got = "/".join(kinds) if kinds else ("no collision" if not collisions else "no geometry")
        if len(collisions) > 1:
            got = f"{len(collisions)} collisions"
        reader.unsupported.setdefault(
            f"{where}", f"expected one box or cylinder collision, got {got}")
        return None
    link, collision = collisions[0]
    cwhere = f"{where}/link[{link.get('name', '')}]/collision"
    for part, label in ((link, f"{where}/link"), (collision, cwhere)):
        offset = reader.pose(part, label)
        if offset is not None and (float(np.abs(offset.pos[:2]).max()) > 1e-9 or
                                   abs(offset.yaw) > 1e-9):
            msg = "expected the collision at the body's origin (pose 0 0 z 0 0 0)"
            raise WorldError(msg, where=reader.path, field=f"{label}/pose")
    geometry = collision.find("geometry")
    assert geometry is not None
    if kinds == ["box"]:
        sx, sy, sz = reader.floats(_child(geometry, "box", "size"), f"{cwhere}/box/size", 3)
        reader.sizes([sx, sy, sz], ("box/size[x]", "box/size[y]", "box/size[z]"), cwhere)
        return {"shape": "box", "size_x": sx, "size_y": sy, "height": sz}
    cyl = geometry.find("cylinder")
    assert cyl is not None
    radius = reader.floats(_child(cyl, None, "radius"), f"{cwhere}/cylinder/radius", 1)[0]
    length = reader.floats(_child(cyl, None, "length"), f"{cwhere}/cylinder/length", 1)[0]
    reader.sizes([radius, length], ("cylinder/radius", "cylinder/length"), cwhere)
    return {"shape": "cylinder", "radius": radius, "height": length}


def read_actor(reader: _Reader, actor: Element) -> DynamicObstacle | None:
    """An SDF ``<actor>`` with a ``<script><trajectory>`` -> a ``waypoints`` DynamicObstacle.

    Gazebo's form: one link with one box or cylinder collision at the actor's origin, and a
    script whose waypoints (time, pose) are world poses, linearly interpolated; ``<loop>``
    (default true) and ``<delay_start>`` (default 0) are honoured. Returns None for an actor with
    unsupported geometry (recorded in ``reader.unsupported``, so load_world fails or, with
    ``skip_unsupported``, warns); a malformed script is always an error.

    Raises:
        WorldError: no script, no or several trajectories, no waypoints, non-increasing times,
            several collisions, a collision off the actor's origin, auto_start false.
    """
    name = actor.get("name", "")
    where = f"actor[{name}]"
    path = reader.path
    shape = _moving_shape(reader, actor, where)
    if shape is None:
        return None
    script = actor.find("script")
    if script is None:
        msg = "expected <script><trajectory> waypoints (a moving obstacle), got no <script>"
        raise WorldError(msg, where=path, field=f"{where}/script")
    if (script.findtext("auto_start") or "true").strip().lower() in ("0", "false"):
        msg = "expected auto_start true (the trajectory starts with the episode), got false"
        raise WorldError(msg, where=path, field=f"{where}/script/auto_start")
    trajectories = script.findall("trajectory")
    if len(trajectories) != 1:
        msg = f"expected one <trajectory>, got {len(trajectories)}"
        raise WorldError(msg, where=path, field=f"{where}/script/trajectory")
    points = trajectories[0].findall("waypoint")
    if not points:
        msg = "expected at least one <waypoint>, got none"
        raise WorldError(msg, where=path, field=f"{where}/script/trajectory/waypoint")
    waypoints: list[tuple[float, float, float, float]] = []
    for i, point in enumerate(points):
        field = f"{where}/script/trajectory/waypoint[{i}]"
        time_elem = point.find("time")
        pose_elem = point.find("pose")
        if time_elem is None or pose_elem is None:
            msg = "expected <time> and <pose>, got " + ("no <time>" if time_elem is None
                                                        else "no <pose>")
            raise WorldError(msg, where=path, field=field)
        t = reader.floats(time_elem, f"{field}/time", 1)[0]
        if waypoints and t <= waypoints[-1][0]:
            msg = f"expected increasing times, got {t!r} after {waypoints[-1][0]!r}"
            raise WorldError(msg, where=path, field=f"{field}/time")
        pose = _pose_from_xyzrpy(*reader.floats(pose_elem, f"{field}/pose", 6))
        waypoints.append((t, float(pose.pos[0]), float(pose.pos[1]), pose.yaw))
    loop = (script.findtext("loop") or "true").strip().lower() not in ("0", "false")
    delay_elem = script.find("delay_start")
    delay = 0.0 if delay_elem is None else reader.floats(delay_elem,
                                                          f"{where}/script/delay_start", 1)[0]
    try:
        return DynamicObstacle(name, motion="waypoints", waypoints=tuple(waypoints), loop=loop,
                               delay_start=delay, **shape)
    except ConfigError as err:  # e.g. a negative delay_start
        raise WorldError(str(err), where=path, field=where) from err


def read_animated_model(reader: _Reader, model: Element, name: str) -> DynamicObstacle | None:
    """A model whose one ``<plugin>`` animates it (DynaBARN) -> a ``keyframes`` DynamicObstacle.

    Gazebo's ``Entity::UpdateAnimation`` sets the model's world pose to the animation's pose
    every step, so the model's ``<pose>`` (and static flag) no longer matter, only its one box
    or cylinder collision. Returns None, recorded as unsupported, without ``reader.plugins``.

    Raises:
        WorldError: several plugins, a file name with directories, or a plugin that is missing
            or not a keyframe animation: one line naming the world, the model and the plugin.
    """
    where = f"model[{name}]"
    elems = model.findall("plugin")
    filename = elems[0].get("filename", "")
    if len(elems) != 1 or not filename or Path(filename).name != filename:
        got = f"{len(elems)} plugins" if len(elems) != 1 else f"filename={filename!r}"
        msg = f"expected one <plugin filename='NAME.so'> (a file name, no folders), got {got}"
        raise WorldError(msg, where=reader.path, field=f"{where}/plugin")
    if reader.plugins is None:
        reader.unsupported.setdefault(name, f"moved by plugin {filename}")
        return None
    shape = _moving_shape(reader, model, where)
    if shape is None:
        return None
    plugin = reader.plugins / filename
    try:
        animation = read_plugin(plugin)
        return DynamicObstacle(
            name, motion="keyframes", loop=animation.loop, length=animation.length,
            waypoints=tuple((k.time, k.x, k.y, 0.0) for k in animation.keyframes), **shape)
    except (WorldError, ConfigError) as err:
        msg = f"plugin {plugin}: {err.message}"
        raise WorldError(msg, where=reader.path, field=where) from err


_HEADER = """<?xml version="1.0"?>
<sdf version="1.6">
  <world name="default">
    {sun}
    {ground}
    <physics name="default_physics" default="0" type="ode">
      <max_step_size>0.001</max_step_size>
      <real_time_factor>1</real_time_factor>
      <real_time_update_rate>1000</real_time_update_rate>
    </physics>
"""


def world_to_sdf(world: World) -> str:
    """SDF 1.6 text that Gazebo loads and :func:`load_world` reads back into an equal World.

    Shapes that share a model name become one model, placed at its first shape's pose; each shape
    keeps its ``link::collision`` name (``link::collision_<i>`` if it has none).
    """
    models: dict[str, list[Shape]] = {}
    for shape in world.shapes:
        models.setdefault(shape.model, []).append(shape)
    parts = [_HEADER.format(sun=_SUN, ground=_GROUND)]
    for name, shapes in models.items():
        parts.append(_model_sdf(name, shapes))
    parts.extend(actor_sdf(actor) for actor in world.actors)
    parts.append("  </world>\n</sdf>\n")
    return "".join(parts)


def actor_sdf(actor: DynamicObstacle) -> str:
    """A ``waypoints`` obstacle as Gazebo's ``<actor>`` (what :func:`read_actor` reads back).

    Raises:
        WorldError: a motion or presence windows an SDF script cannot express (``bounce``,
            ``random_walk`` and windows are drawn by the env, not stored in world files).
    """
    where = f"actor[{actor.name}]"
    if actor.motion != "waypoints":
        msg = f"expected motion 'waypoints' (the only one an SDF script has), got {actor.motion!r}"
        raise WorldError(msg, where="world_to_sdf", field=f"{where}/motion")
    if actor.windows:
        msg = "expected no presence windows (an SDF actor is always there), got some"
        raise WorldError(msg, where="world_to_sdf", field=f"{where}/windows")
    z = 0.5 * actor.height
    if actor.shape == "box":
        geom = (f"<box><size>{_num(actor.size_x)} {_num(actor.size_y)} {_num(actor.height)}"
                "</size></box>")
    else:
        geom = (f"<cylinder><radius>{_num(actor.radius)}</radius>"
                f"<length>{_num(actor.height)}</length></cylinder>")
    points = "".join(
        f"          <waypoint><time>{_num(t)}</time>"
        f"<pose>{_num(x)} {_num(y)} {_num(z)} 0 0 {_num(yaw)}</pose></waypoint>\n"
        for t, x, y, yaw in actor.waypoints)
    _, x0, y0, yaw0 = actor.waypoints[0]
    return (f"    <actor name={quoteattr(actor.name)}>\n"
            f"      <pose>{_num(x0)} {_num(y0)} {_num(z)} 0 0 {_num(yaw0)}</pose>\n"
            "      <link name=\"link\">\n"
            f"        <collision name=\"collision\"><geometry>{geom}</geometry></collision>\n"
            f"        <visual name=\"visual\"><geometry>{geom}</geometry>{_MATERIAL}</visual>\n"
            "      </link>\n"
            "      <script>\n"
            f"        <loop>{'true' if actor.loop else 'false'}</loop>\n"
            f"        <delay_start>{_num(actor.delay_start)}</delay_start>\n"
            "        <auto_start>true</auto_start>\n"
            "        <trajectory id=\"0\" type=\"linear\">\n"
            f"{points}"
            "        </trajectory>\n"
            "      </script>\n"
            "    </actor>\n")


def save_world(world: World, path: str | Path) -> None:
    """Write ``world_to_sdf(world)`` atomically to ``path``."""
    atomic_write_text(path, world_to_sdf(world))


def _num(value: float) -> str:
    return repr(float(value)) if value != 0 else "0"


def _shape_pose(shape: Shape) -> tuple[float, float, float, float]:
    return (shape.x, shape.y, shape.z, shape.yaw if isinstance(shape, Box) else 0.0)


def _model_sdf(name: str, shapes: Iterable[Shape]) -> str:
    shapes = list(shapes)
    mx, my, mz, myaw = _shape_pose(shapes[0])
    static = all(s.static for s in shapes)
    links: dict[str, list[str]] = {}
    for index, shape in enumerate(shapes):
        link, _, collision = (shape.name or f"link::collision_{index}").partition("::")
        x, y, z, yaw = _shape_pose(shape)
        c, s = math.cos(myaw), math.sin(myaw)  # pose relative to the model frame
        rx, ry = c * (x - mx) + s * (y - my), -s * (x - mx) + c * (y - my)
        pose = f"{_num(rx)} {_num(ry)} {_num(z - mz)} 0 0 {_num(yaw - myaw)}"
        if isinstance(shape, Box):
            size = " ".join(_num(v) for v in (shape.size_x, shape.size_y, shape.size_z))
            geom = f"<box><size>{size}</size></box>"
        else:
            geom = (f"<cylinder><radius>{_num(shape.radius)}</radius>"
                    f"<length>{_num(shape.length)}</length></cylinder>")
        links.setdefault(link, []).append(
            f"        <collision name={quoteattr(collision)}><pose>{pose}</pose>"
            f"<geometry>{geom}</geometry></collision>\n"
            f"        <visual name={quoteattr(collision + '_visual')}><pose>{pose}</pose>"
            f"<geometry>{geom}</geometry>{_MATERIAL}</visual>\n")
    inertial = "" if static else "        <inertial><mass>1</mass></inertial>\n"
    body = "".join(f"      <link name={quoteattr(link)}>\n{inertial}{''.join(items)}      </link>\n"
                   for link, items in links.items())
    return (f"    <model name={quoteattr(name)}>\n      <static>{int(static)}</static>\n"
            f"      <pose>{_num(mx)} {_num(my)} {_num(mz)} 0 0 {_num(myaw)}</pose>\n{body}"
            "    </model>\n")


_MATERIAL = ("<material><script><uri>file://media/materials/scripts/gazebo.material</uri>"
             "<name>Gazebo/Grey</name></script></material>")
_SUN = """<light name="sun" type="directional">
      <cast_shadows>1</cast_shadows>
      <pose>0 0 10 0 0 0</pose>
      <diffuse>0.8 0.8 0.8 1</diffuse>
      <specular>0.1 0.1 0.1 1</specular>
      <direction>-0.5 0.5 -1</direction>
    </light>"""
_GROUND = """<model name="ground_plane">
      <static>1</static>
      <link name="link">
        <collision name="collision">
          <geometry><plane><normal>0 0 1</normal><size>100 100</size></plane></geometry>
          <surface><friction><ode><mu>100</mu><mu2>50</mu2></ode></friction></surface>
        </collision>
        <visual name="visual">
          <cast_shadows>0</cast_shadows>
          <geometry><plane><normal>0 0 1</normal><size>100 100</size></plane></geometry>
          <material><script><uri>file://media/materials/scripts/gazebo.material</uri>
            <name>Gazebo/Grey</name></script></material>
        </visual>
      </link>
    </model>"""
