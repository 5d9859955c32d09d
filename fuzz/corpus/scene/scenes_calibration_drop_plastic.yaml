# Drop test (paper Fig 5, Eq 18, Table 2): one potato released from rest with its lowest point about
# 600 mm above a plastic plate (600-640 mm, by its random orientation); e = sqrt(h / H) from the centre of
# mass's fall and rebound. `spudsim calibrate drop` runs replicate potatoes for several values of the pair
# restitution given to the contact law, to show how it maps to the rebound a multi-sphere potato shows.
#   spudsim calibrate drop scenes/calibration/drop_plastic.yaml
materials:
  builtin: paper_table4

# The pair the plate tests first, so the command can name it interactions[0]: Table 4's potato-plastic.
interactions:
  - {pair: [potato, plastic], restitution: 0.66, static_friction: 0.517, rolling_friction: 0.301}

templates:
  potato_round: {material: potato, shape: round, fill: {spheres: 10}}
  potato_oval: {material: potato, shape: oval, fill: {spheres: 10}}
  potato_irregular: {material: potato, shape: irregular, fill: {spheres: 10}}

parts:
  - {name: plate, material: plastic, mesh: {rectangle: {size: [1.0, 1.0], cells: [4, 4]}}}

fill:
  - templates: {potato_round: 238, potato_oval: 233, potato_irregular: 29}
    count: 1
    # The bounding sphere (radius up to 50.3 mm) inside 600-702 mm: the lowest point 600-640 mm up.
    region: {lo: [-0.06, -0.06, 0.60], hi: [0.06, 0.06, 0.702]}
    overlap_by_spheres: true

simulation:
  dt: 1.11e-4
  duration: 0.8                # the fall takes 0.35 s, a rebound of e 0.9 peaks by 0.7 s
  output_interval: 0.001       # 1 ms: the lowest point and the peak by the frames (drop_rebound.h)
  seed: 1
