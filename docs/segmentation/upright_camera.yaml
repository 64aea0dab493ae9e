# segment_pcd --params for a cloud in the optical frame of a camera held upright (image y
# down): up is the camera's -y, within 45 degrees. Without it the dominant plane is "up",
# which in PCL's table_scene_mug_stereo_textured.pcd is the wall behind the table.
plane_segmentation:
  up_x: 0.0
  up_y: -1.0
  up_z: 0.0
  orientation_tolerance: 45.0
