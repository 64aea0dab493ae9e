<?xml version="1.0"?>
<package format="2">
  <name>kitchen_recognition</name>
  <version>0.1.0</version>
  <description>
    Two-stage recognition of the kitchen objects (thesis §10.6 and §14): shape from a
    normal-angle histogram (SVM: box or cylinder), then the instance from colour within
    that shape group, with a confidence per result. A ROS-free C++ library, the
    ObjectRecognition nodelet, training, evaluation (confusion matrix) and benchmark
    tools, and trained models that work out of the box. The simulated datasets and bags
    the tools read are made by kitchen_sim.
  </description>
  <maintainer email="kitchen@example.org">Kitchen assistance team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>dynamic_reconfigure</depend>
  <depend>eigen</depend>
  <depend>kitchen_diagnostics</depend>
  <depend>kitchen_msgs</depend>
  <depend>kitchen_perception</depend>
  <depend>kitchen_rgbd</depend>
  <depend>libopencv-dev</depend>
  <depend>libpcl-all-dev</depend>
  <depend>nodelet</depend>
  <depend>pcl_conversions</depend>
  <depend>pcl_ros</depend>
  <depend>pluginlib</depend>
  <depend>rosbag</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>

  <test_depend>diagnostic_msgs</test_depend>
  <!-- test_malformed_clouds writes its views with the simulator's dataset writer -->
  <test_depend>kitchen_sim</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
