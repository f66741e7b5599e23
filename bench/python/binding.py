#!/usr/bin/env python3
"""The Python binding's overhead: deciding the six tetrahedra (rigid motion)
through interlock.solve / interlock.partition, against the time the C++
facade call itself takes (what the library measures inside the call:
contact_seconds + partition_seconds, of which partition_seconds is the
engine's partition call, the reference for interlock.partition). Medians
over --runs calls, after one warm-up call. The issue's target: within 1.5x.

    PYTHONPATH=build/python python3 bench/python/binding.py [--runs 30] [--json] [ASSEMBLY]
"""

import argparse
import json
import pathlib
import statistics
import time

import interlock

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET = 1.5


def timed(call, runs):
    call()
    walls, answers = [], []
    for _ in range(runs):
        start = time.perf_counter()
        answers.append(call())
        walls.append(time.perf_counter() - start)
    return statistics.median(walls), answers


def measure(path, motion, runs) -> dict:
    """{"solve"|"partition": {"python", "cpp", "ratio"}} in seconds, and the answer."""
    assembly = interlock.read_assembly(path)
    wall, answers = timed(lambda: interlock.solve(assembly, motion=motion), runs)
    inside = statistics.median(a.contact_seconds + a.partition_seconds for a in answers)
    engine = statistics.median(a.partition_seconds for a in answers)
    contacts = interlock.find_contacts(assembly)
    partition_wall, _ = timed(lambda: interlock.partition(contacts, motion=motion), runs)
    return {"motion": motion, "runs": runs, "answer": [answers[0].result, answers[0].subset],
            "solve": {"python": wall, "cpp": inside, "ratio": wall / inside},
            "partition": {"python": partition_wall, "cpp": engine, "ratio": partition_wall / engine}}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("assembly", nargs="?", default=str(ROOT / "examples/six_tetrahedra/assembly.json"))
    parser.add_argument("--motion", default="rigid")
    parser.add_argument("--runs", type=int, default=30)
    parser.add_argument("--json", action="store_true", help="the measurements as one JSON object")
    args = parser.parse_args()
    found = measure(args.assembly, args.motion, args.runs)
    if args.json:
        print(json.dumps(found))
        return
    for call in ("solve", "partition"):
        m = found[call]
        print(f"{call:9} {args.motion}: Python {m['python'] * 1e3:8.2f} ms, C++ call {m['cpp'] * 1e3:8.2f} ms, "
              f"ratio {m['ratio']:.3f} (target {TARGET}x)")


if __name__ == "__main__":
    main()
