import pytest
from torch.utils.tensorboard import SummaryWriter

from ros_jackal_ext.cli import main
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.sim.geometry import Bounds, Box, World
from ros_jackal_ext.training.difficulty import world_difficulty

ARENA = Bounds(-8.0, -8.0, 8.0, 8.0)


def arena(*inner: Box) -> World:
    """A 16 x 16 m arena (walls just outside ARENA) with the given interior boxes."""
    ring = (Box("n", 0.0, 8.1, 0.0, 16.4, 0.2), Box("s", 0.0, -8.1, 0.0, 16.4, 0.2),
            Box("e", 8.1, 0.0, 0.0, 0.2, 16.4), Box("w", -8.1, 0.0, 0.0, 0.2, 16.4))
    return World("arena", boxes=ring + inner, bounds=ARENA)


def test_open_arena_needs_no_detour():
    row = world_difficulty(arena(), EnvConfig(), tasks=30, seed=0)
    assert row.tasks == 30
    assert row.detour_mean == pytest.approx(1.0)
    assert row.detour_p90 == pytest.approx(1.0)
    assert row.blocked == 0.0
    assert row.clutter == 0.0  # 1.7 m clearance keeps the 1 m band off the walls


def test_long_wall_forces_detours():
    # an N-S wall from the south wall to y = 6 leaves a 2 m gap in the north
    wall = Box("wall", 0.0, -1.0, 0.0, 0.2, 14.0)
    open_row = world_difficulty(arena(), EnvConfig(), tasks=60, seed=1)
    walled = world_difficulty(arena(wall), EnvConfig(), tasks=60, seed=1)
    assert walled.blocked > 0.3  # most 8-11 m pairs straddle the wall
    assert walled.detour_mean > open_row.detour_mean + 0.1
    assert walled.detour_p90 >= walled.detour_mean
    assert walled.clutter > 0.0  # the path hugs the wall's end


def test_clutter_counts_a_cylinder_field_without_detour():
    from ros_jackal_ext.sim.geometry import Cylinder

    # a sparse lattice: 0.1 m posts every 4 m, gaps wide enough to pass straight through
    posts = tuple(Cylinder(f"c{i}_{j}", float(x), float(y), 0.1)
                  for i, x in enumerate(range(-4, 5, 4)) for j, y in enumerate(range(-4, 5, 4)))
    field = World("field", boxes=arena().boxes, cylinders=posts, bounds=ARENA)
    row = world_difficulty(field, EnvConfig(), tasks=30, seed=2)
    assert row.clutter > 0.0
    assert row.blocked < 0.5


def test_same_seed_same_numbers():
    wall = Box("wall", 0.0, -1.0, 0.0, 0.2, 14.0)
    a = world_difficulty(arena(wall), EnvConfig(), tasks=20, seed=5)
    b = world_difficulty(arena(wall), EnvConfig(), tasks=20, seed=5)
    c = world_difficulty(arena(wall), EnvConfig(), tasks=20, seed=6)
    assert a == b
    assert a != c


def test_difficulty_command_with_training_success(tmp_path, capsys):
    logdir = tmp_path / "logs"
    writer = SummaryWriter(str(logdir))
    for step, value in enumerate((0.1, 0.2, 0.3, 0.4, 0.5, 0.6)):
        writer.add_scalar("world_0.world/Success", value, step)
        writer.add_scalar("world_7.world/Success", 1.0 - value, step)
    writer.close()
    png = tmp_path / "difficulty.png"
    assert main(["difficulty", "world_0", "world_7", "--tasks", "10", "--logdir", str(logdir),
                 "-o", str(png)]) == 0
    lines = capsys.readouterr().out.splitlines()
    row = {line.split()[0]: line.split()[1:] for line in lines[1:3]}
    assert float(row["world_0"][4]) == pytest.approx(0.4)  # mean of the last 5 logs
    assert float(row["world_7"][4]) == pytest.approx(0.6)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_difficulty_command_needs_worlds_and_a_logdir_for_the_figure(tmp_path, capsys):
    assert main(["difficulty"]) == 2
    assert "difficulty: worlds: expected WORLD arguments" in capsys.readouterr().err
    assert main(["difficulty", "world_0", "-o", str(tmp_path / "x.png")]) == 2
    assert "--output: expected --logdir" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()
