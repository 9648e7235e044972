"""Random actions through skyroute's vector environment: the smallest use of the
Python module, and a picture of where random flights go.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_agent.py --png random.png

Prints the episodes finished, how many reached the destination and their mean return,
against the exact optimum's; --png writes render() of the last step (the map with the
first 8 environments' paths) as a PNG, with nothing but zlib.
"""
import argparse
import os
import struct
import zlib

import numpy as np

import skyroute

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def write_png(path, rgb):
    """An 8-bit RGB PNG (the PNG specification's IHDR, IDAT and IEND chunks)."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    height, width, _ = rgb.shape
    rows = b"".join(b"\x00" + rgb[r].tobytes() for r in range(height))  # filter 0 per row
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
                + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=os.path.join(SOURCE, "scenarios", "paper.yaml"))
    parser.add_argument("--envs", type=int, default=64)
    parser.add_argument("--steps", type=int, default=2000, help="batch steps")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--png", help="write the last frame of render() here")
    args = parser.parse_args()
    envs = skyroute.make_vector(args.scenario, num_envs=args.envs, seed=args.seed)
    rng = np.random.default_rng(args.seed)
    envs.reset(seed=args.seed)
    returns, reached = [], 0
    running = np.zeros(args.envs)
    for _ in range(args.steps):
        _, rewards, terminated, truncated, _ = envs.step(
            rng.integers(0, envs.single_action_space.n, size=args.envs))
        running += rewards
        for e in np.flatnonzero(terminated | truncated):
            returns.append(running[e])
            reached += int(terminated[e])
            running[e] = 0.0
    best = skyroute.optimum(args.scenario)
    mean = f"{np.mean(returns):.2f}" if returns else "-"
    print(f"{len(returns)} episodes finished, {reached} at the destination, mean return "
          f"{mean} (the optimum: {best['return']:.2f} in {best['steps']} steps)")
    if args.png:
        write_png(args.png, envs.render())
        print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
