# Launch files only: nothing to compile. Building it is optional (rospack finds it on
# ROS_PACKAGE_PATH); in a catkin workspace it must not sit beside the challenge's own jackal_helper.
cmake_minimum_required(VERSION 3.0.2)
project(jackal_helper)
find_package(catkin REQUIRED)
catkin_package()
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
