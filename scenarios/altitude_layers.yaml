# The paper's corridor (paper.yaml: the same sites, no-fly areas, take-off and
# destination) flown in three altitude layers, 20, 50 and 80 m, with climbs and descents
# between them (actions: standard_3d), under the 3GPP urban-macro aerial channel.
#
# Why the layers matter here: below 22.5 m TR 36.777 gives terrestrial path loss, so a
# site's RSRP falls fast with distance and meets the -82 dBm threshold only within about
# 500 m; from 50 m up the link is mostly line of sight and the threshold holds out to the
# 900 m limit. The UAV takes off at 20 m: climbing 30 m costs 0.3 (climb_per_m: -0.01),
# and buys wider reliable discs along the corridor, where a reliable move costs 0.3 a cell
# instead of 1. The exact optimum climbs (tests/learner/altitude_test.cc asserts it), and
# nothing is gained by climbing on to 80 m.
name: altitude_layers
description: the paper's corridor flown in three altitude layers under TR 36.777 UMa-AV
seeds: 1-30

area:
  width_m: 10000
  height_m: 4000
  cell_size_m: 250
  origin: {latitude_deg: 2.900, longitude_deg: 101.740}

flight:
  altitudes_m: [20, 50, 80]
  start_altitude_m: 20
  speed_mps: 15

sites:
  - {name: BS01, x_m: 500, y_m: 750}
  - {name: BS02, x_m: 1500, y_m: 1250}
  - {name: BS03, x_m: 2600, y_m: 1500}
  - {name: BS04, x_m: 3600, y_m: 1000}
  - {name: BS05, x_m: 4700, y_m: 900}
  - {name: BS06, x_m: 5750, y_m: 1500}
  - {name: BS07, x_m: 6500, y_m: 2400}
  - {name: BS08, x_m: 7600, y_m: 2700}
  - {name: BS09, x_m: 8700, y_m: 3000}
  - {name: BS10, x_m: 9500, y_m: 3500}
  - {name: BS11, x_m: 3000, y_m: 3300}
  - {name: BS12, x_m: 5200, y_m: 3200}
  - {name: BS13, x_m: 8000, y_m: 800}
  - {name: BS14, x_m: 1500, y_m: 3200}

start: [1, 2]
goal: [38, 13]

no_fly:
  - {from: [15, 5], to: [19, 11]}   # aerodrome control zone
  - {from: [27, 8], to: [28, 15]}   # built-up strip

actions: standard_3d

rewards:
  goal: 10
  move: -1
  invalid: -10
  reliable_move: -0.3
  climb_per_m: -0.01
  descend_per_m: -0.004

episode:
  max_steps: 1000

channel:
  model: tr36777_uma_av
  neighbours: 3
  reliable_zone:
    max_distance_m: 900
    max_altitude_m: 120
    min_rsrp_dbm: -82

learning:
  alpha: 0.2
  gamma: 1.0
  episodes: 3000
  q_init: 0
  state: cell
  epsilon:
    start: 1.0
    end: 0.01
    schedule: exponential
    decay_episodes: 2000
