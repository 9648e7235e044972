"""Throughput of the Python module's environments (issue 33): random actions at
--envs environments of the scenario through skyroute.make_vector, against the C++ step
loop of the same VectorEnv (bench_gym_env, run from here) and against a plain Python
loop over that many single environments (skyroute.make), in the same run, each timed
--repetitions times in turn; prints a Markdown row with the medians and the ratios.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python_envs.py --bin build/bin
"""
import argparse
import os
import statistics
import subprocess
import sys
import time

import numpy as np

import skyroute

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def vector_rate(scenario, envs, steps, rng):
    env = skyroute.make_vector(scenario, num_envs=envs, seed=0)
    env.reset(seed=0)
    n = env.single_action_space.n
    start = time.perf_counter()
    for _ in range(steps):
        env.step(rng.integers(0, n, size=envs))
    return envs * steps / (time.perf_counter() - start)


def single_loop_rate(scenario, envs, steps, rng):
    singles = [skyroute.make(scenario, seed=i) for i in range(envs)]
    for env in singles:
        env.reset()
    n = singles[0].action_space.n
    start = time.perf_counter()
    for _ in range(steps):
        for env, action in zip(singles, rng.integers(0, n, size=envs)):
            _, _, terminated, truncated, _ = env.step(int(action))
            if terminated or truncated:
                env.reset()
    return envs * steps / (time.perf_counter() - start)


def cpp_rate(binary, scenario, envs, steps):
    out = subprocess.run([binary, "--scenario", scenario, "--envs", str(envs), "--steps",
                          str(steps), "--repetitions", "1"], check=True, capture_output=True,
                         text=True).stdout
    return float(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bin", default=os.path.join(SOURCE, "build", "bin"),
                        help="the build's bin directory (bench_gym_env)")
    parser.add_argument("--scenario", default=os.path.join(SOURCE, "scenarios", "paper.yaml"))
    parser.add_argument("--envs", type=int, default=1024)
    parser.add_argument("--steps", type=int, default=1000, help="batch steps per timing")
    parser.add_argument("--single-steps", type=int, default=50,
                        help="steps of the plain Python loop per timing (it is slow)")
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--header", action="store_true")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    cpp, vector, single = [], [], []
    for r in range(args.repetitions):
        print(f"\rrepetition {r + 1}/{args.repetitions}", end="", flush=True,
              file=sys.stderr)
        cpp.append(cpp_rate(os.path.join(args.bin, "bench_gym_env"), args.scenario, args.envs,
                            args.steps))
        vector.append(vector_rate(args.scenario, args.envs, args.steps, rng))
        single.append(single_loop_rate(args.scenario, args.envs, args.single_steps, rng))
    print(file=sys.stderr)
    cpp_m, vector_m, single_m = (statistics.median(x) for x in (cpp, vector, single))
    if args.header:
        print("| scenario | envs | C++ step loop | make_vector | Python loop of make | "
              "make_vector / C++ | make_vector / Python loop |\n|---|---|---|---|---|---|---|")
    print(f"| {os.path.basename(args.scenario)} | {args.envs} | {cpp_m / 1e6:.2f} M/s | "
          f"{vector_m / 1e6:.2f} M/s | {single_m / 1e6:.3f} M/s | {vector_m / cpp_m:.2f} | "
          f"{vector_m / single_m:.1f} |")


if __name__ == "__main__":
    main()
