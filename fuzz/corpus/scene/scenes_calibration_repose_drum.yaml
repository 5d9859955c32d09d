# Angle of repose (paper "Prediction of RF between particles", Figs 7-8): potatoes in a steel drum
# 220 mm in diameter and 300 mm high standing on a steel plate; the drum is lifted and the potatoes
# slump into a heap whose angle `spudsim calibrate repose` measures from the last frame.
#   spudsim run scenes/calibration/repose_drum.yaml            one heap
#   spudsim calibrate repose scenes/calibration/repose_drum.yaml    the RF sweep, the Eq 19 fit and its inversion
# Choices where the paper is silent, each a parameter here:
#   - 30 potatoes: enough to fill the drum about level (30 x 0.22 L at ~0.6 solid fraction ~ 11 L, the
#     drum's volume); the paper gives no count, and its heap (436 mm base, 99 mm high) is about one layer.
#   - lifting at 0.05 m/s, a typical slow lift of repose tests (the paper gives no speed), from t = 2.5 s
#     (the fill is in by 1.5 s and settled by 2.5 s) to 9.5 s (0.35 m, clear of the 0.3 m drum); the
#     heap then settles until 12 s.
materials:
  builtin: paper_table4

# The potato-potato pair first, so `calibrate repose` (and sweeps) can name it interactions[0].
interactions:
  - {pair: [potato, potato], restitution: 0.79, static_friction: 0.483, rolling_friction: 0.022}

templates:
  potato_round: {material: potato, shape: round, fill: {spheres: 10}}
  potato_oval: {material: potato, shape: oval, fill: {spheres: 10}}
  potato_irregular: {material: potato, shape: irregular, fill: {spheres: 10}}

parts:
  - {name: plate, material: steel, mesh: {rectangle: {size: [1.2, 1.2], cells: [12, 12]}}}
  - name: drum
    material: steel
    mesh: {tube: {radius: 0.11, height: 0.30, segments: 64}}
    motion: {type: linear, velocity: [0, 0, 0.05], from: 2.5, until: 9.5}

fill:
  - templates: {potato_round: 238, potato_oval: 233, potato_irregular: 29}
    count: 30
    # Above the drum, inside the square inscribed in its mouth: the potatoes fall in.
    region: {lo: [-0.077, -0.077, 0.31], hi: [0.077, 0.077, 1.20]}
    velocity: [0, 0, -0.5]
    overlap_by_spheres: true
    every: 0.3
    until: 1.5

simulation:
  dt: 1.11e-4                  # s, as the metering runs
  duration: 12.0
  output_interval: 0.5
  seed: 1
