# Drop test (paper Fig 5, Eq 18, Table 2): one potato released from rest with its lowest point about
# 600 mm above a soil plate (600-640 mm, by its random orientation); e = sqrt(h / H) from the centre of
# mass's fall and rebound. `spudsim calibrate drop` runs replicate potatoes for several values of the pair
# restitution given to the contact law, to show how it maps to the rebound a multi-sphere potato shows.
#   spudsim calibrate drop scenes/calibration/drop_soil.yaml
materials:
  builtin: paper_table4
  # Soil (sandy loam; not in Table 4): a choice of the order DEM soil models take (Young's modulus
  # 1-10 MPa for loose loam); its softness, not its value, makes the soil rebound low, and the drop
  # calibration fits the pair restitution to the bench anyway.
  soil: {density: 1500, shear_modulus: 1.0e6, poisson_ratio: 0.3}

# The pair the plate tests first, so the command can name it interactions[0]. The paper gives no
# potato-soil coefficients (Table 2 measures only the rebound, e 0.15 on soil): these are choices, and the
# drop calibration sweeps the restitution to find the one that gives the bench's rebound. SF 0.5 and
# RF 0.3 are of the order of the paper's potato-plastic values; neither matters to a vertical drop.
interactions:
  - {pair: [potato, soil], restitution: 0.3, static_friction: 0.5, rolling_friction: 0.3}

templates:
  potato_round: {material: potato, shape: round, fill: {spheres: 10}}
  potato_oval: {material: potato, shape: oval, fill: {spheres: 10}}
  potato_irregular: {material: potato, shape: irregular, fill: {spheres: 10}}

parts:
  - {name: plate, material: soil, mesh: {rectangle: {size: [1.0, 1.0], cells: [4, 4]}}}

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
