# Stage parameters for one camera of the simulated kitchen (kitchen_sim:
# table top at z = 0.90 m, 2.0 m x 0.8 m, cameras ~2 m away). One map per
# nodelet of launch/camera.launch; every key is a dynamic_reconfigure
# parameter (cfg/*.cfg has descriptions and ranges). segment_pcd,
# evaluate_segmentation and bench_segmentation read the same format (--params).

calibration:
  icp_frames: 3
  reciprocal_corr: false
  max_iterations: 300
  max_corr_distance: 0.05
  tf_epsilon: 1.0e-12
  fitness_epsilon: 1.0e-12
  icp_voxel: 0.03
  crop: true
  min_x: -1.05      # the table top and half a metre above it (world frame)
  min_y: -0.45
  min_z: 0.85
  max_x: 1.05
  max_y: 0.45
  max_z: 1.45
  voxel_dimx: 0.01
  voxel_dimy: 0.01
  voxel_dimz: 0.01
  voxel_stride: 2

plane_segmentation:
  max_planes: 1
  min_plane_points: 300
  distance_tolerance: 0.012
  orientation_tolerance: 15.0
  max_iterations: 200
  up_x: 0.0
  up_y: 0.0
  up_z: 1.0
  merge_angle: 5.0
  merge_distance: 0.02

surface_segmentation:
  min_surf_points: 100
  max_surf_points: 10000000
  distance_tol: 0.03
  plane_distance: 0.015

object_segmentation:
  radius_search: 0.0125
  min_neighbors: 5
  surface_border: 0.012
  max_obj_height: 0.5
  distance_tol: 0.016
  min_points: 60      # objects are 10-45 px wide at 2 m
  max_points: 300000
  split_concave: true
  concavity_scale: 0.01
  concavity_threshold: 0.004
  colour_edge: 0.06   # on in the kitchen (crowded tables), off in the sensor-frame defaults
  top_step: 0.02      # tops of touching or stacked objects this far apart in height split a segment
  merge_parts: true
  part_height_tolerance: 0.02
  part_max_seen_surface: 0.05
  part_rim_residual: 0.007
  part_max_rim_radius: 0.25
