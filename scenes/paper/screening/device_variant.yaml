# The baseline device with every dimension a key: the static parts and the spoon assemblies are built
# from `device.layout` and `device.spoons.dimensions` when the scene loads, so `--set` describes a device
# variant (scenes/paper/screening/screen.sh). At the defaults it is scenes/paper/baseline.yaml.
# The paper's baseline metering run (Shi et al., "Potato metering device" and Table 4): the cross-bridge
# device with 12 spoon assemblies on a 72-link chain at 0.6 m/s, 310 potatoes filled into the seed box
# within the first second, dt 1.11e-4 s, 20 s.
#   spudsim run scenes/paper/baseline.yaml
# Every dimension the paper does not give is a choice, written next to it here or in src/device/.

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
      - {name: I, centre: [-0.05, 0.74], teeth: 24}
      - {name: II, centre: [0.17, 0.86], teeth: 24}
    tensioner: {sprocket: III, direction: [0, -1]}
  spoons:
    count: 12                  # paper
    every_links: 6             # 152.4 mm (paper)
    material: plastic          # choice: moulded plastic spoons
    dimensions: {}             # SpoonAssemblyDims (src/device/device_geometry.h): the defaults
  layout: {}                   # DeviceLayoutDims (src/device/device_geometry.h): the defaults
  build_parts: {material: steel, parts: [seed_box, chain_rack, seed_separator, carrying_box]}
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
  duration: 20.0               # s (paper)
  output_interval: 0.1
  seed: 1
