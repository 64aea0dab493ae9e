<?xml version="1.0"?>
<package format="2">
  <name>kitchen_bringup</name>
  <version>0.1.0</version>
  <description>The whole kitchen assistance system: kitchen.launch, per-site configuration, rviz view, the demo monitor and deployment (Docker).</description>
  <maintainer email="kitchen@example.org">Kitchen assistance team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>a2sn</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>kitchen_dispatcher</exec_depend>
  <exec_depend>kitchen_msgs</exec_depend>
  <exec_depend>kitchen_perception</exec_depend>
  <exec_depend>kitchen_recognition</exec_depend>
  <exec_depend>kitchen_rgbd</exec_depend>
  <exec_depend>kitchen_sim</exec_depend>
  <exec_depend>nodelet</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rosnode</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <test_depend>dynamic_reconfigure</test_depend>
  <test_depend>kitchen_diagnostics</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>rospkg</test_depend>
  <test_depend>std_srvs</test_depend>
</package>
