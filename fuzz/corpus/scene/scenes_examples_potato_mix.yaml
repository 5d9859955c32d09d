# The paper's three seed-potato shapes (Shi et al.: round : oval : irregular = 238 : 233 : 29 of 500
# measured seeds) as multi-sphere clumps filled from the built-in shape meshes, 10 spheres each, and 60 of
# them filled at random into a steel box in that mix; they fall and settle for 0.5 s.
#   spudsim run scenes/examples/potato_mix.yaml
# The run report prints each template's fill (volume and inertia errors, protrusion, density scale).

materials:
  builtin: paper_table4

templates:
  # Mesh: device/potato_shapes.h at paper_shape_dimensions (round 82 x 75.5 x 65 mm, oval 97.2 x 72.5 x
  # 61 mm, irregular 89.5 x 74 x 63 mm), resolution 10 (the meshes of models/potatoes/). Fill: 10 inscribed
  # spheres (cell = T / 40), density scaled so each clump's mass is 1048 kg/m^3 x its mesh volume.
  potato_round:
    material: potato
    shape: round
    fill: {spheres: 10}
  potato_oval:
    material: potato
    shape: oval
    fill: {spheres: 10}
  potato_irregular:
    material: potato
    shape: irregular
    fill: {spheres: 10}

# An open steel box, 0.4 x 0.4 m inside and 0.5 m high: a floor and four 10 mm walls.
parts:
  - {name: floor, material: steel, mesh: {box: {lo: [-0.21, -0.21, -0.01], hi: [0.21, 0.21, 0.0]}}}
  - {name: wall_x_minus, material: steel, mesh: {box: {lo: [-0.21, -0.21, 0.0], hi: [-0.20, 0.21, 0.5]}}}
  - {name: wall_x_plus, material: steel, mesh: {box: {lo: [0.20, -0.21, 0.0], hi: [0.21, 0.21, 0.5]}}}
  - {name: wall_y_minus, material: steel, mesh: {box: {lo: [-0.20, -0.21, 0.0], hi: [0.20, -0.20, 0.5]}}}
  - {name: wall_y_plus, material: steel, mesh: {box: {lo: [-0.20, 0.20, 0.0], hi: [0.20, 0.21, 0.5]}}}

fill:
  # Each clump's template drawn from the run's RNG with weights 238 : 233 : 29; a pass every 0.1 s until
  # all 60 are in (the first places most of them; the rest once the bed has fallen).
  - templates: {potato_round: 238, potato_oval: 233, potato_irregular: 29}
    count: 60
    region: {lo: [-0.2, -0.2, 0.0], hi: [0.2, 0.2, 0.5]}
    overlap_by_spheres: true
    every: 0.1

simulation:
  dt: 1.0e-4               # s: about 7 % of the Rayleigh time of the smallest sphere (the run report says)
  duration: 0.5            # s
  output_interval: 0.05    # s
  seed: 1
