# The `measured_map` channel: real drive-test logs of a UAV over a live LTE network
# (shared/data/a2g_lte_drive_test/, one log per altitude, 20-155 m), placed on a
# 1.0 km x 1.7 km map through area.origin. The links are the logged RSRP / RSRQ of each
# site's physical cell id, interpolated between samples (within 60 m) and altitudes;
# where nothing was logged the cell is unknown and never reliable.
#
# The logs give no base-station positions: each site sits where its cell was received
# strongest (an estimate; it only affects distances and the 500 m limit). The data
# lives outside the repository: run this from a checkout next to shared/ (or change
# channel.parameters.data).
name: measured-map
seeds: 1-30
area:
  width_m: 1000
  height_m: 1700
  cell_size_m: 100
  origin: {latitude_deg: 2.915, longitude_deg: 101.767}
flight: {altitude_m: 80, speed_mps: 15}
sites:
  - {name: PCI409, pci: 409, x_m: 43, y_m: 916}
  - {name: PCI110, pci: 110, x_m: 849, y_m: 837}
  - {name: PCI173, pci: 173, x_m: 874, y_m: 888}
  - {name: PCI420, pci: 420, x_m: 523, y_m: 1083}
  - {name: PCI22, pci: 22, x_m: 620, y_m: 1648}
  - {name: PCI72, pci: 72, x_m: 473, y_m: 906}
start: [2, 1]
goal: [6, 16]
episode: {max_steps: 400}
channel:
  model: measured_map
  neighbours: 3
  reliable_zone: {max_distance_m: 500, max_altitude_m: 160, min_rsrp_dbm: -85}
  parameters:
    data: ../../shared/data/a2g_lte_drive_test
    radius_m: 60
learning:
  alpha: 0.2
  gamma: 1.0
  episodes: 2000
  epsilon: {start: 1.0, end: 0.01, schedule: exponential, decay_episodes: 1500}
