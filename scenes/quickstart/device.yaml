# The quickstart (README's first command): the paper's metering device in steady state, in under a minute.
# The paper's baseline (scenes/paper/baseline.yaml: the same device, potatoes, contact law and dt) continued
# from its committed checkpoint at t = 8 s, after 7 s of metering (tests/data/baseline_8s.bin, which the
# regression tests use too), for 6 s: about two chain laps, 24 spoon passages. It prints D, M1 and the
# stage table and writes out/device/frame_t14.000s.png, a picture of the last frame. A test checks that the checkpoint still loads into
# this scene, and that this scene is the baseline but for how long it runs and where it starts.
#   ./build/spudsim run scenes/quickstart/device.yaml
# Everything below `simulation:` is scenes/paper/baseline.yaml's, byte for byte.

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

# Static parts: made by `spudsim generate-models` for the default chain below (src/device/device_geometry.h).
# Material choices (the paper names none per part): steel sheet for the boxes, racks and separator.
parts:
  - {name: seed_box, material: steel, mesh: {file: ../../models/device/seed_box.obj, unit: mm}}
  - {name: chain_rack, material: steel, mesh: {file: ../../models/device/chain_rack.obj, unit: mm}}
  - {name: seed_separator, material: steel, mesh: {file: ../../models/device/seed_separator.obj, unit: mm}}
  - {name: carrying_box, material: steel, mesh: {file: ../../models/device/carrying_box.obj, unit: mm}}
  # Optional, off: plates beside the spoons round sprocket I (models/device/spoon_guides.obj). They keep a
  # seed from rolling off the 59 mm large spoon sideways over the sprocket, but their entry pinches
  # potatoes lying across the spoon against it (10 m/s shots, 13-16 J impacts): docs/device.md.
  # - {name: spoon_guides, material: steel, mesh: {file: ../../models/device/spoon_guides.obj, unit: mm}}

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
      - {name: I, centre: [-0.05, 0.74], teeth: 24}
      - {name: II, centre: [0.17, 0.86], teeth: 24}
    tensioner: {sprocket: III, direction: [0, -1]}
  spoons:
    count: 12                  # paper
    every_links: 6             # 152.4 mm (paper)
    material: plastic          # choice: moulded plastic spoons
    mesh: {file: ../../models/device/spoon_assembly.obj, unit: mm}
  forward_speed_ratio: 2.17    # forward 0.56-1.39 m/s for chain 0.26-0.64 m/s (paper)

fill:
  - templates: {potato_round: 238, potato_oval: 233, potato_irregular: 29}
    count: 310                 # paper: 310 potatoes generated in the seed box within 1 s
    # Inside the seed box's walls (x, y), from above its floor to above its top; clumps tested sphere by
    # sphere, thrown down at 1.5 m/s, a pass every 0.1 s: all 310 are in by 0.2 s (the run log says).
    region: {lo: [-0.80, -0.14, 0.45], hi: [-0.22, 0.14, 1.40]}
    velocity: [0, 0, -1.5]
    overlap_by_spheres: true
    every: 0.1
    until: 0.95

simulation:
  dt: 1.11e-4                  # s (paper)
  duration: 14.0               # s: from t = 8 s (restart_from) to 14 s
  restart_from: ../../tests/data/baseline_8s.bin
  output_interval: 0.1
  seed: 1
