cmake_minimum_required(VERSION 3.10)
project(kitchen_sim)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS
  scripts/bench_render
  scripts/centre_error_by_visibility
  scripts/make_recognition_dataset
  scripts/make_segmentation_dataset
  scripts/record
  scripts/render
  scripts/sim_node
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/record_recognition_bags DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Unit tests are plain pytest (test/test_*.py), run by the workspace's scripts/test.
