<launch>
  <!-- One camera's whole pipeline in one nodelet manager (zero-copy between stages):
       [bag: decode compressed images -> /CAMERA/sd/points] -> calibration -> plane ->
       surface -> object segmentation -> recognition -> /CAMERA/objects. -->
  <arg name="camera" default="cam1" doc="camera namespace, e.g. cam1"/>
  <arg name="source" default="sim" doc="sim | bag | kinect2: bag adds the image decoding"/>
  <arg name="machine" default="localhost" doc="host that runs this camera's manager"/>
  <arg name="perception_params" default="$(find kitchen_perception)/config/default.yaml" doc="stage parameters of this site"/>
  <arg name="ground_truth" default="$(eval '' if source == 'kinect2' else find('kitchen_bringup') + '/config/ground_truth/' + camera + '.pcd')"
       doc="world-frame reference cloud for the ICP refinement of the camera pose; empty keeps the tf calibration"/>
  <arg name="worker_threads" default="0" doc="threads of the camera's nodelet manager; 0: one per core (camera.launch)"/>
  <arg name="recognition_method" default="improved_reject" doc="improved_reject (hands and arms: unknown) | improved | thesis"/>
  <arg name="recognition_model_dir" default="" doc="directory of model directories (one per method); empty: kitchen_recognition's"/>

  <!-- Several hosts (scripts/multihost): the camera's input on its own host, as a Kinect plugged
       into it, so that its clouds never cross the network. -->
  <arg name="input_here" default="false" doc="true: start this camera's input here: source:=sim a simulator of this camera alone, rendering at each /clock time of core.launch's simulator (cameras_apart:=true); source:=bag this camera's topics of the bag, paused until CAMERA_play/pause_playback is called with false"/>
  <arg name="task" default="coffee" doc="input_here, source:=sim: simulated task"/>
  <arg name="seed" default="3" doc="input_here, source:=sim: simulation seed"/>
  <arg name="bag" default="$(dirname)/../../../test_bags/coffee_3cam.bag" doc="input_here, source:=bag: the bag"/>
  <arg name="bag_rate" default="1.0" doc="input_here, source:=bag: rosbag play rate"/>

  <machine name="$(arg machine)" address="$(arg machine)" env-loader="$(find kitchen_bringup)/scripts/env_loader" default="true"/>

  <group if="$(arg input_here)">
    <!-- set here too: this host's nodes may start before core.launch sets it -->
    <param if="$(eval source != 'kinect2')" name="/use_sim_time" value="true"/>
    <node if="$(eval source == 'sim')" pkg="kitchen_sim" type="sim_node" name="$(arg camera)_sim" output="log" required="true">
      <param name="camera" value="$(arg camera)"/>
      <param name="task" value="$(arg task)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="realtime" value="false"/>
      <param name="loop" value="false"/>
    </node>
    <node if="$(eval source == 'bag')" pkg="rosbag" type="play" name="$(arg camera)_play" output="log"
          args="--quiet --pause --rate $(arg bag_rate) $(arg bag) --topics /$(arg camera)/sd/camera_info /$(arg camera)/sd/image_color_rect/compressed /$(arg camera)/sd/image_depth/compressed"/>
  </group>

  <include file="$(find kitchen_perception)/launch/camera.launch">
    <arg name="camera" value="$(arg camera)"/>
    <arg name="params" value="$(arg perception_params)"/>
    <arg name="ground_truth" value="$(arg ground_truth)"/>
    <arg name="worker_threads" value="$(arg worker_threads)"/>
  </include>

  <include if="$(eval source == 'bag')" file="$(find kitchen_rgbd)/launch/decode_camera.launch">
    <arg name="camera" value="$(arg camera)"/>
  </include>

  <include file="$(find kitchen_recognition)/launch/recognition.launch">
    <arg name="camera" value="$(arg camera)"/>
    <arg name="start_manager" value="false"/>
    <arg name="manager" value="/$(arg camera)_manager"/>
    <!-- the calibrated, cut cloud: world frame, same pixel grid as the segmentation indices -->
    <arg name="cloud" value="$(arg camera)/calibration/cut"/>
    <arg name="camera_frame" value="$(arg camera)_rgb_optical_frame_registered"/>
    <arg name="objects" value="$(arg camera)/object_segmentation/objects"/>
    <arg name="output" value="$(arg camera)/objects"/>
    <arg name="method" value="$(arg recognition_method)"/>
    <arg name="model_dir" value="$(arg recognition_model_dir)"/>
  </include>
</launch>
