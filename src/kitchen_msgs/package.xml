<?xml version="1.0"?>
<package format="2">
  <name>kitchen_msgs</name>
  <version>0.1.0</version>
  <description>Messages of the kitchen perception and action-intention pipeline: planes, surfaces, objects, events and action states.</description>
  <maintainer email="kitchen@example.org">Kitchen assistance team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
