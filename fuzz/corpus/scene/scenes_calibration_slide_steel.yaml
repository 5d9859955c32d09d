# Sliding-friction device (paper Fig 4, Eq 17, Table 1): one potato on a steel plate, pulled
# horizontally by a force that grows slowly (the bench fills a bucket on the wire with water); the
# static friction is F / G at the moment the potato has moved 1 mm along the pull (the bench's
# photoelectric sensor sits about 1 mm ahead of it). `spudsim calibrate slide` runs replicate potatoes
# (each seed drops one potato of the mix in a random orientation) for several values of the pair's
# static friction and finds the one that reproduces the bench's Table 1 value.
#   spudsim calibrate slide scenes/calibration/slide_steel.yaml
# Choices where the paper is silent: the pull grows at 0.25 N/s (a potato of 0.2-0.3 kg, G 2-3 N, slides
# at SF 0.6 within about 7 s; slow against the contact's settling, so the onset is quasi-static), it acts
# 3 mm above the plate on the vertical through the centre of mass (the bench's wire is "aligned
# horizontally to the potato"; pulled at its centre of mass instead, a 10-sphere potato resting on one
# sphere rolls at F / G ~ 0.1 and one on two tips before it slides: docs/calibration.md), starts at 0.8 s
# when the dropped potato has settled, and the plate is 0.6 x 0.4 m.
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
  - {name: plate, material: steel, mesh: {rectangle: {size: [0.6, 0.4], cells: [6, 4]}}}

fill:
  - templates: {potato_round: 238, potato_oval: 233, potato_irregular: 29}
    count: 1
    region: {lo: [-0.06, -0.06, 0.0], hi: [0.06, 0.06, 0.125]}
    overlap_by_spheres: true

loads:
  # The wire's pull on clump 0 (the one potato): +x, 0 until 0.8 s, then 0.25 N/s, 3 mm above the plate.
  - {clump: 0, direction: [1, 0, 0], rate: 0.25, from: 0.8, at_height: 0.003}

simulation:
  dt: 1.11e-4
  duration: 7.5
  output_interval: 0.01        # the pull grows 2.5 mN between frames: 0.1 % of the weight
  seed: 1
