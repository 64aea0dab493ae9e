<launch>
  <!-- The core of the system without the camera pipelines: input source (simulator or bag),
       dispatcher, A2SN action recognition, rviz and the demo monitor. kitchen.launch adds
       the three camera pipelines; docker/compose.yaml runs this and each pipeline apart. -->
  <arg name="source" default="sim" doc="sim | bag | kinect2"/>
  <arg name="bag" default="$(dirname)/../../../test_bags/coffee_3cam.bag" doc="bag to play with source:=bag"/>
  <arg name="bag_rate" default="1.0" doc="rosbag play rate"/>
  <arg name="bag_loop" default="false" doc="play the bag over and over (soak runs)"/>
  <arg name="task" default="coffee" doc="simulated task: coffee | cereals | cacao | static | sequence"/>
  <arg name="seed" default="3" doc="simulation seed"/>
  <arg name="sim_rate" default="2.0" doc="simulated camera frames per second of scene time"/>
  <arg name="gui" default="false" doc="rviz and the live activation plotter"/>
  <arg name="plot_dir" default="" doc="action recognition writes activation PNGs here; empty: none"/>
  <arg name="a2sn_graphs" default="trained" doc="A2SN graphs shipped in a2sn/graphs: trained (evidence recogniser, every choice learned from the training sequences) | thesis (state graphs, alpha 5, beta 10)"/>
  <arg name="demo_json" default="" doc="non-empty: run the demo monitor, which ends the launch with a summary"/>
  <arg name="min_confidence" default="0.6" doc="A2SN events ignore object labels less confident than this"/>
  <arg name="camera_timeout" default="$(eval 0.5 if source == 'kinect2' else 2.0)" doc="dispatcher: a camera silent this long (s) is left out"/>
  <arg name="core_machine" default="localhost" doc="host of every node here"/>
  <arg name="cameras_apart" default="false" doc="true: each camera's input runs on its camera host (camera_pipeline.launch input_here:=true): the simulator here publishes only the ground truth, tf and /clock, the bag here plays only those, paused like the cameras' until ~pause_playback is set false"/>

  <param name="use_sim_time" value="$(eval source != 'kinect2')"/>

  <group>
    <machine name="$(arg core_machine)" address="$(arg core_machine)" env-loader="$(find kitchen_bringup)/scripts/env_loader" default="true"/>

    <node if="$(eval source == 'sim')" pkg="kitchen_sim" type="sim_node" name="kitchen_sim" output="log" required="true">
      <param name="task" value="$(arg task)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="rate" value="$(arg sim_rate)"/>
      <param name="realtime" value="false"/>
      <param name="loop" value="false"/>
      <param name="publish_cameras" value="$(eval not cameras_apart)"/>
    </node>
    <arg name="loop_option" value="$(eval '--loop' if bag_loop else '')"/>
    <!-- cameras apart: /clock at 20 Hz, not rosbag's 100 Hz, which to every node of the camera hosts was most of the traffic -->
    <arg name="bag_topics" value="$(eval '--hz 20 --pause --topics /tf /tf_static /kitchen_sim/ground_truth/objects /kitchen_sim/ground_truth/events /kitchen_sim/ground_truth/action' if cameras_apart else '')"/>
    <node if="$(eval source == 'bag')" pkg="rosbag" type="play" name="play" output="log"
          args="--clock --quiet --delay 3 --rate $(arg bag_rate) $(arg loop_option) $(arg bag) $(arg bag_topics)"/>

    <node pkg="kitchen_dispatcher" type="dispatcher" name="dispatcher" output="log" respawn="true">
      <rosparam command="load" file="$(find kitchen_dispatcher)/config/dispatcher.yaml"/>
      <!-- the simulator and the bags run at 1-2 frames/s: a camera is dropped after 3 frames -->
      <param name="camera_timeout" value="$(arg camera_timeout)"/>
    </node>

    <include file="$(find a2sn)/launch/action_recognition.launch">
      <arg name="graphs_dir" value="$(arg a2sn_graphs_dir)"/>
      <arg name="plot_dir" value="$(arg plot_dir)"/>
      <arg name="min_confidence" value="$(arg min_confidence)"/>
      <arg name="confirm_frames" value="4"/>
    </include>

    <node pkg="kitchen_bringup" type="action_text" name="action_text" output="log"/>
    <!-- With a master started apart (roscore): a restarted master gets the running nodes'
         registrations and the parameters again (see kitchen_bringup/README.md, Faults). -->
    <node pkg="kitchen_bringup" type="master_watchdog" name="master_watchdog" output="log" respawn="true"/>
    <node if="$(arg gui)" pkg="rviz" type="rviz" name="rviz" args="-d $(find kitchen_bringup)/rviz/kitchen.rviz"/>
    <node if="$(eval demo_json != '')" pkg="kitchen_bringup" type="demo_monitor" name="demo_monitor" output="screen" required="true">
      <param name="json" value="$(arg demo_json)"/>
      <rosparam param="region">[-1.0, 1.0, -0.4, 0.4, 0.85, 1.6]</rosparam>
    </node>
  </group>
</launch>
