<?xml version="1.0"?>
<package format="2">
  <name>kitchen_sim</name>
  <version>0.1.0</version>
  <description>
    Simulated kitchen: Kinect v2 depth cameras (kinect2_bridge topics, ToF noise,
    slightly wrong extrinsics) watching a table where a simulated arm performs the
    kitchen tasks of the A2SN master sequences, with ground truth; bag recorder; the
    labelled views and bags kitchen_recognition's tools train and evaluate on.
  </description>
  <maintainer email="kitchen@example.org">Kitchen assistance team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <exec_depend>kitchen_msgs</exec_depend>
  <!-- the master-sequences format only (a2sn.sequences) -->
  <exec_depend>a2sn</exec_depend>
  <exec_depend>genpy</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosbash</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
