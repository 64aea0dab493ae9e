<?xml version="1.0"?>
<package format="2">
  <name>kitchen_rgbd</name>
  <version>0.1.0</version>
  <description>RGBD input plumbing: decodes compressed Kinect depth and colour images from bags and rebuilds organized XYZRGB clouds with depth_image_proc.</description>
  <maintainer email="kitchen@example.org">Kitchen assistance team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>dynamic_reconfigure</depend>
  <depend>kitchen_diagnostics</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>libopencv-dev</depend>
  <exec_depend>depth_image_proc</exec_depend>
  <test_depend>diagnostic_msgs</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-opencv</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
