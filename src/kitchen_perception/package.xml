<?xml version="1.0"?>
<package format="2">
  <name>kitchen_perception</name>
  <version>0.1.0</version>
  <description>
    Perception of one kitchen camera: world registration (ICP against a ground-truth cloud),
    volume-of-interest crop and subsampling, RANSAC support planes, surface boxes and object
    segmentation on the organized pixel grid. A ROS-free C++ library, one thin nodelet per
    stage, and command-line tools to segment, evaluate and benchmark.
  </description>
  <maintainer email="kitchen@example.org">Kitchen assistance team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>boost</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>kitchen_diagnostics</depend>
  <depend>kitchen_msgs</depend>
  <depend>libopencv-dev</depend>
  <depend>libpcl-all-dev</depend>
  <depend>nodelet</depend>
  <depend>pcl_conversions</depend>
  <depend>pcl_ros</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>

  <test_depend>kitchen_rgbd</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
