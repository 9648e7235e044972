name: mobility
area: {width_m: 1000, height_m: 1000, cell_size_m: 250}
sites:
  - {name: A, x_m: 125, y_m: 125}
  - {name: B, x_m: 875, y_m: 875}
start: [0, 0]
goal: [3, 3]
rewards: {handover: -0.5, rlf: -4}
channel:
  mobility:
    measurement_period_s: 0.04
    l1_averaging: false
    filter_k: 8
    algorithm: a2a4_rsrq
    a3: {hysteresis_db: 1, offset_db: 2, time_to_trigger_s: 0.1}
    height_threshold_m: 60
    a3_above: {hysteresis_db: 6}
    triggering_cells: 2
    a2_threshold_db: -6
    a4_neighbour_offset_db: 1
    interruption_s: 0.03
    qout_db: -6
    qin_db: -4
    qout_window_s: 0.1
    qin_window_s: 0.05
    n310: 3
    t310_s: 0.5
    n311: 1
    reestablishment_s: 0.1
    ping_pong_s: 2
    measured_cells: 4
    link_step_m: 0.5
