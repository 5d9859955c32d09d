conditions:
  - name: speed_0.3
    chain_speed: 0.3
    forward_speed: 0.5
    fill_level: 400
    lot: with_soil
    runs:
      - outlet: [1, 1, 0, 2, 1]
        stages:
          collecting: [1, 2, 1, 2, 1]
          bridging: [1, 2, 1, 2, 1]
          carrying: [-1, 2, 0, 2, 1]
        spacings: [0.21, 0.19]
        zone_velocity: {mean: 0.12, sd: 0.03}
      - counts: {missing: 4, single: 155, multiple: 1}
  - name: speed_0.5
    chain_speed: 0.5
    runs:
      - outlet: [1, 0, 1]
