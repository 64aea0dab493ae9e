cmake_minimum_required(VERSION 3.10)
project(kitchen_dispatcher)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS geometry_msgs kitchen_diagnostics kitchen_msgs message_filters nav_msgs roscpp sensor_msgs std_msgs tf2_eigen tf2_ros visualization_msgs)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS geometry_msgs kitchen_diagnostics kitchen_msgs message_filters nav_msgs roscpp sensor_msgs std_msgs tf2_eigen tf2_ros visualization_msgs
  DEPENDS EIGEN3
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# Fusion, occupancy, camera liveness, input checks and cloud merging without roscpp: unit-tested without a roscore.
add_library(${PROJECT_NAME} src/camera_watchdog.cpp src/cloud_merge.cpp src/input_check.cpp src/object_fusion.cpp src/table_occupancy.cpp)

add_executable(dispatcher src/dispatcher_node.cpp)
target_link_libraries(dispatcher ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(dispatcher ${catkin_EXPORTED_TARGETS})

install(TARGETS dispatcher ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_${PROJECT_NAME} test/test_object_fusion.cpp test/test_table_occupancy.cpp test/test_camera_watchdog.cpp test/test_cloud_merge.cpp
    test/test_input_check.cpp)
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME} GTest::gtest_main)
  find_package(rostest REQUIRED)
  add_rostest(test/dispatcher_dropout.test)
  add_rostest(test/bad_input.test)
endif()
