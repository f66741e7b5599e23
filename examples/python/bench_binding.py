#!/usr/bin/env python3
"""The Python binding's overhead: deciding the six tetrahedra (rigid motion)
through interlock.solve / interlock.partition, against the time the C++
facade call itself takes (what the library measures inside the call:
contact_seconds + partition_seconds, of which partition_seconds is the
engine's partition call, the reference for interlock.partition). Medians over --runs calls, after one warm-up call.

    python3 examples/python/bench_binding.py [--runs 30] [ASSEMBLY]
"""

import argparse
import pathlib
import statistics
import time

import interlock

ROOT = pathlib.Path(__file__).resolve().parents[2]


def timed(call, runs):
    call()
    walls, answers = [], []
    for _ in range(runs):
        start = time.perf_counter()
        answers.append(call())
        walls.append(time.perf_counter() - start)
    return statistics.median(walls), answers


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("assembly", nargs="?", default=str(ROOT / "examples/six_tetrahedra/assembly.json"))
    parser.add_argument("--motion", default="rigid")
    parser.add_argument("--runs", type=int, default=30)
    args = parser.parse_args()
    assembly = interlock.read_assembly(args.assembly)
    wall, answers = timed(lambda: interlock.solve(assembly, motion=args.motion), args.runs)
    inside = statistics.median(a.contact_seconds + a.partition_seconds for a in answers)
    engine = statistics.median(a.partition_seconds for a in answers)
    print(f"solve     {args.motion}: Python {wall * 1e3:8.2f} ms, C++ call {inside * 1e3:8.2f} ms, "
          f"ratio {wall / inside:.3f}  ({answers[0].result} {answers[0].subset})")
    contacts = interlock.find_contacts(assembly)
    wall, answers = timed(lambda: interlock.partition(contacts, motion=args.motion), args.runs)
    print(f"partition {args.motion}: Python {wall * 1e3:8.2f} ms, C++ call {engine * 1e3:8.2f} ms, "
          f"ratio {wall / engine:.3f}")


if __name__ == "__main__":
    main()
