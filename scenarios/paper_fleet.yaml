# A fleet of 8 on the paper's map (scenarios/paper.yaml: the same area, sites, no-fly
# areas, rewards and channel): four UAVs along the corridor each way, two crossing it
# north to south and back, two more departing a minute later; 100 m separation. Plan it
# with `skyroute fleet scenarios/paper_fleet.yaml --out DIR` (docs/fleet.md).
# The paper's experiment (Behjati, Nordin, Abdullah: "Maximizing UAV Cellular
# Connectivity with Reinforcement Learning for BVLoS Path Planning").
#
# What the paper gives: a 10 km x 4 km suburban task space, a grid whose steps are
# 250 m (52 steps = 13 km), 4 moves, reward Table I, reliable coverage within 500 m of
# a site up to 85 m altitude (its reference [14]), Q-learning against SARSA.
# What it does not give, and how it was chosen here:
# - The site layout. Ten sites form a winding corridor from the south-west take-off to
#   the north-east destination, 1.0-1.4 km apart, so neighbouring 500 m discs nearly
#   touch but leave gaps the UAV must cross without reliable coverage; four sites off
#   the corridor tempt detours that do not pay. A restricted area (an aerodrome) and a
#   built-up strip are no-fly cells (the paper's invalid states), so the straight line
#   is blocked and the learner must choose between a short uncovered route and a longer
#   covered one.
# - Heights, powers and carrier: 30 m masts, 46 dBm, 1800 MHz, flight at 80 m (below
#   the 85 m limit), as in the suburban campaign of reference [14].
# - A place on the earth: not given. The map's south-west corner is put near Bangi,
#   Selangor, where the authors work (area.origin), so that its routes export as flight
#   plans and maps (skyroute export); nothing else depends on it.
# - Learning parameters: not published; alpha, the epsilon schedule and the number of
#   episodes were chosen so that both learners converge within 3000 episodes.
name: paper_fleet
description: the paper's map flown by a fleet of 8 UAVs sharing its airspace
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


no_fly:
  - {from: [15, 5], to: [19, 11]}   # aerodrome control zone
  - {from: [27, 8], to: [28, 15]}   # built-up strip

actions: standard

rewards:
  goal: 10
  move: -1
  invalid: -10
  reliable_move: -0.3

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

fleet:
  separation_m: 100
  vertical_separation_m: 30
  missions:
    - {id: U1, start: [1, 2], goal: [38, 13]}
    - {id: U2, start: [38, 13], goal: [1, 2]}
    - {id: U3, start: [1, 8], goal: [38, 5]}
    - {id: U4, start: [38, 5], goal: [1, 8]}
    - {id: U5, start: [10, 0], goal: [24, 15]}
    - {id: U6, start: [24, 15], goal: [10, 0]}
    - {id: U7, start: [1, 2], goal: [30, 1], departure_s: 60}
    - {id: U8, start: [30, 1], goal: [1, 2], departure_s: 60}
