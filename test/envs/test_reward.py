import math

import numpy as np
import pytest

from ros_jackal_ext.envs.reward import Reward, nearest_range

REWARD = Reward(slack=-0.1, goal=2.0, collision=-3.0, success=20.0, failure=-7.0)


def test_slack_and_progress_only_on_an_ordinary_step():
    assert REWARD(0.25, collided=False, success=False, ended=False) == pytest.approx(-0.1 + 0.5)
    assert REWARD(-0.25, collided=False, success=False, ended=False) == pytest.approx(-0.1 - 0.5)


def test_collision_term_is_added_on_a_colliding_step():
    assert REWARD(0.0, collided=True, success=False, ended=False) == pytest.approx(-0.1 - 3.0)


def test_success_term_replaces_failure_when_the_episode_ends_at_the_goal():
    assert REWARD(0.1, collided=False, success=True, ended=True) == pytest.approx(-0.1 + 0.2 + 20)


def test_failure_term_when_the_episode_ends_without_success():
    assert REWARD(0.0, collided=False, success=False, ended=True) == pytest.approx(-0.1 - 7.0)
    assert REWARD(0.0, collided=True, success=False, ended=True) == pytest.approx(-0.1 - 3 - 7)


def test_defaults_are_the_thesis_extended_run():
    assert Reward() == Reward(slack=0.0, goal=1.0, collision=-1.0, success=20.0, failure=0.0)


def test_clearance_term_grows_linearly_inside_its_distance():
    reward = Reward(clearance=-2.0, clearance_distance=0.4)
    assert reward(0.0, False, False, False, nearest=0.5) == 0.0
    assert reward(0.0, False, False, False, nearest=0.4) == 0.0
    assert reward(0.0, False, False, False, nearest=0.3) == pytest.approx(-0.5)
    assert reward(0.0, False, False, False, nearest=0.1) == pytest.approx(-1.5)
    assert reward(0.0, False, False, False, nearest=0.0) == pytest.approx(-2.0)


def test_clearance_term_is_off_by_default_whatever_the_scan():
    assert REWARD(0.25, False, False, False, nearest=0.0) == pytest.approx(-0.1 + 0.5)
    assert Reward()(0.0, False, False, False, nearest=0.01) == 0.0


def test_nearest_range_ignores_dropped_beams():
    scan = np.array([3.0, np.inf, 0.7, np.nan, 1.2], np.float32)
    assert nearest_range(scan) == pytest.approx(0.7)
    assert nearest_range(np.array([np.inf, np.nan], np.float32)) == math.inf
