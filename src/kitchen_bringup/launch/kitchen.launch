<launch>
  <!-- The whole system: three camera pipelines (one nodelet manager each), the dispatcher
       fusing them into /kitchen/objects, and the A2SN action recognition on /kitchen/action.
       source:=sim  the simulated kitchen (kitchen_sim) as fast as it renders, with /clock
       source:=bag  a recorded bag (bag:=FILE) played with /clock; compressed images are decoded
       source:=kinect2  real cameras: kinect2_bridge publishes /camN/sd/points (started elsewhere) -->
  <arg name="source" default="sim" doc="sim | bag | kinect2"/>
  <arg name="bag" default="$(dirname)/../../../test_bags/coffee_3cam.bag" doc="bag to play with source:=bag"/>
  <arg name="bag_rate" default="1.0" doc="rosbag play rate"/>
  <arg name="bag_loop" default="false" doc="play the bag over and over (soak runs)"/>
  <arg name="task" default="coffee" doc="simulated task: coffee | cereals | cacao | static | sequence"/>
  <arg name="seed" default="3" doc="simulation seed"/>
  <arg name="sim_rate" default="2.0" doc="simulated camera frames per second of scene time"/>
  <arg name="gui" default="false" doc="rviz and the live activation plotter"/>
  <arg name="plot_dir" default="" doc="action recognition writes activation PNGs here; empty: none"/>
  <arg name="recognition_method" default="improved_reject" doc="object recogniser: improved_reject (hands and arms over the table: unknown) | improved | thesis"/>
  <arg name="a2sn_graphs" default="trained" doc="A2SN graphs shipped in a2sn/graphs: trained (evidence recogniser, every choice learned from the training sequences) | thesis (state graphs, alpha 5, beta 10)"/>
  <arg name="recognition_model_dir" default="" doc="directory of model directories, one per recognition_method; empty: the models shipped in kitchen_recognition"/>
  <arg name="camera_timeout" default="$(eval 0.5 if source == 'kinect2' else 2.0)" doc="dispatcher: a camera silent this long (s) is left out"/>
  <arg name="demo_json" default="" doc="non-empty: run the demo monitor, which ends the launch with a summary"/>
  <!-- ROS multi-machine: every pipeline can run on another host (same workspace path there). -->
  <arg name="cam1_machine" default="localhost"/>
  <arg name="cam2_machine" default="localhost"/>
  <arg name="cam3_machine" default="localhost"/>
  <arg name="core_machine" default="localhost" doc="dispatcher, action recognition, simulator"/>

  <include file="$(find kitchen_bringup)/launch/core.launch" pass_all_args="true"/>
  <include file="$(find kitchen_bringup)/launch/camera_pipeline.launch">
    <arg name="camera" value="cam1"/>
    <arg name="source" value="$(arg source)"/>
    <arg name="machine" value="$(arg cam1_machine)"/>
    <arg name="recognition_method" value="$(arg recognition_method)"/>
    <arg name="recognition_model_dir" value="$(arg recognition_model_dir)"/>
  </include>
  <include file="$(find kitchen_bringup)/launch/camera_pipeline.launch">
    <arg name="camera" value="cam2"/>
    <arg name="source" value="$(arg source)"/>
    <arg name="machine" value="$(arg cam2_machine)"/>
    <arg name="recognition_method" value="$(arg recognition_method)"/>
    <arg name="recognition_model_dir" value="$(arg recognition_model_dir)"/>
  </include>
  <include file="$(find kitchen_bringup)/launch/camera_pipeline.launch">
    <arg name="camera" value="cam3"/>
    <arg name="source" value="$(arg source)"/>
    <arg name="machine" value="$(arg cam3_machine)"/>
    <arg name="recognition_method" value="$(arg recognition_method)"/>
    <arg name="recognition_model_dir" value="$(arg recognition_model_dir)"/>
  </include>
</launch>
