# Inclined plane (paper Fig 6, Table 3): one potato on a steel plate that tilts slowly; the plate angle at
# which the potato starts to roll. `spudsim calibrate incline` runs replicate potatoes (each seed drops
# one potato of the mix in a random orientation) with the scene's rolling friction and with none, to
# separate what the contact law holds from what the shape holds.
#   spudsim calibrate incline scenes/calibration/incline_steel.yaml
# Choices where the paper is silent: the tilt rate 2 degrees/s (slow against the potato's settling, fast
# enough to reach 45 degrees in 22.5 s), the plate 0.6 x 0.4 m, the drop of a few mm onto the plate.
materials:
  builtin: paper_table4

# The pair the plate tests first, so the command can name it interactions[0]: Table 4's potato-steel
# values (e 0.71, SF 0.445, RF 0.269).
interactions:
  - {pair: [potato, steel], restitution: 0.71, static_friction: 0.445, rolling_friction: 0.269}

templates:
  potato_round: {material: potato, shape: round, fill: {spheres: 10}}
  potato_oval: {material: potato, shape: oval, fill: {spheres: 10}}
  potato_irregular: {material: potato, shape: irregular, fill: {spheres: 10}}

parts:
  - name: plate
    material: steel
    mesh: {rectangle: {size: [0.6, 0.4], cells: [6, 4]}}
    # Tilting about the y axis at 2 degrees/s (0.0349066 rad/s), from t = 0.
    motion: {type: rotating, pivot: [0, 0, 0], axis: [0, 1, 0], rate: 0.0349066}

fill:
  - templates: {potato_round: 238, potato_oval: 233, potato_irregular: 29}
    count: 1
    region: {lo: [-0.06, -0.06, 0.0], hi: [0.06, 0.06, 0.125]}
    overlap_by_spheres: true

simulation:
  dt: 1.11e-4
  duration: 22.5
  output_interval: 0.05
  seed: 1
