name: fleet
area: {width_m: 1000, height_m: 1000, cell_size_m: 250}
sites:
  - {name: A, x_m: 125, y_m: 125}
  - {name: B, x_m: 875, y_m: 875}
no_fly: [[1, 2]]
fleet:
  separation_m: 120
  vertical_separation_m: 25
  c2_rate_kbps: 80
  missions:
    - {id: U1, start: [0, 0], goal: [3, 3]}
    - {id: U2, start: [3, 0], goal: [0, 3], departure_s: 4.5}
    - {id: U3, start: {x_m: 900, y_m: 400}, goal: [0, 1], departure_s: 0}
