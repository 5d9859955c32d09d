# A small scene that uses every key of the schema (src/io/scene.h), as a reference to copy from.
# Potatoes (clumps of spheres as written, a built-in shape and a mesh file filled with spheres, the
# latter in two random sizes) drop onto a tilted chute (a mesh file), past a rotating paddle and a pushing
# plate, into a steel tray; two random fills (one template, and a mix) add more from above. SI units unless
# a `unit` key says otherwise; angles in degrees.
#   spudsim run scenes/examples/every_key.yaml --out out/every_key

materials:
  builtin: paper_table4                  # potato, steel, plastic and their six interactions (Table 4)
  rubber:                                # a user material given by Young's modulus ...
    density: 1100                        # kg/m^3
    youngs_modulus: 5.0e6                # Pa
    poisson_ratio: 0.45
  tough_plastic:                         # ... and one given by shear modulus, as EDEM takes it
    density: 1250                        # kg/m^3
    shear_modulus: 8.0e8                 # Pa
    poisson_ratio: 0.38

interactions:                            # pairs not covered by the builtin table (a listed pair overrides it)
  - {pair: [potato, rubber], restitution: 0.6, static_friction: 0.7, rolling_friction: 0.05}
  - {pair: [potato, tough_plastic], restitution: 0.65, static_friction: 0.5, rolling_friction: 0.3}
  - {pair: [potato, potato], restitution: 0.79, static_friction: 0.45, rolling_friction: 0.022}

templates:
  potato_small:                          # three spheres in a row, in mm
    material: potato
    unit: mm
    spheres:
      - [-12, 0, 0, 15]
      - [0, 0, 0, 18]
      - [12, 0, 0, 15]
  potato_round:                          # one sphere, in m, with its own density
    material: potato
    density: 1080                        # kg/m^3, instead of the material's 1048
    spheres: [[0, 0, 0, 0.02]]
  potato_shape:                          # a built-in potato shape mesh filled with spheres
    material: potato
    shape: irregular                     # or round, oval (src/device/potato_shapes.h)
    dimensions: [0.05, 0.04, 0.035]      # m, L x W x T (default: the paper's, paper_shape_dimensions)
    resolution: 6                        # mesh: 12 latitude bands x 24 segments
    fill:
      spheres: 6                         # inscribed spheres chosen by greedy coverage (src/device/sphere_fill.h)
      cell: 0.0025                       # m, voxel edge (default: smallest extent / 40)
      radius_scale: 1.0                  # > 1 inflates the spheres (they then protrude)
      match_mass: true                   # density x mesh volume / clump volume: mass = 1048 x mesh volume
  potato_cad:                            # a closed mesh file filled with spheres, in 2 random sizes
    material: potato
    mesh: {file: ../../models/potatoes/potato_oval.obj, unit: mm, scale: 0.5}   # 48.6 x 36.3 x 30.5 mm
    fill: {spheres: 8, cell: 0.0015}
    size_sd: [0.003, 0.002, 0.002]       # m, SD of L, W, T (normal, truncated at 2 SD; seeded from `seed`)
    size_variants: 2                     # templates potato_cad#0 and potato_cad#1, each filled anew

parts:
  - name: tray                           # the floor: a rectangle mesh split into cells
    material: steel
    mesh: {rectangle: {size: [0.5, 0.3], cells: [5, 3]}}        # m
    pose: {position: [0.1, 0, 0]}
    motion: {type: static}
  - name: chute                          # a mesh file, in mm, tilted 20 degrees about y
    material: tough_plastic
    mesh: {file: ../../tests/data/chute_mm.obj, unit: mm, scale: 1.0}
    pose:
      position: [0, 0, 0.15]
      rotation_deg: {axis: [0, 1, 0], angle: 20}
  - name: paddle                         # a box spinning about a vertical axis through its centre
    material: rubber
    mesh: {box: {lo: [-0.06, -0.005, 0.0], hi: [0.06, 0.005, 0.03]}}
    pose: {position: [0.2, 0, 0.0]}
    motion: {type: rotating, pivot: [0.2, 0, 0], axis: [0, 0, 1], rate: 6.28}    # rad/s
  - name: pusher                         # a plate moving at constant velocity
    material: steel
    mesh: {box: {lo: [0, -0.1, 0], hi: [0.005, 0.1, 0.05]}}
    pose: {position: [-0.14, 0, 0]}
    motion: {type: linear, velocity: [0.05, 0, 0]}                # m/s

particles:
  - {template: potato_small, position: [-0.05, 0, 0.25]}
  - template: potato_small
    position: [-0.05, 0.06, 0.25]        # m, of the frame the spheres were written in
    rotation_deg: {axis: [0, 0, 1], angle: 30}
    velocity: [0.1, 0, 0]                # m/s
    angular_velocity: [0, 0, 2]          # rad/s
  - {template: potato_round, position: [-0.05, -0.06, 0.26]}

fill:                                    # random insertions during the run, drawn from the run's RNG (seed)
  - template: potato_small
    count: 6                             # clumps wanted in total from this entry
    region: {lo: [-0.12, -0.08, 0.3], hi: [0.0, 0.08, 0.4]}    # m; each clump's bounding sphere stays inside
    velocity: [0, 0, -0.2]               # m/s (default 0); orientations are uniformly random
    every: 0.05                          # s: a pass at t = 0 and again every 0.05 s until 6 are in
    until: 0.15                          # s: no pass after this time
    overlap_by_spheres: true             # test the clumps' own spheres, not their bounding spheres
    max_attempts: 200                    # candidates per clump still wanted, in each pass
  - templates: {potato_small: 2, potato_shape: 1, potato_cad: 1}   # a mix instead of `template`: each clump's
    count: 4                             # template drawn with these weights (potato_cad: 1/2 to each variant)
    region: {lo: [0.05, -0.08, 0.3], hi: [0.17, 0.08, 0.4]}   # m

loads:                                   # prescribed forces on single clumps (the sliding-friction device's pull)
  - clump: 1                             # persistent id: particles in file order, then each fill's block
    direction: [1, 0, 0]                 # world frame (normalised)
    rate: 0.5                            # N/s: the force grows linearly...
    from: 0.05                           # s: ...from this time (0 before)
    initial: 0.0                         # N at `from`
    max: 0.04                            # N: and stops growing here
    at: [0, 0, 0.01]                     # m, body frame (from the centre of mass): gives a lever torque

simulation:
  dt: 2.0e-5                             # s; checked against max_rayleigh_fraction of the Rayleigh time
  duration: 0.2                          # s
  output_interval: 0.01                  # s
  checkpoint_interval: 0.1               # s; a checkpoint is also written at the end
  gravity: [0, 0, -9.81]                 # m/s^2
  seed: 7                                # the run's random stream (std::mt19937_64)
  max_rayleigh_fraction: 0.4
  broadphase_margin: 0.002               # m
  friction_variability: {static_cv: 0.06, rolling_cv: 0.2}   # per-potato factors 1 + cv z (off by default)
  contact:
    coulomb_cap: tangential_spring       # or total_tangential
    friction_load: compressive_only      # or absolute_normal
    clip_attractive_normal: false
    rolling_model: edem                  # or liggghts
  guard:                                 # the blow-up guard (run/blow_up_guard.h); these are its defaults
    mode: stop                           # stop (checkpoint, last frame, exit 3), warn (a line a clump) or off
    max_speed: 50                        # m/s, of any clump
    max_overlap: 0.2                     # of the smaller sphere radius, any contact
    max_step_travel: 0.5                 # of the clump's smallest sphere radius, in one step (tunnelling)
