<?xml version="1.0"?>
<package format="2">
  <name>a2sn</name>
  <version>0.1.0</version>
  <description>
    A2SN (Autonomous Activation Spreading State Networks) action intention recognition:
    a ROS-free Python module and the a2sn command-line tool (build, evaluate, plot, bench,
    convert-kscgr), plus the action_recognition node turning /kitchen/objects into
    /kitchen/events and /kitchen/action.
  </description>
  <maintainer email="kitchen@example.org">Kitchen assistance team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>genpy</exec_depend>
  <exec_depend>kitchen_diagnostics</exec_depend>
  <exec_depend>kitchen_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-networkx</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>

  <exec_depend>rosbag</exec_depend>  <!-- a2sn demonstrations reads bags; the node never imports it -->
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
