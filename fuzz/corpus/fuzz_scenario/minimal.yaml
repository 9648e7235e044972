name: minimal
area: {width_m: 1000, height_m: 500, cell_size_m: 250}
sites:
  - {name: A, x_m: 100, y_m: 100, height_m: 25}
start: [0, 0]
goal: [3, 1]
no_fly:
  - {from: [1, 0], to: [1, 0]}
learning: {episodes: 10, epsilon: {start: 1.0, end: 0.1, schedule: linear}}
