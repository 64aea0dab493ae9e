<launch>
  <!-- A soak run: the whole system on a bag played over and over (scripts/soak); soak_monitor
       reports memory, output rates and the frame accounting, then ends the launch. -->
  <arg name="bag" default="$(dirname)/../../../test_bags/coffee_3cam.bag"/>
  <arg name="minutes" default="10.0" doc="measured time after the warm-up"/>
  <arg name="warmup" default="60.0" doc="seconds before the first memory sample"/>
  <arg name="json" default="" doc="write the report here"/>

  <include file="$(find kitchen_bringup)/launch/kitchen.launch">
    <arg name="source" value="bag"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="bag_loop" value="true"/>
  </include>
  <node pkg="kitchen_bringup" type="soak_monitor" name="soak_monitor" output="screen" required="true">
    <param name="minutes" value="$(arg minutes)"/>
    <param name="warmup_s" value="$(arg warmup)"/>
    <param name="json" value="$(arg json)"/>
  </node>
</launch>
