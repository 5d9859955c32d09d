# A candidate device for issue #17, not yet the baseline: the leaning-run candidate
# (candidate_leaning_run.yaml) with hopper sides in the seed box, the 30 mm end plate, a 30-tooth
# sprocket I and sloped decks beside the carrying box's mouth. Measured on 2026-12-25 (docs/device.md,
# "The closing cell over sprocket I"), ten 20 s runs, seeds 1-10: D 94.6 % (89.6-97.0), M1 3.7 %,
# multiples 1.6 %, 3.87 seeds per large spoon, 0 strays, none stopped by the blow-up guard; the 95th
# percentile of each potato's largest impact 0.50-0.61 J and the largest impact 2.27 J. Seeds 1-5:
# D 94.9 %, M1 3.6 %. With a 24-tooth I and flat decks (the version of the day's second session): D 96.4 %
# over 9 complete runs, but one potato shot out at 8.5 J and one run stopped by a pinch at sprocket II.
# What differs from candidate_leaning_run.yaml, each a choice the paper leaves open:
#   - hopper sides (device.layout.hopper_*): two plates rising at 45 deg from a lane 0.09 m wide along
#     the floor and the guard to the side walls, so that the bed beside the spoons' 59 mm lane feeds into
#     it (the paper: the seed population "converges from top to bottom at the seed spoon assembly");
#   - the large spoon's end plate reaching 30 mm past its rims (the shipped baseline's; 60 mm in the
#     leaning candidate): a 60 mm plate stands 90 mm from the small spoon's front rim, and an oval potato
#     (97 mm long) jams lengthwise between the two and rides round sprocket III (traced, docs/device.md).
#     The price: on this leaning run a lone seed goes over the 30 mm plate round sprocket I (the
#     single-seed bench keeps 1 of 100); in the bed a spoon leaves with 2-3 potatoes, which hold it in.
#   - sprocket I with 30 teeth instead of 24 (below, next to it: the cell between two assemblies closes
#     less sharply as they leave I for the top run);
#   - the decks beside the carrying box's mouth rising at 45 deg (device.layout.carrying_lead_in_deg).
# Everything else is candidate_leaning_run.yaml's (its own header lists how that differs from the baseline).
#   spudsim run scenes/paper/candidate_hopper.yaml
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
      # I with 30 teeth (24 in the leaning candidate and the baseline): on 24 teeth consecutive assemblies
      # stand 90 deg apart, and as they leave I for the top run the cell between them closes on the
      # potatoes in it (one was squeezed 8.6 mm and shot out at 8.5 J, docs/device.md); on 30, 72 deg.
      # Plausible: 15-36 teeth (the paper gives no sprocket sizes); 27 was worse than both (5 seeds).
      - {name: I, centre: [-0.20, 0.74], teeth: 30}     # baseline: [-0.05, 0.74], 24 teeth
      - {name: II, centre: [0.17, 0.94], teeth: 24}     # baseline: [0.17, 0.86]
    tensioner: {sprocket: III, direction: [0, -1]}
  spoons:
    count: 12                  # paper
    every_links: 6             # 152.4 mm (paper)
    material: plastic          # choice: moulded plastic spoons
    # SpoonAssemblyDims (src/device/device_geometry.h): the defaults
    dimensions: {end_plate_lip: 0.030}     # the leaning candidate's: 0.060
  # DeviceLayoutDims (src/device/device_geometry.h); the keys not given keep their defaults.
  layout:
    box_width: 0.34            # baseline 0.30; screened 0.30-0.38 (docs/device.md)
    floor_slope_deg: 35        # baseline 15; screened 15-35 (docs/device.md)
    box_top: 1.40              # baseline 1.10: the fill region reaches 1.40 m
    guard_start_deg: 221       # baseline 185: where the spoons leave III for the leaning rising run
    close_outlet_sides: true   # baseline off: no potato creeps round the bottom into the outlet
    hopper_side_slope_deg: 45  # baseline 0 (flat floor); screened 0, 30, 45 (docs/device.md)
    hopper_lane_width: 0.09    # m, the floor's strip under the spoons; screened 0.09, 0.11
    carrying_lead_in_deg: 45   # baseline 0 (flat decks beside the carrying box's mouth); flat, a potato
                               # overhanging a spoon was pinched on a deck's edge in 2 of 10 runs at RF 0.12
                               # or SF 1.0, none of 10 with 45 deg (docs/device.md); a plate closes the slot
                               # under the rising decks' rear edges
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
