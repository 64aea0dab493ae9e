cmake_minimum_required(VERSION 3.10)
project(kitchen_rgbd)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS dynamic_reconfigure kitchen_diagnostics nodelet pluginlib roscpp sensor_msgs)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)

generate_dynamic_reconfigure_options(cfg/DecodeImage.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS dynamic_reconfigure kitchen_diagnostics nodelet pluginlib roscpp sensor_msgs
  DEPENDS OpenCV
)

include_directories(include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free decoding, unit-tested without a roscore.
add_library(${PROJECT_NAME} src/image_codec.cpp)
target_link_libraries(${PROJECT_NAME} ${OpenCV_LIBS})

add_library(${PROJECT_NAME}_nodelets src/decode_image_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_${PROJECT_NAME} test/test_image_codec.cpp)
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME} GTest::gtest_main)
  find_package(rostest REQUIRED)
  add_rostest(test/decode_camera.test DEPENDENCIES ${PROJECT_NAME}_nodelets)
  add_rostest(test/bad_input.test DEPENDENCIES ${PROJECT_NAME}_nodelets)
  add_rostest(test/lazy_subscription.test DEPENDENCIES ${PROJECT_NAME}_nodelets)
endif()
