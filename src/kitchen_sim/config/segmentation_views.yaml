# kitchen_perception parameters for the views of make_segmentation_dataset, for
# `evaluate_segmentation --mosd DIR --params THIS`: the kitchen's values
# (kitchen_perception/config/default.yaml) where they differ from the sensor-frame
# defaults evaluate_segmentation starts from. No crop box: the views lie in the
# camera frame and are cut to the kitchen's crop volume already.
plane_segmentation:
  distance_tolerance: 0.012
object_segmentation:
  surface_border: 0.012
  min_points: 60      # objects are 10-45 px wide at 2 m
  colour_edge: 0.06   # the seams of touching objects (off in the sensor-frame defaults: 11 ms of a 640x480 frame)
