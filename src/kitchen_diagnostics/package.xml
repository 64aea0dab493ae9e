<?xml version="1.0"?>
<package format="2">
  <name>kitchen_diagnostics</name>
  <version>0.1.0</version>
  <description>
    What every node of the workspace reports about its input: frames taken and rejected, the
    reason for the last rejection, as one /diagnostics status with a throttled error per
    rejection (a C++ header for nodes and nodelets, a Python class for rospy nodes); the one
    nodelet base every stage uses (parameters checked against its .cfg, dynamic_reconfigure,
    lazy subscription, exact-stamp pairing, per-frame timing); and the builders of good and
    bad input that the bad-input rostests send.
  </description>
  <maintainer email="kitchen@example.org">Kitchen assistance team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <depend>boost</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>message_filters</depend>
  <depend>nodelet</depend>
  <depend>roscpp</depend>
  <depend>xmlrpcpp</depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>kitchen_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
</package>
