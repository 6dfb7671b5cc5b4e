# gazebo_msgs/ModelStates, field for field (md5sum 48c080191eb15c41858319b4d8a609c2).
# broadcast all model states in world frame
string[] name                 # model names
geometry_msgs/Pose[] pose     # desired pose in world frame
geometry_msgs/Twist[] twist   # desired twist in world frame
