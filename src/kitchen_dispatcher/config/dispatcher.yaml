# kitchen_dispatcher parameters for the simulated AURORA-like kitchen.
cameras: [cam1, cam2, cam3]      # camera pipelines to fuse (1-4); topics <camera>/objects
world_frame: world
slop: 0.05                       # ApproximateTime: max stamp spread inside one fused frame, s
queue_size: 10
max_objects: 100                 # a camera frame with more objects is dropped (and reported in /diagnostics)
camera_timeout: 0.5              # a camera silent this long is left out until it sends again, s
fusion:
  min_iou: 0.2                   # same object when world boxes overlap this much...
  max_centre_distance: 0.08      # ...or their centres are this close, m (each camera sees a hollow mug 3-4 cm off)
occupancy:                       # grid over the worktop (kitchen_sim/config/kitchen.yaml), world frame
  origin_x: -1.0
  origin_y: -0.4
  resolution: 0.02
  width: 100                     # 2.0 m along x
  height: 40                     # 0.8 m along y
  table_height: 0.90
  margin: 0.01                   # grown around every object footprint, m
  fixed_zones:                   # never free (thesis §10.7: robot base, sink); hob = hot surface
    - {name: sink, min_x: 0.48, min_y: -0.12, max_x: 0.92, max_y: 0.24}
    - {name: hob, min_x: -0.92, min_y: -0.17, max_x: -0.40, max_y: 0.29}
