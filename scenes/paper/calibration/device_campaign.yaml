# The device calibration of issue #17 (docs/calibration.md, "The device against the paper's simulation"):
# the free dimensions of scenes/paper/candidate_hopper.yaml against the paper's own EDEM results.
#   spudsim calibrate device scenes/paper/calibration/device_campaign.yaml --stage screen    # 132 runs
#   spudsim calibrate device scenes/paper/calibration/device_campaign.yaml --stage explore   # 64 runs
#   spudsim calibrate device scenes/paper/calibration/device_campaign.yaml --stage fit
#   spudsim calibrate device scenes/paper/calibration/device_campaign.yaml --stage predict   # 35 runs
# A run of 20 s takes about a minute of one core; each stage resumes where an interrupted call stopped.
scene: ../candidate_hopper.yaml
replicates: 1          # per design and level: the emulators' nugget takes the run-to-run noise
first_seed: 1
parameters:
  - key: device.spoons.dimensions.large_spoon_depth
    low: 0.022
    high: 0.0295
    base: 0.022
    why: "'semicylindrical, diameter 59 mm, thickness 22 mm': a 22 mm-deep segment up to a true half cylinder (29.5 mm)"
  - key: device.spoons.dimensions.end_plate_lip
    low: 0.02
    high: 0.07
    base: 0.03
    why: "not in the paper; from a plate that stops a seed sliding outward over sprocket I up to a potato's thickness (61-75 mm)"
  - key: device.spoons.dimensions.large_spoon_tilt_deg
    low: 0
    high: 40
    base: 0
    why: "'vertically facing each other' (no angle given); past 40 deg the trough closes over the small spoon"
  - key: device.spoons.dimensions.small_spoon_offset
    low: 0.015
    high: 0.04
    base: 0.0295
    why: "not in the paper; the cup's centre from half its radius to past its radius ahead of the trough's rims (Fig 1c)"
  - key: device.spoons.dimensions.end_plate_flare_deg
    low: 0
    high: 45
    base: 0
    why: "not in the paper; past 45 deg the plate no longer stops a seed sliding outward over sprocket I"
  - key: device.spoons.dimensions.rack_cheek_reach
    low: 0
    high: 0.06
    base: 0
    why: "the scoop rack (Fig 1, item 12) read as the spoons' bracket: no cheeks to a potato's half length"
  - key: device.layout.floor_slope_deg
    low: 20
    high: 40
    base: 35
    why: "not in the paper; below 20 deg the bed starves the spoons (15 deg, docs/device.md), past 40 a hopper's wall"
  - key: device.layout.hopper_side_slope_deg
    low: 0
    high: 60
    base: 45
    why: "not in the paper ('the seed population converges ... at the seed spoon assembly', Fig 12a): flat to steep hopper sides"
  - key: device.layout.hopper_lane_width
    low: 0.07
    high: 0.13
    base: 0.09
    why: "the floor's strip under the spoons: from the 59 mm spoon plus clearance to two potatoes' width less one"
  - key: device.chain.sprockets[1].teeth
    integer: true
    low: 24
    high: 36
    base: 30
    why: "sprocket I, not in the paper: 24 keeps the small spoon's seed over it; 36 at 25.4 mm pitch is 0.29 m across, the box's depth (with this scene's separator and guard, past 32 teeth the parts cannot be built: such designs are infeasible)"
levels:
  # Table 5's simulation, at the scene's own friction (SF 0.483, RF 0.022 between potatoes), 160 spoons.
  - {name: table5, spoons: 160, targets: {D: 98.17, M1: 1.83}}
  # The RF sweep at SF 0.45 (Figs 13 and 15): one series of 32 spoons a level.
  - name: rf_0.01
    set: ["interactions[0].static_friction=0.45", "interactions[0].rolling_friction=0.01"]
    targets: {picks: 2.47, missing_after_collecting: 1, missing_after_clearing: 1}
  - name: rf_0.06
    set: ["interactions[0].static_friction=0.45", "interactions[0].rolling_friction=0.06"]
    targets: {picks: 1.75, missing_after_collecting: 3, missing_after_clearing: 3}
  - name: rf_0.12
    set: ["interactions[0].static_friction=0.45", "interactions[0].rolling_friction=0.12"]
    targets: {picks: 1.41, missing_after_collecting: 5, missing_after_clearing: 14}
  # The SF sweep at RF 0.022 (Figs 17 and 18; the text's "0.22" read as 0.022, as its figures are):
  # held out of the fit, predicted.
  - name: sf_0.1
    held_out: true
    set: ["interactions[0].static_friction=0.1", "interactions[0].rolling_friction=0.022"]
    targets: {picks: 4.33, missing_after_collecting: 0, missing_after_clearing: 0}
  - name: sf_0.5
    held_out: true
    set: ["interactions[0].static_friction=0.5", "interactions[0].rolling_friction=0.022"]
    targets: {picks: 2.16, missing_after_collecting: 0, missing_after_clearing: 3}
  - name: sf_1.0
    held_out: true
    set: ["interactions[0].static_friction=1.0", "interactions[0].rolling_friction=0.022"]
    targets: {picks: 2.12, missing_after_collecting: 0, missing_after_clearing: 16}
feasibility: {max_impact_j: 5.0, max_strays: 0}
design: {screening_trajectories: 3, screening_grid: 4, points: 16, keep: 6, seed: 1, predict_replicates: 5}   # points: raise to extend
history_matching: {cutoff: 3.0, samples: 20000}
