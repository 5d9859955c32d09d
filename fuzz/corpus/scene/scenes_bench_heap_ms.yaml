# The LIGGGHTS 3.8 benchmark bed ../../bench/liggghts/heap_ms.in as a scene: 310 ten-sphere potatoes
# poured into a 0.4 x 0.4 x 1.0 m steel box by random insertion (fix insert/pack ... insert_every 900
# particles_in_region 310 maxattempt 500 orientation random vel constant 0 0 -0.5 overlapcheck yes all_in yes),
# with LIGGGHTS' contact conventions. bench/heap_bench.cpp builds the same model in code for timing.
#   spudsim run scenes/bench/heap_ms.yaml --out /tmp/heap
# The random generators differ (LIGGGHTS' Park-Miller vs the run's std::mt19937_64), so the beds are alike in
# statistics only; `seed` repeats heap_ms.in's insert/pack seed as a label.

materials:                               # by Young's modulus, as LIGGGHTS takes them
  potato: {density: 1048, youngs_modulus: 4.42e6, poisson_ratio: 0.49}    # kg/m^3, Pa
  steel: {density: 7800, youngs_modulus: 2.1e11, poisson_ratio: 0.3}

interactions:                            # coefficientRestitution, coefficientFriction, coefficientRollingFriction
  - {pair: [potato, potato], restitution: 0.79, static_friction: 0.5, rolling_friction: 0.022}
  - {pair: [potato, steel], restitution: 0.71, static_friction: 0.445, rolling_friction: 0.269}

templates:
  # particletemplate/multisphere: two rows of five spheres along x at y = -+5.5 mm; bounding box
  # 90 x 74 x 63 mm; density 1048 kg/m^3 (the potato material's).
  potato:
    material: potato
    unit: mm
    spheres:
      - [-24, -5.5, 0, 21.0]
      - [-12, -5.5, 0, 28.0]
      - [  0, -5.5, 0, 31.5]
      - [ 12, -5.5, 0, 28.0]
      - [ 24, -5.5, 0, 21.0]
      - [-24,  5.5, 0, 21.0]
      - [-12,  5.5, 0, 28.0]
      - [  0,  5.5, 0, 31.5]
      - [ 12,  5.5, 0, 28.0]
      - [ 24,  5.5, 0, 21.0]

# The steel box -0.2 .. 0.2 m in x and y, 0 .. 1 m in z: a floor and four side walls, each a static flat
# rectangle (LIGGGHTS: primitive planes zplane 0, xplane -+0.2, yplane -+0.2; open at the top).
parts:
  - name: floor
    material: steel
    mesh: {rectangle: {size: [0.4, 0.4]}}
  - name: wall_x_minus                   # local x -> world -z, local z -> world x
    material: steel
    mesh: {rectangle: {size: [1.0, 0.4]}}
    pose: {position: [-0.2, 0, 0.5], rotation_deg: {axis: [0, 1, 0], angle: 90}}
  - name: wall_x_plus
    material: steel
    mesh: {rectangle: {size: [1.0, 0.4]}}
    pose: {position: [0.2, 0, 0.5], rotation_deg: {axis: [0, 1, 0], angle: 90}}
  - name: wall_y_minus                   # local y -> world -z, local z -> world y
    material: steel
    mesh: {rectangle: {size: [0.4, 1.0]}}
    pose: {position: [0, -0.2, 0.5], rotation_deg: {axis: [1, 0, 0], angle: -90}}
  - name: wall_y_plus
    material: steel
    mesh: {rectangle: {size: [0.4, 1.0]}}
    pose: {position: [0, 0.2, 0.5], rotation_deg: {axis: [1, 0, 0], angle: -90}}

fill:
  - template: potato
    count: 310                           # particles_in_region 310
    region: {lo: [-0.2, -0.2, 0.0], hi: [0.2, 0.2, 1.0]}    # m, region insreg (the whole box)
    velocity: [0, 0, -0.5]               # m/s, vel constant 0 0 -0.5
    every: 0.0999                        # s, insert_every 900 steps
    overlap_by_spheres: true             # the clumps' own spheres, as LIGGGHTS' multisphere overlapcheck
    max_attempts: 500                    # maxattempt 500 (per clump)

simulation:
  dt: 1.11e-4                            # s, timestep 1.11e-4 (6 % of the Rayleigh time)
  duration: 2.5                          # s: insertion (all 310 in by t = 0.4 s, five passes) and settling
  output_interval: 0.5                   # s
  gravity: [0, 0, -9.81]                 # m/s^2
  seed: 32452867                         # heap_ms.in's insert/pack seed, as a label
  contact:                               # LIGGGHTS 3.8 conventions
    coulomb_cap: tangential_spring
    friction_load: absolute_normal
    clip_attractive_normal: false
    rolling_model: liggghts
