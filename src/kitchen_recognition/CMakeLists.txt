cmake_minimum_required(VERSION 3.10)
project(kitchen_recognition)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  dynamic_reconfigure
  kitchen_diagnostics
  kitchen_msgs
  kitchen_perception
  kitchen_rgbd
  nodelet
  pcl_conversions
  pcl_ros
  pluginlib
  rosbag
  roscpp
  roslib
  sensor_msgs
  std_srvs
  tf2
  tf2_eigen
  tf2_msgs
  tf2_ros
)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml)
find_package(PCL REQUIRED COMPONENTS common io)

generate_dynamic_reconfigure_options(cfg/ObjectRecognition.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS dynamic_reconfigure kitchen_diagnostics kitchen_msgs nodelet roscpp sensor_msgs std_srvs
  DEPENDS EIGEN3 OpenCV PCL
)

include_directories(include SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

# ROS-free library: descriptors, classifiers, recogniser, dataset reading, evaluation. It
# reads PCD files with kitchen_perception's checked loader (its ROS-free library alone).
add_library(${PROJECT_NAME}
  src/lib/captured_view.cpp
  src/lib/classifiers.cpp
  src/lib/dataset.cpp
  src/lib/evaluation.cpp
  src/lib/features.cpp
  src/lib/model_file.cpp
  src/lib/object_view.cpp
  src/lib/recogniser.cpp
  src/lib/segment_labelling.cpp
  src/lib/temporal_smoothing.cpp
)
target_link_libraries(${PROJECT_NAME} ${kitchen_perception_LIBRARY} ${OpenCV_LIBRARIES} ${PCL_LIBRARIES})

# Command-line tools (no ROS master needed), with kitchen_perception's option parser and
# JSON writer. The bag reader runs kitchen_perception's segmentation on simulator bags
# (rosbag API, no roscore).
add_library(${PROJECT_NAME}_tools STATIC
  src/tools/bag_segments.cpp
  src/tools/recognition_tally.cpp
  src/tools/tool_common.cpp
)
target_link_libraries(${PROJECT_NAME}_tools ${PROJECT_NAME} ${kitchen_perception_TOOLS_LIBRARY} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_tools ${catkin_EXPORTED_TARGETS})
foreach(tool bench_recognition check_model evaluate_recognition train_recogniser)
  add_executable(${tool} src/tools/${tool}.cpp)
  target_link_libraries(${tool} ${PROJECT_NAME}_tools ${PROJECT_NAME})
endforeach()
# Teaching an object: a bag or a running camera (a small roscpp subscriber) -> captured views.
add_executable(capture_object src/tools/capture_object.cpp src/tools/live_camera.cpp)
target_link_libraries(capture_object ${PROJECT_NAME}_tools ${PROJECT_NAME} ${catkin_LIBRARIES})

# The nodelet: a thin ROS wrapper around Recogniser.
add_library(${PROJECT_NAME}_nodelet src/nodelet/object_recognition_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_nodelet LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS bench_recognition capture_object check_model evaluate_recognition train_recogniser
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The library on synthetic ray-cast objects (no ROS).
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_features.cpp
    test/test_classifiers.cpp
    test/test_recogniser.cpp
    test/test_segment_labelling.cpp
  )
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME} GTest::gtest_main)

  # The bag tools' steps, and the tools on the committed test_bags/static_3cam.bag (~30 s of
  # CPU, ICP frames dominate).
  catkin_add_gtest(test_bag_tools test/test_bag_tools.cpp TIMEOUT 600)
  target_link_libraries(test_bag_tools ${PROJECT_NAME}_tools GTest::gtest_main)
  add_dependencies(test_bag_tools evaluate_recognition train_recogniser)
  target_compile_definitions(test_bag_tools PRIVATE
    KITCHEN_WORKSPACE_DIR="${PROJECT_SOURCE_DIR}/../.."
    KITCHEN_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    EVALUATE_RECOGNITION="$<TARGET_FILE:evaluate_recognition>"
    TRAIN_RECOGNISER="$<TARGET_FILE:train_recogniser>")
  find_package(rostest REQUIRED)
  add_rostest(test/object_recognition.test DEPENDENCIES ${PROJECT_NAME}_nodelet)
  add_rostest(test/bad_input.test DEPENDENCIES ${PROJECT_NAME}_nodelet)
  add_rostest(test/lazy_subscription.test DEPENDENCIES ${PROJECT_NAME}_nodelet)
  add_rostest(test/reload.test DEPENDENCIES ${PROJECT_NAME}_nodelet)
endif()
