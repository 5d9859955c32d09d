# A candidate device for issue #17, not yet the baseline: the paper's baseline run (310 potatoes, 0.6 m/s,
# dt 1.11e-4 s, 20 s) on a device whose unstated dimensions were screened on 2026-12-20 and 2026-12-24
# (docs/device.md, "Screening, second round" and "Lone seeds and the bed's level"). Five 20 s runs
# (seeds 1-5) gave D 85.3 % (79.4-92.6), M1 13.0 %, multiples 1.8 %, 1.98 seeds per large spoon (the
# paper's 1.41-2.47), 0-1 strays, no impact above 4.4 J; the shipped baseline gives 51.5 and 66.2 %
# (seeds 1 and 2). What differs from scenes/paper/baseline.yaml, each a choice the paper leaves open:
#   - sprocket I moved back from x = -0.05 to -0.20 m, so the rising run leans about 34 deg back over
#     the bed (the tensioner lifts III), and II raised from z = 0.86 to 0.94 m, so the top run keeps its
#     28-29 deg rise;
#   - the guard round III starts where the spoons leave III (221 deg), the floor at 35 deg, the box's
#     walls 1.40 m high (the fill no longer spills over them), the outlet's sides closed;
#   - the box 0.34 m wide (0.30 in the baseline), which lowers the bed, so that it no longer covers
#     sprocket I; the fill places potatoes over the floor only (fill.over_parts);
#   - the large spoon's end plate reaching 60 mm past its rims (30 mm in the baseline): on the leaning run
#     a lone seed lies against it, and over sprocket I a 30 mm plate let 99 of 100 fly off
#     (spudsim_bench bridging; 60 mm: 1 of 100).
#   spudsim run scenes/paper/candidate_leaning_run.yaml
materials:
  builtin: paper_table4      # Table 4: potato G 1.336 MPa, nu 0.57, 1048 kg/m3; steel; plastic; pairs

# The potato-potato pair first, so a sweep can name it interactions[0] (README "Sweeps").
interactions:
  - {pair: [potato, potato], restitution: 0.79, static_friction: 0.483, rolling_friction: 0.022}

templates:
  # The paper's three shapes (round : oval : irregular = 238 : 233 : 29), each a closed mesh of the shape
  # (src/device/potato_shapes.h; round 82 x 75.5 x 65, oval 97.2 x 72.5 x 61, irregular 89.5 x 74 x 63
  # mm, so the mix's mean is the paper's 89.5 x 74 x 63 mm) filled with 10 overlapping spheres; the
  # density is scaled so each clump's mass is 1048 kg/m3 x the mesh volume. The run report prints each
  # fill's volume and inertia errors.
  potato_round: {material: potato, shape: round, fill: {spheres: 10}}
  potato_oval: {material: potato, shape: oval, fill: {spheres: 10}}
  potato_irregular: {material: potato, shape: irregular, fill: {spheres: 10}}

device:
  chain:
    speed: 0.6                 # m/s (paper)
    speed_model: chordal       # the drive sprocket turns uniformly; chain speed varies by 1 - cos(pi/12)
    path_model: link_polygon
    drive: I
    # Choice (the paper gives no sprocket sizes or positions; see src/device/metering_device.h): I and
    # II with 24 teeth, so the small spoon keeps its seed over them; III at the bottom takes up the chain
    # to exactly 72 x 25.4 = 1828.8 mm.
    sprockets:
      - {name: III, centre: [0.0, 0.15], teeth: 15}
      - {name: I, centre: [-0.20, 0.74], teeth: 24}     # baseline: [-0.05, 0.74]
      - {name: II, centre: [0.17, 0.94], teeth: 24}     # baseline: [0.17, 0.86]
    tensioner: {sprocket: III, direction: [0, -1]}
  spoons:
    count: 12                  # paper
    every_links: 6             # 152.4 mm (paper)
    material: plastic          # choice: moulded plastic spoons
    # SpoonAssemblyDims (src/device/device_geometry.h): the defaults but the end plate (baseline 0.030)
    dimensions: {end_plate_lip: 0.060}
  # DeviceLayoutDims (src/device/device_geometry.h); the keys not given keep their defaults.
  layout:
    box_width: 0.34            # baseline 0.30; screened 0.30-0.38 (docs/device.md)
    floor_slope_deg: 35        # baseline 15; screened 15-35 (docs/device.md)
    box_top: 1.40              # baseline 1.10: the fill region reaches 1.40 m
    guard_start_deg: 221       # baseline 185: where the spoons leave III for the leaning rising run
    close_outlet_sides: true   # baseline off: no potato creeps round the bottom into the outlet
  build_parts: {material: steel, parts: [seed_box, chain_rack, seed_separator, carrying_box]}
  forward_speed_ratio: 2.17    # forward 0.56-1.39 m/s for chain 0.26-0.64 m/s (paper)

fill:
  - templates: {potato_round: 238, potato_oval: 233, potato_irregular: 29}
    count: 310                 # paper: 310 potatoes generated in the seed box within 1 s
    # Inside the seed box's walls (x, y), from above its floor to above its top; clumps tested sphere by
    # sphere, thrown down at 1.5 m/s, a pass every 0.1 s: all 310 are in by 0.2 s (the run log says).
    region: {lo: [-0.80, -0.16, 0.45], hi: [-0.22, 0.16, 1.40]}
    velocity: [0, 0, -1.5]
    overlap_by_spheres: true
    over_parts: true           # nothing under the sloping floor
    every: 0.1
    until: 0.95

simulation:
  dt: 1.11e-4                  # s (paper)
  duration: 20.0               # s (paper)
  output_interval: 0.1
  seed: 1
