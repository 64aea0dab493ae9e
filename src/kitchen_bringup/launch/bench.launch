<launch>
  <!-- Whole-system throughput and latency: the simulator publishes prerendered frames of the
       coffee task (with the arm) for each of the three cameras at `rate` Hz in wall-clock time; the camera
       pipelines, the dispatcher and the action recognition run as in kitchen.launch; the
       bench monitor measures, after a warm-up, the rate of each camera's objects and of
       /kitchen/objects and their latency (input stamp to arrival), prints them, writes JSON
       and ends the launch.
         roslaunch kitchen_bringup bench.launch [rate:=5] [seconds:=30] [json:=OUT] -->
  <arg name="rate" default="5.0" doc="camera frames per second, per camera"/>
  <arg name="seconds" default="30.0" doc="measured time after the warm-up"/>
  <arg name="warmup" default="25.0" doc="seconds before measuring: start-up and the ICP frames (1-3 s each) are not steady state"/>
  <arg name="json" default="" doc="write the figures here; empty: print only"/>

  <param name="use_sim_time" value="false"/>
  <node pkg="kitchen_sim" type="sim_node" name="kitchen_sim" output="log">
    <param name="task" value="coffee"/>
    <param name="seed" value="3"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="prerender" value="8"/>
  </node>
  <include file="$(find kitchen_bringup)/launch/camera_pipeline.launch">
    <arg name="camera" value="cam1"/>
  </include>
  <include file="$(find kitchen_bringup)/launch/camera_pipeline.launch">
    <arg name="camera" value="cam2"/>
  </include>
  <include file="$(find kitchen_bringup)/launch/camera_pipeline.launch">
    <arg name="camera" value="cam3"/>
  </include>
  <node pkg="kitchen_dispatcher" type="dispatcher" name="dispatcher" output="log">
    <rosparam command="load" file="$(find kitchen_dispatcher)/config/dispatcher.yaml"/>
  </node>
  <include file="$(find a2sn)/launch/action_recognition.launch"/>
  <node pkg="kitchen_bringup" type="bench_monitor" name="bench_monitor" output="screen" required="true">
    <rosparam param="cameras">[cam1, cam2, cam3]</rosparam>
    <param name="warmup_s" value="$(arg warmup)"/>
    <param name="seconds" value="$(arg seconds)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="json" value="$(arg json)"/>
  </node>
</launch>
