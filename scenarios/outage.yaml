# The paper's experiment trained on the C2 link itself instead of the 500 m / 85 m disc:
# the form SNARM (Zeng, Xu, Jin & Zhang 2021) uses, -1 - w P_out per step. Same map,
# channel and learning as paper.yaml.
#
# rewards.reliable_move equals rewards.move, so the disc no longer pays; outage_per_s
# -0.2 adds -0.2 per expected second in outage of every move (the outage probability
# of the destination cell's centre, SINR below metrics.outage.sinr_db 0 dB, times the
# move's flight time: 16.7 s per 250 m cell at 15 m/s). The empirical channel has no
# shadowing, so a cell is in outage or not, and a cell flown out of coverage costs
# about 4.3 instead of 1 (docs/metrics.md, "Outage in the reward"). The exact optimum
# flies 52 steps, out for 33.7 % of its flight against the paper optimum's 33.9 %.
name: paper-outage
description: the paper corridor trained on the C2 link's outage instead of the reliable disc, 14 LTE sites, two no-fly areas
seeds: 1-30

area:
  width_m: 10000
  height_m: 4000
  cell_size_m: 250
  origin: {latitude_deg: 2.900, longitude_deg: 101.740}

flight:
  altitude_m: 80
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

actions: standard

rewards:
  goal: 10
  move: -1
  invalid: -10
  reliable_move: -1
  outage_per_s: -0.2

episode:
  max_steps: 1000

channel:
  model: empirical
  neighbours: 3
  reliable_zone:
    max_distance_m: 500
    max_altitude_m: 85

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
