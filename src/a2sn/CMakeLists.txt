cmake_minimum_required(VERSION 3.10)
project(a2sn)

find_package(catkin REQUIRED)

# The a2sn Python module (src/a2sn) is pure Python and ROS-free; see setup.py.
catkin_python_setup()

catkin_package()

catkin_install_python(PROGRAMS scripts/${PROJECT_NAME} scripts/action_recognition
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY config data graphs launch
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/action_recognition_coffee.test)
  add_rostest(test/bad_input.test)
  add_rostest(test/reload.test)
endif()
