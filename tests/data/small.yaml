# A small map for tests of the distributed runtime: a run takes seconds, not minutes.
name: small
seeds: 1-3
area: {width_m: 3000, height_m: 1500, cell_size_m: 250}
flight: {altitude_m: 80}
sites:
  - {name: W, x_m: 500, y_m: 500}
  - {name: C, x_m: 1500, y_m: 1000}
  - {name: E, x_m: 2600, y_m: 900}
start: [0, 1]
goal: [11, 4]
no_fly: [{from: [6, 0], to: [6, 3]}]
episode: {max_steps: 200}
learning:
  alpha: 0.3
  episodes: 200
  epsilon: {start: 1.0, end: 0.02, schedule: exponential, decay_episodes: 150}
