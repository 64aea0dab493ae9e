cmake_minimum_required(VERSION 3.10)
project(kitchen_bringup)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/action_text scripts/bench_monitor scripts/demo_monitor scripts/master_watchdog scripts/multihost_monitor scripts/rviz_snapshot scripts/soak_monitor
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/env_loader DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # The whole system on the committed coffee-task bag: names of the table's objects and coffee
  # recognised before the task ends.
  add_rostest(test/whole_system_bag.test)
  # The same on the simulator with cam2 silent for 10 s mid-task.
  add_rostest(test/whole_system_dropout.test)
  # One camera pipeline on a bag that loops: no recognition frame dropped at the loops, the
  # camera pose found on tf at the new run's stamps.
  add_rostest(test/camera_bag_loop.test)
  # The whole system on the coffee bag while the recognisers take a new model and A2SN new
  # graphs (~reload): neither /kitchen/objects nor /kitchen/action pauses.
  add_rostest(test/reload_system.test)
endif()
