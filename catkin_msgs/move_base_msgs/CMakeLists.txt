cmake_minimum_required(VERSION 3.0.2)
project(move_base_msgs)

# add_action_files comes from actionlib_msgs: it expands MoveBase.action into the seven
# MoveBase{Action,ActionGoal,ActionResult,ActionFeedback,Goal,Result,Feedback} messages.
find_package(catkin REQUIRED COMPONENTS message_generation actionlib_msgs geometry_msgs)

add_action_files(DIRECTORY action FILES MoveBase.action)
add_message_files(DIRECTORY msg FILES RecoveryStatus.msg)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime actionlib_msgs geometry_msgs)
