# An example of "your own kitchen": the shipped kitchen.yaml plus two objects it does
# not have, a tea box and a jam jar (issue: teach the running system new objects).
# Used with examples/breakfast_sequences.yaml, whose tea task uses them:
#   rosrun kitchen_sim record --kitchen $(rospack find kitchen_sim)/config/examples/breakfast_kitchen.yaml \
#       --master-sequences $(rospack find kitchen_sim)/config/examples/breakfast_sequences.yaml --task tea ...
# Kitchen description for kitchen_sim. Describe your own kitchen by copying this
# file and passing it with --kitchen. Units: metres, degrees where named *_deg,
# colours '#rrggbb' or [r, g, b] (0..255, surface albedo under white light).
#
# World frame (REP 103): x along the table (left to right seen by the person),
# y towards the back wall, z up, origin on the floor below the table centre.
# Object poses in the ground truth are the centres of their boxes.

room:
  floor_colour: '#b9b1a3'
  floor_second_colour: '#a79f92'   # checker tiles
  floor_tile: 0.30
  wall_y: 0.75                     # back wall plane behind the table
  wall_colour: '#e6e2d8'

table:
  size: [2.0, 0.8]                 # x, y
  height: 0.90                     # worktop surface above the floor
  thickness: 0.04
  colour: '#d8ccb4'                # light worktop
  sink:                            # a recessed steel basin (rendered as a cavity)
    centre: [0.70, 0.06]           # in table coordinates (x, y from the table centre)
    size: [0.44, 0.36]
    depth: 0.18
    colour: '#9da2a7'
  hob:                             # black glass-ceramic: dark and flat, little infrared return
    centre: [-0.66, 0.06]
    size: [0.52, 0.46]
    colour: '#141416'
    zone_colour: '#3c3c40'
    ir_albedo: 0.03
    zones:                         # cooking-zone rings: [dx, dy, radius] from the hob centre
      - [-0.12, 0.10, 0.090]
      - [0.13, 0.10, 0.075]
      - [-0.12, -0.11, 0.075]
      - [0.13, -0.11, 0.090]

shelves:                           # objects start and end on the top board of their shelf
  left:
    centre: [-1.28, 0.0]
    size: [0.38, 0.86]             # x (depth from the table side), y (length)
    boards: [0.45, 1.05]           # board top heights
    thickness: 0.025
    colour: '#8a6a48'
  right:
    centre: [1.28, 0.0]
    size: [0.38, 0.86]
    boards: [0.45, 1.05]
    thickness: 0.025
    colour: '#8a6a48'

# The objects, in id order (ObjectArray order, label = index + 1). The ten of
# thesis Table 14.1 plus the cereals box the A2SN cereals task needs. Sizes are
# the real products': box [x, y, z]; cylinder [diameter, height];
# hexagonal_prism [width across flats, height]. Bands are label stripes at
# fractions of the height (from, to). category: the shape class a recogniser
# should output (pascual's hexagon counts as a box, thesis §14.1).
# ir_albedo overrides the infrared albedo (default: visible luminance).
objects:
  acorsugar:                       # 1 kg sugar packet
    shape: box
    size: [0.095, 0.065, 0.175]
    colour: '#eeeee8'
    bands: [{from: 0.30, to: 0.72, colour: '#1d4f9c'}]
    shelf: left
  pascual:                         # milk bottle with a hexagonal section
    shape: hexagonal_prism
    size: [0.075, 0.205]
    category: box
    colour: '#f1f1ec'
    top: '#1f5fae'
    bands: [{from: 0.35, to: 0.80, colour: '#1f5fae'}]
    shelf: left
  marcillacafe:                    # 250 g vacuum coffee brick
    shape: box
    size: [0.075, 0.055, 0.140]
    colour: '#b01e23'
    bands: [{from: 0.20, to: 0.50, colour: '#3a1d12'}]
    shelf: left
  lletnostra:                      # 1 l milk brick
    shape: box
    size: [0.064, 0.094, 0.195]
    colour: '#f1f1ec'
    bands: [{from: 0.40, to: 0.75, colour: '#2e8b3c'}]
    shelf: left
  nesquik:                         # cocoa powder can
    shape: cylinder
    size: [0.100, 0.160]
    colour: '#f4c20d'
    top: '#f2bd00'
    bands: [{from: 0.25, to: 0.60, colour: '#6b3a1e'}]
    shelf: left
  colacao:                         # cocoa powder can
    shape: cylinder
    size: [0.110, 0.150]
    colour: '#e8a317'
    top: '#c0281c'
    bands: [{from: 0.30, to: 0.70, colour: '#c0281c'}]
    shelf: right
  nescafe:                         # glass jar of instant coffee: dark brown, black lid (hard case)
    shape: cylinder
    size: [0.085, 0.150]
    colour: '#2b1a10'
    top: '#111111'
    bands: [{from: 0.35, to: 0.70, colour: '#5a1712'}]
    shelf: right
  yogurt:                          # white yogurt cup (hard case: white matches any bright hue)
    shape: cylinder
    size: [0.068, 0.075]
    colour: '#f5f5f2'
    top: '#dcdcd8'
    bands: [{from: 0.20, to: 0.40, colour: '#a8c8e8'}]
    shelf: right
  sugar:                           # ceramic sugar pot
    shape: cylinder
    size: [0.090, 0.110]
    colour: '#e6d9bd'
    top: '#8a6a4a'
    bands: [{from: 0.45, to: 0.60, colour: '#8a6a4a'}]
    shelf: right
  mug:                             # black mug, hollow, with a handle (hard case: black)
    shape: cylinder
    size: [0.082, 0.095]
    colour: '#17171a'
    inner: '#222225'
    hollow: {wall: 0.006, bottom: 0.012}
    handle: {extent: 0.032, thickness: 0.010, width: 0.014}
    shelf: right
  cereals:                         # cereal box (A2SN cereals task)
    shape: box
    size: [0.190, 0.070, 0.280]
    colour: '#c8281e'
    top: '#c8281e'
    bands: [{from: 0.50, to: 0.85, colour: '#f2c230'}]
    shelf: left
  teabox:                          # tea bags box: flat violet box with a cream band (shape, hue no object shares)
    shape: box
    size: [0.150, 0.065, 0.080]
    colour: '#5b2a86'
    top: '#5b2a86'
    bands: [{from: 0.35, to: 0.70, colour: '#efe3b4'}]
    shelf: left
  jamjar:                          # glass jar of strawberry jam: crimson, gold lid, white label
    shape: cylinder
    size: [0.072, 0.100]
    colour: '#8c1230'
    top: '#c9a227'
    bands: [{from: 0.30, to: 0.65, colour: '#f2efe6'}]
    shelf: right

# Which kitchen object plays each object name of the A2SN master sequences
# (names the kitchen already has map to themselves).
task_objects:
  milk: lletnostra
  coffee: nescafe
  cacao: colacao

placement:
  task_region: [-0.36, 0.44, -0.32, 0.10]     # where tasks put objects: [x0, x1, y0, y1], within reach
  static_region: [-0.38, 0.46, -0.36, 0.34]   # the static scene: the free worktop between hob and sink
  gap: 0.02                                   # minimum free space between objects

person:                            # the simulated person: right arm and hand (it occludes), torso, head
  stand_y: -0.62                   # shoulder y when standing upright at the table
  shoulder_height: 1.42
  max_lean_y: -0.48                # how far the shoulder may lean over the table
  min_shoulder_height: 1.25
  x_limit: 1.05                    # the person walks along the table within |x| <= this
  upper_arm: 0.32
  forearm: 0.30
  upper_arm_radius: 0.045
  forearm_radius: 0.036
  hand: [0.10, 0.035, 0.085]       # palm length, thickness, width
  body: true                       # render torso and head too
  sleeve_colour: '#3d5a80'
  skin_colour: '#d9a88a'
  hair_colour: '#3b2a1e'

timing:                            # durations of the hand's motions (s)
  reach_s: 1.2
  lift_s: 0.6
  transfer_s: 1.8
  lower_s: 0.6
  retract_s: 1.0
  lead_in_s: 1.0                   # idle time before a task's first motion
  clearance_m: 0.12                # carried objects clear the surfaces by this much
  pour_tilt_deg: 100
