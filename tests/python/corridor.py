"""The corridor scenario of tests/test_scenarios.h for the Python tests: from (0, 1) to
(4, 1) straight east, rewards -1, -0.3 (the reliable cell), -1, then +10 at the
destination."""

CORRIDOR = """name: corridor
area: {width_m: 500, height_m: 300, cell_size_m: 100}
sites: [{name: A, x_m: 250, y_m: 250}]
start: [0, 1]
goal: [4, 1]
channel: {reliable_zone: {max_distance_m: 100}}
episode: {max_steps: %d}
"""


def write_corridor(path, max_steps=200, more=""):
    """Writes the corridor (with `more` YAML lines after it) to `path`; returns path."""
    with open(path, "w") as f:
        f.write(CORRIDOR % max_steps + more)
    return path
