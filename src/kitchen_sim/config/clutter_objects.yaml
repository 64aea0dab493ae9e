# Generic groceries of a crowded table (kitchen_sim --task clutter): boxes and cans of
# sizes and colours the kitchen's own objects do not have. Same format as the objects
# of kitchen.yaml, without a shelf: they exist only on the table of a clutter scene,
# after the kitchen's objects (labels continue theirs). Sizes in metres: box [x, y, z],
# cylinder [diameter, height].
objects:
  biscuits:                        # flat biscuit box: others get stacked on it
    shape: box
    size: [0.210, 0.140, 0.060]
    colour: '#d9822b'
    top: '#d9822b'
    bands: [{from: 0.30, to: 0.70, colour: '#5a2d0c'}]
  chocolates:                      # flat box of chocolates
    shape: box
    size: [0.160, 0.160, 0.045]
    colour: '#6b1f3a'
    top: '#6b1f3a'
  rice:                            # rice packet standing
    shape: box
    size: [0.120, 0.060, 0.200]
    colour: '#f0e6c8'
    bands: [{from: 0.40, to: 0.80, colour: '#1f7a4d'}]
  tissues:                         # tissue box
    shape: box
    size: [0.230, 0.120, 0.090]
    colour: '#7fb3d5'
    top: '#e8f1f8'
  stock:                           # small stock-cube box
    shape: box
    size: [0.090, 0.050, 0.070]
    colour: '#2d6a2d'
    top: '#e2b400'
  tomatoes:                        # tin of tomatoes
    shape: cylinder
    size: [0.074, 0.110]
    colour: '#b3261e'
    top: '#a8a8a8'
    bands: [{from: 0.20, to: 0.80, colour: '#e8e0c0'}]
  tuna:                            # flat tuna tin
    shape: cylinder
    size: [0.085, 0.040]
    colour: '#1c5fa8'
    top: '#b4b4b4'
  soda:                            # drink can
    shape: cylinder
    size: [0.066, 0.122]
    colour: '#2a9d8f'
    top: '#c8c8c8'
  coffeetin:                       # large coffee tin
    shape: cylinder
    size: [0.125, 0.135]
    colour: '#3b3b8f'
    top: '#202020'
    bands: [{from: 0.30, to: 0.60, colour: '#e9c46a'}]
