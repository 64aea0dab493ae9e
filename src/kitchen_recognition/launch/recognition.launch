<!-- Object recognition of one camera: loads kitchen_recognition/ObjectRecognition into the
     camera's nodelet manager (started here unless start_manager is false), pairing the
     organized cloud with the segmentation's ObjectArray by exact stamp. -->
<launch>
  <arg name="camera" default="cam1"/>
  <arg name="manager" default="$(arg camera)_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="respawn" default="true" doc="restart the manager when it dies, reload the nodelet when its manager's bond breaks"/>
  <arg name="cloud" default="$(arg camera)/sd/points"/>
  <arg name="objects" default="$(arg camera)/objects"/>
  <arg name="output" default="$(arg camera)/recognised_objects"/>
  <arg name="method" default="improved"/>
  <arg name="model_dir" default="$(find kitchen_recognition)/models"/>
  <arg name="world_frame" default="world"/>
  <arg name="camera_frame" default="" doc="frame of the camera, when the cloud is not in it (normals face the camera)"/>
  <arg name="camera_info" default="$(arg camera)/sd/camera_info" doc="the camera's intrinsics, for an unorganized cloud"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
        respawn="$(arg respawn)"/>

  <node pkg="nodelet" type="nodelet" name="$(arg camera)_object_recognition" output="screen" respawn="$(arg respawn)"
        args="load kitchen_recognition/ObjectRecognition $(arg manager)">
    <remap from="~cloud" to="$(arg cloud)"/>
    <remap from="~objects" to="$(arg objects)"/>
    <remap from="~camera_info" to="$(arg camera_info)"/>
    <remap from="~output" to="$(arg output)"/>
    <param name="model_dir" value="$(arg model_dir)"/>
    <param name="method" value="$(arg method)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="camera_frame" value="$(arg camera_frame)"/>
  </node>
</launch>
