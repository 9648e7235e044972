"""A results folder (what `skyroute train` / `launch --out DIR` write: docs/results.md)
read into plain Python: summary.json as parsed, the learning curves and greedy paths by
(algorithm, seed), Table II's rows when table.csv is there, and each deep learner's
network file (torch.load reads it)."""
import csv
import json
import os

import numpy as np


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _curves(path):
    columns = {}
    for row in _rows(path):
        key = (row["algorithm"], int(row["seed"]))
        curve = columns.setdefault(key, {name: [] for name in row if name not in
                                         ("algorithm", "seed")})
        for name, value in row.items():
            if name not in ("algorithm", "seed"):
                curve[name].append(float(value))
    return {key: {name: np.asarray(values) for name, values in curve.items()}
            for key, curve in columns.items()}


def _paths(path):
    paths = {}
    for row in _rows(path):
        key = (row["algorithm"], int(row["seed"]))
        paths.setdefault(key, []).append(
            (int(row["cell_x"]), int(row["cell_y"]), int(row["layer"])))
    return paths


def _weights(directory):
    found = {}
    if not os.path.isdir(directory):
        return found
    for name in sorted(os.listdir(directory)):
        stem, ext = os.path.splitext(name)
        algorithm, _, seed = stem.rpartition("-seed")
        if ext == ".pt" and algorithm and seed.isdigit():
            found[(algorithm, int(seed))] = os.path.join(directory, name)
    return found


def read_results(directory):
    """The folder's contents as a dict: "summary" (summary.json), "curves" ({(algorithm,
    seed): {"episode", "return", "steps", "coverage_reliability", "epsilon": arrays}}),
    "paths" ({(algorithm, seed): [(x, y, layer), ...] take-off first}), "table" (table.csv's
    rows as dicts, or None) and "weights" ({(algorithm, seed): file}). Raises
    FileNotFoundError naming the file a results folder must have."""
    directory = os.fspath(directory)
    summary_path = os.path.join(directory, "summary.json")
    if not os.path.isfile(summary_path):
        raise FileNotFoundError(f"{summary_path}: not a results folder (no summary.json)")
    with open(summary_path) as f:
        summary = json.load(f)
    contents = {"summary": summary, "curves": {}, "paths": {}, "table": None}
    for name, reader in (("curves", _curves), ("paths", _paths)):
        path = os.path.join(directory, name + ".csv")
        if os.path.isfile(path):
            contents[name] = reader(path)
    table = os.path.join(directory, "table.csv")
    if os.path.isfile(table):
        contents["table"] = _rows(table)
    contents["weights"] = _weights(os.path.join(directory, "weights"))
    return contents
