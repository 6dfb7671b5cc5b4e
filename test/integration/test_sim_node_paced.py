"""``sim.launch paced:=true real_time_factor:=10``: a clock that never outruns its controller.

The paced sim holds /clock at every 0.2 s boundary until a /cmd_vel arrives (at most
``~paced_wait`` of wall time): a controller that answers at once gets (nearly) the factor, a slow
one gets every command applied for its whole period, and with none the clock still advances.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

import pytest
import rospy
from geometry_msgs.msg import Twist
from rosgraph_msgs.msg import Clock
from rosutil import wait_for_service, wait_until
from std_srvs.srv import Empty

from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.ros import msgs

pytestmark = pytest.mark.ros

PERIOD = 0.2
PACED_WAIT = 0.5


@pytest.fixture(scope="module")
def node(launch):
    # (0, 0) heading +y: 5 m free ahead in world_3
    launch("sim.launch", world="world_3", x=0.0, y=0.0, yaw=math.pi / 2, real_time_factor=10,
           paced="true", paced_wait=PACED_WAIT)
    wait_for_service("/gazebo/get_model_state")
    return "/sim_node"


def model_state() -> tuple[float, float]:
    """(y of the ground truth, its stamp in sim seconds)."""
    answer = rospy.ServiceProxy("/gazebo/get_model_state", msgs.GetModelState)("jackal", "world")
    assert answer.success
    return answer.pose.position.y, answer.header.stamp.to_sec()


class Controller:
    """Publishes ``command`` ``delay`` wall seconds after /clock reaches each boundary."""

    def __init__(self, delay: float, command: tuple[float, float]) -> None:
        self.delay, self.command = delay, command
        self._next = 0.0
        self._due = threading.Event()
        self._stop = threading.Event()
        self._pub = rospy.Publisher("/cmd_vel", Twist, queue_size=10)
        assert wait_until(lambda: self._pub.get_num_connections() > 0, 10.0)
        self._sub = rospy.Subscriber("/clock", Clock, self._on_clock, queue_size=100)
        self._thread = threading.Thread(target=self._answer, daemon=True)
        self._thread.start()

    def _on_clock(self, msg: Clock) -> None:
        t = msg.clock.to_sec()
        if t >= self._next - 1e-6:
            self._next = (round(t / PERIOD) + 1) * PERIOD
            self._due.set()

    def _answer(self) -> None:
        while not self._stop.is_set():
            if self._due.wait(0.1):
                self._due.clear()
                self._stop.wait(self.delay)
                self._pub.publish(conv.twist_msg(*self.command))

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5.0)
        self._sub.unregister()
        self._pub.unregister()


@contextmanager
def controlled(delay: float, command: tuple[float, float]) -> Iterator[Controller]:
    """From the spawn, a :class:`Controller` answering every boundary."""
    rospy.ServiceProxy("/gazebo/reset_world", Empty)()
    controller = Controller(delay, command)
    try:
        yield controller
    finally:
        controller.close()


def test_a_prompt_controller_gets_nearly_the_factor(node):
    with controlled(0.0, (0.0, 1.0)):  # turning on the spot: 20 s of sim time hit nothing
        _, t0 = model_state()
        wall0 = time.monotonic()
        threading.Event().wait(2.0)
        _, t1 = model_state()
        ratio = (t1 - t0) / (time.monotonic() - wall0)
    # Loose on purpose (a loaded machine); without answers the clock would make 0.4x.
    assert ratio >= 3.0


def test_a_slow_controller_has_every_command_applied(node):
    """0.3 s of wall time per answer is 3 s of sim time at factor 10: unpaced, every command
    would time out after 0.25 s and the robot would stop and go (under 0.1 m/s on average)."""
    with controlled(0.3, (1.0, 0.0)):
        assert wait_until(lambda: model_state()[0] > 0.3, 20.0)  # under way
        y0, t0 = model_state()
        assert wait_until(lambda: model_state()[1] - t0 >= 2.0, 30.0)
        y1, t1 = model_state()
    assert y1 - y0 == pytest.approx(t1 - t0, rel=0.1)
    assert 2.0 <= t1 - t0 <= 2.0 + 2 * PERIOD


def test_with_no_controller_the_clock_advances_after_each_deadline(node):
    _, t0 = model_state()
    wall0 = time.monotonic()
    assert wait_until(lambda: model_state()[1] - t0 >= 4 * PERIOD, 10 * PACED_WAIT)
    _, t1 = model_state()
    # One period per paced_wait (plus the period's own 20 ms of wall time), far below the factor.
    assert (t1 - t0) / (time.monotonic() - wall0) <= 2 * PERIOD / PACED_WAIT
