<!-- A2SN action intention recognition: objects on the table -> events -> recognised action.
     Graphs come from graphs_dir (YAML files written by `a2sn build`, with their decision.yaml),
     or, when graphs_dir is empty, are built at start from master_sequences. -->
<launch>
  <arg name="objects" default="/kitchen/objects" doc="input kitchen_msgs/ObjectArray (z axis up)"/>
  <arg name="events" default="/kitchen/events" doc="output kitchen_msgs/EventArray"/>
  <arg name="action" default="/kitchen/action" doc="output kitchen_msgs/ActionState"/>
  <arg name="graphs_dir" default="" doc="directory of graph YAMLs; empty: build from master_sequences"/>
  <arg name="master_sequences" default="$(find a2sn)/config/master_sequences.yaml"/>
  <arg name="recogniser" default="" doc="when building: evidence (graphs pooling every training sequence) or states (the thesis's); empty: evidence unless train_params"/>
  <arg name="train_params" default="false" doc="states recogniser: learn alpha, beta and edge weights when building"/>
  <arg name="rate_hz" default="1.0" doc="A2SN update (and publishing) rate"/>
  <arg name="plot_dir" default="" doc="write max_values.png there every 5 s; empty: no plotter"/>
  <arg name="min_confidence" default="0.0" doc="ignore detections whose label confidence is below this"/>
  <arg name="confirm_frames" default="2" doc="consecutive frames that confirm an object present or moving"/>

  <node pkg="a2sn" type="action_recognition" name="action_recognition" output="screen" required="true">
    <remap from="objects" to="$(arg objects)"/>
    <remap from="events" to="$(arg events)"/>
    <remap from="action" to="$(arg action)"/>

    <param name="graphs_dir" value="$(arg graphs_dir)"/>
    <param name="master_sequences" value="$(arg master_sequences)"/>  <!-- used when graphs_dir is empty -->
    <param name="train" value="5"/>  <!-- training sequences per action when building -->
    <param name="seed" value="0"/>
    <param name="recogniser" value="$(arg recogniser)"/>
    <param name="train_params" value="$(arg train_params)"/>
    <param name="rate_hz" value="$(arg rate_hz)"/>
    <!-- alpha, beta, decay: unset = decision.yaml of graphs_dir, else the thesis's 5, 10, 0.9 -->
    <param name="batch_period_s" value="10.0"/>  <!-- a new graph batch every ... s (0: one batch) -->
    <param name="max_batch_age_s" value="120.0"/>
    <param name="plot_dir" value="$(arg plot_dir)"/>
    <param name="plot_rate_hz" value="0.2"/>
    <!-- Input checks (a2sn.message_check): frames in another frame or with more objects are dropped -->
    <param name="frame_id" value="world"/>  <!-- empty: any frame -->
    <param name="max_objects" value="300"/>

    <!-- Event extraction (a2sn.events.EventExtractor): config/events.yaml, two of its values from args -->
    <rosparam param="labels" command="load" file="$(find a2sn)/config/labels.yaml"/>
    <rosparam command="load" file="$(find a2sn)/config/events.yaml"/>
    <param name="confirm_frames" value="$(arg confirm_frames)"/>
    <param name="min_confidence" value="$(arg min_confidence)"/>
  </node>
</launch>
