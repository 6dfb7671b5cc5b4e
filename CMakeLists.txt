cmake_minimum_required(VERSION 3.0.2)
project(ros_jackal_ext)

find_package(catkin REQUIRED)

catkin_python_setup()

# No messages of its own: Gazebo's model-state types come from gazebo_msgs at run time (an
# exec_depend), the system's or catkin_msgs/gazebo_msgs, which setup.sh builds beside this
# package where none is installed. Python only, so nothing is exported to CMake.
catkin_package()

# Nodes run under the interpreter the workspace was configured with (PYTHON_EXECUTABLE: setup.sh
# passes .venv/bin/python, where numba and torch live), never the first python3 on PATH. Devel
# space gets catkin's relay script (absolute shebang, execs the source), install space a copy
# with its shebang rewritten to that interpreter; catkin_install_python would leave
# "#!/usr/bin/env python3" in place. rosrun and roslaunch prefer the devel-space relay to the
# source they also find (setup.sh keeps catkin_ws/ out of the package's source tree for this).
file(GLOB node_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*)
foreach(script ${node_scripts})
  get_filename_component(name ${script} NAME)
  set(PYTHON_SCRIPT ${script})
  configure_file(${catkin_EXTRAS_DIR}/templates/script.py.in
                 ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}/${name} @ONLY)
  file(READ ${script} body)
  string(REGEX REPLACE "^#![^\n]*\n" "#!${PYTHON_EXECUTABLE}\n" body "${body}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/installspace_scripts/${name} "${body}")
  install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/installspace_scripts/${name}
          DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()
install(DIRECTORY launch worlds configs DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
