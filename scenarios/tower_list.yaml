# A scenario placed on the earth, with its sites from a cell-tower list.
#
# The map is 10 km x 4 km of 250 m cells, like the paper's, with its south-west corner
# (area.origin) at 2.900 N, 101.740 E, near Bangi, Selangor, where the paper's authors
# work. The sites come from towers/made_up_towers.csv, a list in the OpenCelliD / Mozilla
# Location Service format made up by this project for the tests (no real tower data):
# one operator's LTE masts (mcc 502, net 12) with three sectors each, the same masts'
# UMTS and GSM cells, another operator's masts (net 13), a mast seen only twice and
# masts far outside the map. The selection below keeps the first operator's LTE cells
# seen at least three times within 1 km of the map, and merges each eNB's sectors into
# one site (11 sites). Take-off, destination and a no-fly area are given by WGS84
# coordinates and snap to their cells (the loader says how far).
name: tower_list
description: 10 km x 4 km near Bangi (Selangor), 11 LTE sites from a made-up OpenCelliD list

area:
  width_m: 10000
  height_m: 4000
  cell_size_m: 250
  origin: {latitude_deg: 2.900, longitude_deg: 101.740}

flight:
  altitude_m: 80
  speed_mps: 15

sites_from:
  file: towers/made_up_towers.csv
  radio: [LTE]
  mcc: 502
  net: [12]
  min_samples: 3
  margin_m: 1000
  # what a tower list lacks, stated (these are the defaults)
  antenna_height_m: 30
  tx_power_dbm: 46
  frequency_mhz: {LTE: 1800}

start: {latitude_deg: 2.9045, longitude_deg: 101.7420}
goal: {latitude_deg: 2.9305, longitude_deg: 101.8260}

no_fly:
  # a made-up restricted area, as an operator would draw it
  - polygon:
      - {latitude_deg: 2.9060, longitude_deg: 101.7760}
      - {latitude_deg: 2.9060, longitude_deg: 101.7880}
      - {latitude_deg: 2.9260, longitude_deg: 101.7880}
      - {latitude_deg: 2.9260, longitude_deg: 101.7760}

actions: kings

rewards:
  goal: 10
  move: -1
  invalid: -10
  reliable_move: -0.3

episode:
  max_steps: 1000

channel:
  model: empirical
  reliable_zone:
    max_distance_m: 500
    max_altitude_m: 85

learning:
  alpha: 0.2
  gamma: 1.0
  episodes: 3000
  epsilon:
    start: 1.0
    end: 0.01
    schedule: exponential
    decay_episodes: 2000

seeds: 1-4
