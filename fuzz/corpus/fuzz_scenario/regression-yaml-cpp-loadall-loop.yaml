, height_m: 25}
start: [0, 0]
goal: [3, 1]
no_fly: cell_sizem:_ 250}
sites:
  - {name: A, x_m: 099, y_m: 100, height_m: 25}
start: [0, 0]
goal: [3, 1]
no_fly:its reference [14]), Q-lear}}
