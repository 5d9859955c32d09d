# The default scene (README's first command): 30 potatoes fall into an open steel box and settle (by
# t = 1 s none moves faster than about 2 cm/s). About 3 s on one core.
#
# Schema in brief (src/io/scene.h has the full list; scenes/examples/every_key.yaml uses every key).
# SI units (m, kg, s, Pa, rad/s) unless a `unit` key says otherwise; angles in degrees where the key says _deg.
#   materials:     {builtin: paper_table4, NAME: {density, shear_modulus | youngs_modulus, poisson_ratio}}
#   interactions:  [{pair: [a, b], restitution, static_friction, rolling_friction}]   (builtin covers Table 4)
#   templates:     {NAME: {material, density (optional), unit: m|mm|cm, spheres: [[x, y, z, r], ...]}}
#   parts:         [{name, material, mesh: {file, unit, scale} | {box: {lo, hi}} | {rectangle: {size, cells}},
#                    pose: {position, rotation_deg: {axis, angle}}, motion: {type: static|linear|rotating, ...}}]
#   particles:     [{template, position, rotation_deg: {axis, angle}, velocity, angular_velocity}]
#   fill:          [{template, count, region: {lo, hi}, velocity, every, until, overlap_by_spheres, max_attempts}]
#   simulation:    {dt, duration, output_interval, checkpoint_interval, gravity, seed, max_rayleigh_fraction,
#                   broadphase_margin, contact: {coulomb_cap, friction_load, clip_attractive_normal, rolling_model}}
# Override any value from the command line: spudsim run scenes/default.yaml --set simulation.duration=0.5

# The paper's Table 4 (Shi et al.): potato, steel and plastic, with all their interactions.
materials:
  builtin: paper_table4

templates:
  # The 10-sphere potato of the LIGGGHTS benchmark (shared/bench/liggghts/heap_ms.in): two rows of five
  # along x at y = +-5.5 mm; bounding box 90 x 74 x 63 mm. Mass and inertia come from the sphere union.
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

# An open steel box, 0.4 x 0.4 m inside and 0.4 m high: a floor and four 10 mm walls.
parts:
  - {name: floor, material: steel, mesh: {box: {lo: [-0.21, -0.21, -0.01], hi: [0.21, 0.21, 0.0]}}}
  - {name: wall_x_minus, material: steel, mesh: {box: {lo: [-0.21, -0.21, 0.0], hi: [-0.20, 0.21, 0.4]}}}
  - {name: wall_x_plus, material: steel, mesh: {box: {lo: [0.20, -0.21, 0.0], hi: [0.21, 0.21, 0.4]}}}
  - {name: wall_y_minus, material: steel, mesh: {box: {lo: [-0.20, -0.21, 0.0], hi: [0.20, -0.20, 0.4]}}}
  - {name: wall_y_plus, material: steel, mesh: {box: {lo: [-0.20, 0.20, 0.0], hi: [0.20, 0.21, 0.4]}}}

# 30 potatoes in 3 layers 0.1 m apart (3 x 4, 3 x 4 and 3 x 2 on a grid), each tilted by 4-12 degrees
# about its own axis, alternate layers shifted 10 mm along x. None touch at t = 0 (a test checks it).
particles:
  # layer 1: 12 potatoes at z = 0.07 m
  - {template: potato, position: [-0.130, -0.1425, 0.07], rotation_deg: {axis: [-0.42, -0.83, 0.36], angle: 4.6}}
  - {template: potato, position: [-0.010, -0.1425, 0.07], rotation_deg: {axis: [0.08, -0.29, -0.95], angle: 8.1}}
  - {template: potato, position: [0.110, -0.1425, 0.07], rotation_deg: {axis: [-0.73, -0.10, -0.68], angle: 4.7}}
  - {template: potato, position: [-0.130, -0.0475, 0.07], rotation_deg: {axis: [-0.15, 0.65, -0.75], angle: 5.8}}
  - {template: potato, position: [-0.010, -0.0475, 0.07], rotation_deg: {axis: [0.27, 0.95, 0.16], angle: 7.2}}
  - {template: potato, position: [0.110, -0.0475, 0.07], rotation_deg: {axis: [0.64, -0.61, 0.48], angle: 6.3}}
  - {template: potato, position: [-0.130, 0.0475, 0.07], rotation_deg: {axis: [-0.64, -0.69, -0.34], angle: 10.5}}
  - {template: potato, position: [-0.010, 0.0475, 0.07], rotation_deg: {axis: [-0.89, 0.23, 0.39], angle: 7.0}}
  - {template: potato, position: [0.110, 0.0475, 0.07], rotation_deg: {axis: [0.08, -0.70, -0.71], angle: 5.6}}
  - {template: potato, position: [-0.130, 0.1425, 0.07], rotation_deg: {axis: [0.67, -0.27, -0.69], angle: 8.7}}
  - {template: potato, position: [-0.010, 0.1425, 0.07], rotation_deg: {axis: [-0.13, -0.56, 0.82], angle: 9.6}}
  - {template: potato, position: [0.110, 0.1425, 0.07], rotation_deg: {axis: [-0.96, 0.28, 0.09], angle: 11.0}}
  # layer 2: 12 potatoes at z = 0.17 m
  - {template: potato, position: [-0.110, -0.1425, 0.17], rotation_deg: {axis: [0.40, -0.37, 0.84], angle: 4.9}}
  - {template: potato, position: [0.010, -0.1425, 0.17], rotation_deg: {axis: [-0.19, 0.58, -0.79], angle: 7.9}}
  - {template: potato, position: [0.130, -0.1425, 0.17], rotation_deg: {axis: [-0.83, 0.30, 0.47], angle: 8.6}}
  - {template: potato, position: [-0.110, -0.0475, 0.17], rotation_deg: {axis: [0.81, -0.40, 0.42], angle: 8.8}}
  - {template: potato, position: [0.010, -0.0475, 0.17], rotation_deg: {axis: [0.23, -0.12, 0.97], angle: 11.6}}
  - {template: potato, position: [0.130, -0.0475, 0.17], rotation_deg: {axis: [-0.06, 0.35, -0.94], angle: 9.6}}
  - {template: potato, position: [-0.110, 0.0475, 0.17], rotation_deg: {axis: [0.24, 0.81, 0.53], angle: 6.3}}
  - {template: potato, position: [0.010, 0.0475, 0.17], rotation_deg: {axis: [-0.22, 0.32, -0.92], angle: 7.7}}
  - {template: potato, position: [0.130, 0.0475, 0.17], rotation_deg: {axis: [-0.49, -0.57, -0.66], angle: 10.1}}
  - {template: potato, position: [-0.110, 0.1425, 0.17], rotation_deg: {axis: [-0.80, -0.55, -0.24], angle: 11.0}}
  - {template: potato, position: [0.010, 0.1425, 0.17], rotation_deg: {axis: [-0.99, -0.12, 0.12], angle: 11.1}}
  - {template: potato, position: [0.130, 0.1425, 0.17], rotation_deg: {axis: [0.60, 0.68, -0.42], angle: 7.3}}
  # layer 3: 6 potatoes at z = 0.27 m
  - {template: potato, position: [-0.130, -0.0475, 0.27], rotation_deg: {axis: [-0.23, 0.63, 0.75], angle: 5.2}}
  - {template: potato, position: [-0.010, -0.0475, 0.27], rotation_deg: {axis: [-0.65, -0.54, -0.54], angle: 7.9}}
  - {template: potato, position: [0.110, -0.0475, 0.27], rotation_deg: {axis: [0.16, -0.43, -0.89], angle: 7.4}}
  - {template: potato, position: [-0.130, 0.0475, 0.27], rotation_deg: {axis: [-0.27, 0.14, 0.95], angle: 9.5}}
  - {template: potato, position: [-0.010, 0.0475, 0.27], rotation_deg: {axis: [0.07, 0.55, 0.83], angle: 4.4}}
  - {template: potato, position: [0.110, 0.0475, 0.27], rotation_deg: {axis: [0.65, 0.46, 0.61], angle: 10.4}}

simulation:
  dt: 1.0e-5               # s: 0.5 % of the potato's Rayleigh time (1.9e-3 s at r = 21 mm)
  duration: 1.0            # s
  output_interval: 0.05    # s: 21 frames
  gravity: [0, 0, -9.81]   # m/s^2
  seed: 1
