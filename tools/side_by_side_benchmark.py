#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Scores images with our evaluator and with the same network in PyTorch, alternating, round by
round, and prints each round's throughputs and their ratio, then the median and the worst ratio:

    /usr/bin/python3 tools/side_by_side_benchmark.py --batch 1 --rounds 8

The virtual machines' speed wanders between sittings and PyTorch's single-image figure by up to
threefold between rounds, so a ratio means something only between neighbouring rounds. Each side
runs in its own process (PyTorch's idle threads would otherwise spin beside ours). Needs a
release build (build/release/bin/calligraphy-benchmarks) and Debian's python3-torch; not a test.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OURS = os.path.join(ROOT, "build", "release", "bin", "calligraphy-benchmarks")
TORCH = os.path.join(ROOT, "tools", "torch_reference_benchmark.py")


def ours(batch):
    result = subprocess.run(
        [OURS, f"--benchmark_filter=BM_ScoreBatch/{batch}/", "--benchmark_repetitions=3",
         "--benchmark_report_aggregates_only=true", "--benchmark_format=json"],
        check=True, capture_output=True, text=True)
    for entry in json.loads(result.stdout)["benchmarks"]:
        if entry.get("aggregate_name") == "median":
            return entry["items_per_second"]
    raise RuntimeError("calligraphy-benchmarks reported no median")


def torch(batch, environment, threads):
    result = subprocess.run(
        [sys.executable, TORCH, "--batches", str(batch), "--no-training", "--threads",
         str(threads)],
        check=True, capture_output=True, text=True, env=environment)
    match = re.search(r"score batch\s+\d+:\s+([\d.]+) images/s", result.stdout)
    if not match:
        raise RuntimeError("torch_reference_benchmark.py printed no rate:\n" + result.stdout)
    return float(match.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--batch", type=int, default=1, choices=[1, 60, 480])
    parser.add_argument("--rounds", type=int, default=6)
    parser.add_argument("--torch-coretype", default=None,
                        help="OPENBLAS_CORETYPE for PyTorch (default: the environment's)")
    parser.add_argument("--torch-threads", type=int, default=2, choices=[1, 2])
    arguments = parser.parse_args()
    if not os.access(OURS, os.X_OK):
        sys.exit(f"{OURS} not found: build the release preset first")
    environment = dict(os.environ)
    if arguments.torch_coretype:
        environment["OPENBLAS_CORETYPE"] = arguments.torch_coretype
    ratios = []
    print(f"batch {arguments.batch}: images/s per round")
    print(f"{'round':>5} {'PyTorch':>10} {'ours':>10} {'ratio':>7}")
    for round_number in range(1, arguments.rounds + 1):
        theirs = torch(arguments.batch, environment, arguments.torch_threads)
        mine = ours(arguments.batch)
        ratios.append(mine / theirs)
        print(f"{round_number:>5} {theirs:>10.1f} {mine:>10.1f} {ratios[-1]:>6.1f}x", flush=True)
    print(f"ratio: median {statistics.median(ratios):.1f}x, worst {min(ratios):.1f}x, "
          f"best {max(ratios):.1f}x over {len(ratios)} rounds")


if __name__ == "__main__":
    main()
