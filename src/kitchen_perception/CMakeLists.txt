cmake_minimum_required(VERSION 3.13)
project(kitchen_perception)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  dynamic_reconfigure
  geometry_msgs
  kitchen_diagnostics
  kitchen_msgs
  nodelet
  pcl_conversions
  pcl_ros
  pluginlib
  roscpp
  sensor_msgs
  std_msgs
  tf2
  tf2_eigen
  tf2_ros
  visualization_msgs
)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PCL REQUIRED COMPONENTS common io filters sample_consensus search kdtree segmentation registration)

generate_dynamic_reconfigure_options(
  cfg/Calibration.cfg
  cfg/PlaneSegmentation.cfg
  cfg/SurfaceSegmentation.cfg
  cfg/ObjectSegmentation.cfg
)

# The ROS-free library first and the tools' helpers third: cmake/kitchen_perception-extras.cmake
# exports each alone.
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME} ${PROJECT_NAME}_nodelets ${PROJECT_NAME}_tools
  CATKIN_DEPENDS dynamic_reconfigure geometry_msgs kitchen_diagnostics kitchen_msgs nodelet
                 pcl_conversions pcl_ros roscpp sensor_msgs std_msgs tf2_ros visualization_msgs
  DEPENDS EIGEN3 OpenCV PCL
  CFG_EXTRAS ${PROJECT_NAME}-extras.cmake
)

include_directories(include SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

# ROS-free library: one class per stage (include/kitchen_perception/*.h).
add_library(${PROJECT_NAME}
  src/lib/colour_edges.cpp
  src/lib/geometry.cpp
  src/lib/grid_projection.cpp
  src/lib/object_box.cpp
  src/lib/object_segmentation.cpp
  src/lib/part_merging.cpp
  src/lib/pcd_file.cpp
  src/lib/pipeline.cpp
  src/lib/plane_segmentation.cpp
  src/lib/preprocessor.cpp
  src/lib/registrar.cpp
  src/lib/segmentation_score.cpp
  src/lib/surface_segmentation.cpp
  src/lib/synthetic_scene.cpp
  src/lib/top_steps.cpp
)
target_link_libraries(${PROJECT_NAME} ${OpenCV_LIBRARIES} ${PCL_LIBRARIES})

# Thin nodelets over the library, one per stage, sharing StageNodelet.
add_library(${PROJECT_NAME}_nodelets
  src/nodelets/calibration_nodelet.cpp
  src/nodelets/camera_model.cpp
  src/nodelets/conversions.cpp
  src/nodelets/object_segmentation_nodelet.cpp
  src/nodelets/plane_segmentation_nodelet.cpp
  src/nodelets/surface_segmentation_nodelet.cpp
)
add_dependencies(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME} ${catkin_LIBRARIES})

# Command-line tools; all but capture_ground_truth need no ROS master. Their helpers
# (tool_util.h: options, JSON) are the later packages' tools' too.
add_library(${PROJECT_NAME}_tools STATIC src/tools/cloud_overlay.cpp src/tools/tool_util.cpp)
set_target_properties(${PROJECT_NAME}_tools PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(${PROJECT_NAME}_tools ${PROJECT_NAME} ${OpenCV_LIBRARIES} ${PCL_LIBRARIES})
set(TOOLS bench_segmentation capture_ground_truth evaluate_segmentation segment_pcd)
foreach(tool ${TOOLS})
  add_executable(${tool} src/tools/${tool}.cpp)
  target_link_libraries(${tool} ${PROJECT_NAME}_tools)
endforeach()
target_link_libraries(capture_ground_truth ${catkin_LIBRARIES})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_nodelets ${PROJECT_NAME}_tools
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS ${TOOLS} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest binary, one file per class: PCL headers make every file slow to compile.
  catkin_add_gtest(test_${PROJECT_NAME}
    test/main.cpp
    test/test_config_mapping.cpp
    test/test_grid_projection.cpp
    test/test_object_segmentation.cpp
    test/test_part_merging.cpp
    test/test_pipeline_params.cpp
    test/test_plane_segmentation.cpp
    test/test_preprocessor.cpp
    test/test_registrar.cpp
    test/test_segmentation_score.cpp
    test/test_segmentation_steps.cpp
    test/test_surface_segmentation.cpp
    test/test_top_steps.cpp
  )
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME} ${catkin_LIBRARIES})
  add_dependencies(test_${PROJECT_NAME} ${PROJECT_NAME}_gencfg)
  target_compile_definitions(test_${PROJECT_NAME} PRIVATE KITCHEN_PERCEPTION_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

  # cloudFromMsg fuzzed: compiled here with AddressSanitizer so that an out-of-bounds read fails.
  catkin_add_gtest(test_cloud_from_msg test/main.cpp test/test_cloud_from_msg.cpp src/nodelets/conversions.cpp)
  target_compile_options(test_cloud_from_msg PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(test_cloud_from_msg PRIVATE -fsanitize=address,undefined)
  target_link_libraries(test_cloud_from_msg ${PROJECT_NAME} ${catkin_LIBRARIES})

  find_package(rostest REQUIRED)
  # Each camera of the static bag against its site reference cloud (about 40 s each).
  foreach(camera cam1 cam2 cam3)
    add_rostest(test/camera_bag.test ARGS camera:=${camera} DEPENDENCIES ${PROJECT_NAME}_nodelets)
  endforeach()
  # Empty, NaN, unorganized, colourless, oversized, corrupt clouds, unknown frames, stamps going back.
  add_rostest(test/bad_input.test DEPENDENCIES ${PROJECT_NAME}_nodelets)
  # The manager killed: restarted with its stages, objects again.
  add_rostest(test/manager_respawn.test DEPENDENCIES ${PROJECT_NAME}_nodelets)
  # No subscriber of the objects: no stage subscribes its input; one subscriber: all of them do.
  add_rostest(test/lazy_subscription.test DEPENDENCIES ${PROJECT_NAME}_nodelets)
  # A plane found without an up axis faces the camera in tf, as in Pipeline.
  add_rostest(test/plane_viewpoint.test DEPENDENCIES ${PROJECT_NAME}_nodelets)
endif()
