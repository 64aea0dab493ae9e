<launch>
  <!-- Rebuilds kinect2_bridge's /<camera>/sd/points from a bag's compressed images,
       inside the camera's nodelet manager (zero-copy into the perception stages). -->
  <arg name="camera" default="cam1" doc="camera namespace, e.g. cam1"/>
  <arg name="manager" default="$(arg camera)_manager" doc="name of the running nodelet manager to load into"/>
  <arg name="respawn" default="true" doc="load again when the manager's bond breaks (the manager died and is restarted)"/>

  <group ns="$(arg camera)/sd">
    <node pkg="nodelet" type="nodelet" name="decode_depth" args="load kitchen_rgbd/DecodeImage /$(arg manager)" respawn="$(arg respawn)">
      <remap from="~input" to="image_depth/compressed"/>
      <remap from="~output" to="image_depth"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="decode_color" args="load kitchen_rgbd/DecodeImage /$(arg manager)" respawn="$(arg respawn)">
      <remap from="~input" to="image_color_rect/compressed"/>
      <remap from="~output" to="image_color_rect"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="points_xyzrgb" args="load depth_image_proc/point_cloud_xyzrgb /$(arg manager)" respawn="$(arg respawn)">
      <remap from="rgb/camera_info" to="camera_info"/>
      <remap from="rgb/image_rect_color" to="image_color_rect"/>
      <remap from="depth_registered/image_rect" to="image_depth"/>
      <remap from="depth_registered/points" to="points"/>
      <!-- depth, colour and camera info share their stamps: exact pairing, which (unlike the
           approximate one) does not lose the first frames when a looping bag sends time back -->
      <param name="exact_sync" value="true"/>
    </node>
  </group>
</launch>
