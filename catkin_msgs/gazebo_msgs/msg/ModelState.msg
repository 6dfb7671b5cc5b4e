# Identical to gazebo_msgs/ModelState (same md5sum), so Gazebo clients interoperate.
string model_name
geometry_msgs/Pose pose
geometry_msgs/Twist twist
string reference_frame
