%YAML:1.0
---
format: kitchen_recognition/recogniser 1
method: improved
soft_gating: 1
unknown_threshold: 3.0000001192092896e-01
min_points: 20
min_grid_neighbours: 4
neighbour_radius: 1.2000000000000000e-02
labels:
   - acorsugar
   - pascual
   - marcillacafe
   - lletnostra
   - nesquik
   - colacao
   - nescafe
   - yogurt
   - sugar
   - mug
   - cereals
   - background
shapes:
   - box
   - box
   - box
   - box
   - cylinder
   - cylinder
   - cylinder
   - cylinder
   - cylinder
   - cylinder
   - box
   - unknown
colour_classifier:
   type: svm
   metric: intersection
   class_means: 1
shape_features:
   -
      type: normal_angle_histogram
      scaling: normalise
      factor: 1.
      inclination_bins: 9
      azimuth_bins: 10
      shift: 2
colour_features:
   -
      type: hue_saturation_histogram
      scaling: hellinger
      factor: 1.
      hue_bins: 18
      saturation_bins: 3
      value_bins: 2
      achromatic: 1
      min_saturation: 40
      min_value: 40
   -
      type: size
      scaling: none
      factor: 10.
