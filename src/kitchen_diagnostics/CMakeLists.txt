cmake_minimum_required(VERSION 3.10)
project(kitchen_diagnostics)

find_package(catkin REQUIRED COMPONENTS diagnostic_updater dynamic_reconfigure message_filters nodelet roscpp xmlrpcpp)

# kitchen_diagnostics (rospy InputHealth) and kitchen_diagnostics.testing (bad-input builders).
catkin_python_setup()

# Header-only C++: InputHealth, the parameter check and StageNodelet (ROS wrappers) and the
# ROS-free statistics.
catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS diagnostic_updater dynamic_reconfigure message_filters nodelet roscpp xmlrpcpp
)

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_statistics test/test_statistics.cpp)
  target_include_directories(test_statistics PRIVATE include)
endif()
