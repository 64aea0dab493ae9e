# kitchen_perception parameters for the merged clouds of make_segmentation_dataset --merged,
# for `evaluate_segmentation --mosd OUT/merged --params THIS`: those of segmentation_views.yaml,
# and the world frame's up axis (the merged cloud lies in the world frame, z up, REP 103),
# which also tells the segmentation to lay the cloud out on a camera 1.2 m above the table;
# min_points counted for that camera, whose objects cover (2.2 / 1.2)^2 the solid angle they
# cover for the kitchen's cameras.
plane_segmentation:
  distance_tolerance: 0.012
  up_x: 0.0
  up_y: 0.0
  up_z: 1.0
object_segmentation:
  surface_border: 0.012
  min_points: 200     # the views' 60 for the cameras' 2.2 m, seen from the virtual camera's 1.2 m: x (2.2 / 1.2)^2
  colour_edge: 0.06   # the seams of touching objects
