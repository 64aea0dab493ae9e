<?xml version="1.0"?>
<package format="2">
  <name>kitchen_dispatcher</name>
  <version>0.1.0</version>
  <description>Merges the object arrays of the camera pipelines into one world-frame object list, with box and name markers and the table occupancy.</description>
  <maintainer email="kitchen@example.org">Kitchen assistance team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>boost</depend>
  <depend>eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>kitchen_diagnostics</depend>
  <depend>kitchen_msgs</depend>
  <depend>message_filters</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <test_depend>diagnostic_msgs</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
</package>
