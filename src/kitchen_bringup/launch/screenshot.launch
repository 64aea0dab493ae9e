<launch>
  <!-- The whole system on a bag with rviz (run under Xvfb by scripts/screenshot); rviz_snapshot
       saves the screen after_s seconds into the task and ends the launch. -->
  <arg name="bag" default="$(dirname)/../../../test_bags/coffee_3cam.bag"/>
  <arg name="framebuffer" default="/tmp/Xvfb_screen0" doc="Xvfb's screen dump (Xvfb -fbdir DIR: DIR/Xvfb_screen0)"/>
  <arg name="png" default="$(dirname)/../../../docs/rviz.png" doc="screenshot to write"/>
  <arg name="after_s" default="25.0" doc="seconds into the true action"/>
  <arg name="plot_dir" default="" doc="A2SN activation PNGs go here"/>

  <include file="$(find kitchen_bringup)/launch/kitchen.launch">
    <arg name="source" value="bag"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="gui" value="true"/>
    <arg name="plot_dir" value="$(arg plot_dir)"/>
  </include>
  <node pkg="kitchen_bringup" type="rviz_snapshot" name="rviz_snapshot" output="screen" required="true">
    <param name="framebuffer" value="$(arg framebuffer)"/>
    <param name="png" value="$(arg png)"/>
    <param name="after_s" value="$(arg after_s)"/>
  </node>
</launch>
