"""ROS 1 bags of evaluation runs, as plain I/O: a rosbags-based recorder and a reader.

``recorder.BagRecorder`` writes one bag per run (what Gazebo + jackal_helper + move_base would
publish); ``reader.read_bag`` reads a run back as plain arrays. Neither knows what a run scores:
measuring is ``evaluation``'s job, so this package imports nothing above ``sim/``.
"""

__all__ = ["reader", "recorder"]
