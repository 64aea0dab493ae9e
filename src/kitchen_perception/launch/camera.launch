<launch>
  <!-- The perception stages of one camera in its own nodelet manager (zero-copy between
       the stages): /CAMERA/sd/points in, /CAMERA/object_segmentation/objects out. -->
  <arg name="camera" default="cam1" doc="camera namespace: reads /CAMERA/sd/points (frame CAMERA_rgb_optical_frame, organized or not) and /CAMERA/sd/camera_info (for an unorganized cloud)"/>
  <arg name="params" default="$(find kitchen_perception)/config/default.yaml" doc="stage parameters, one map per nodelet"/>
  <arg name="ground_truth" default="" doc="PCD of the empty scene in the world frame (capture_ground_truth); empty keeps the tf calibration"/>
  <arg name="world_frame" default="world" doc="frame of the outputs, z up"/>
  <arg name="manager" default="$(arg camera)_manager" doc="nodelet manager name (global)"/>
  <arg name="start_manager" default="true" doc="false to load into a manager started elsewhere"/>
  <arg name="worker_threads" default="0" doc="threads of the manager; 0: nodelet's default, one per core"/>
  <arg name="respawn" default="true" doc="restart a manager that dies; its nodelets' loaders see the broken bond, exit and load them again"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
        respawn="$(arg respawn)">
    <!-- Clouds (up to 7 MB) are mapped and unmapped one by one. glibc's own threshold rises
         after the first frees and then serves them from the heap, which keeps the peak of the
         clouds ever in flight at once as resident memory. -->
    <env name="MALLOC_MMAP_THRESHOLD_" value="1048576"/>
    <!-- A camera alone on its host may take a thread per stage (8 with a bag's decoding): a slow
         stage, such as the ICP of the first frames, then never holds back the image decoding,
         whose lag makes depth_image_proc's exact pairing drop the first frames after a jump of
         the stamps (a looping bag). Three cameras sharing two cores lose frames with 8 each. -->
    <param if="$(eval worker_threads > 0)" name="num_worker_threads" value="$(arg worker_threads)"/>
  </node>

  <group ns="$(arg camera)">
    <rosparam command="load" file="$(arg params)"/>

    <node pkg="nodelet" type="nodelet" name="calibration" args="load kitchen_perception/Calibration /$(arg manager)" respawn="$(arg respawn)">
      <remap from="~input" to="sd/points"/>
      <param name="ground_truth" value="$(arg ground_truth)"/>
      <param name="world_frame" value="$(arg world_frame)"/>
      <param name="registered_frame" value="$(arg camera)_rgb_optical_frame_registered"/>
    </node>

    <node pkg="nodelet" type="nodelet" name="plane_segmentation" args="load kitchen_perception/PlaneSegmentation /$(arg manager)" respawn="$(arg respawn)">
      <remap from="~input" to="calibration/subsampled"/>
      <param name="camera_frame" value="$(arg camera)_rgb_optical_frame_registered"/>
    </node>

    <node pkg="nodelet" type="nodelet" name="surface_segmentation" args="load kitchen_perception/SurfaceSegmentation /$(arg manager)" respawn="$(arg respawn)">
      <remap from="~input" to="calibration/subsampled"/>
      <remap from="~planes" to="plane_segmentation/planes"/>
    </node>

    <node pkg="nodelet" type="nodelet" name="object_segmentation" args="load kitchen_perception/ObjectSegmentation /$(arg manager)" respawn="$(arg respawn)">
      <remap from="~input" to="calibration/cut"/>
      <remap from="~surfaces" to="surface_segmentation/surfaces"/>
      <remap from="~camera_info" to="sd/camera_info"/>
      <param name="camera" value="$(arg camera)"/>
      <param name="camera_frame" value="$(arg camera)_rgb_optical_frame_registered"/>
    </node>
  </group>
</launch>
