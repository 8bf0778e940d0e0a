# The ROS 1 parts (README "ROS 1"), built when Debian's ROS 1 packages are installed
# (`bash tools/setup.sh` installs them; tools/cmake/ros1.cmake finds them).

# turtlebot3_msgs/SensorState (not packaged in Debian), generated from its original .msg by
# gencpp, as catkin would.
set(ODOLAB_ROS_GENERATED ${PROJECT_BINARY_DIR}/generated/ros)
add_custom_command(
  OUTPUT ${ODOLAB_ROS_GENERATED}/turtlebot3_msgs/SensorState.h
  COMMAND ${ODOLAB_ROS_PYTHON} ${ODOLAB_GENCPP} -p turtlebot3_msgs
          -Istd_msgs:${ODOLAB_STD_MSGS_DIR}
          -o ${ODOLAB_ROS_GENERATED}/turtlebot3_msgs -e ${ODOLAB_GENCPP_TEMPLATES}
          ${CMAKE_CURRENT_SOURCE_DIR}/msg/turtlebot3_msgs/SensorState.msg
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/msg/turtlebot3_msgs/SensorState.msg
  COMMENT "gencpp turtlebot3_msgs/SensorState")
add_custom_target(odolab_ros_messages
  DEPENDS ${ODOLAB_ROS_GENERATED}/turtlebot3_msgs/SensorState.h)

# The two files with ROS headers, in C++17 (messages.h says why): librosbag and roscpp.
add_library(odolab_ros_cxx17 bag_file.cc live_node.cc)
set_target_properties(odolab_ros_cxx17 PROPERTIES CXX_STANDARD 17)
add_dependencies(odolab_ros_cxx17 odolab_ros_messages)
target_include_directories(odolab_ros_cxx17 SYSTEM PRIVATE ${ODOLAB_ROS_GENERATED}
                                                        ${ODOLAB_ROS_INCLUDE_DIRS})
target_link_libraries(odolab_ros_cxx17 PRIVATE ${ODOLAB_ROS_LIBRARIES})

add_library(odolab_ros bag_map.cc bag_scans.cc bag_writer.cc firmware_topics.cc live_robot.cc)
target_link_libraries(odolab_ros PUBLIC odolab_lab PUBLIC odolab_ros_cxx17)
