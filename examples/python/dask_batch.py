#!/usr/bin/env python3
"""Decides a generated batch of planar assemblies on a dask.distributed
cluster and writes the answers as one JSON Lines file.

    python3 examples/python/dask_batch.py --count 300 --workers 2 --output batch.jsonl
    python3 examples/python/dask_batch.py --scheduler tcp://10.0.0.5:8786 --output batch.jsonl

Without --scheduler a LocalCluster on 127.0.0.1 with --workers processes is
started. Run it again with the same output and only what is missing is
decided (resumable); the file is the same whatever the number of workers.

The batch: three families, each member a small exact variation (scale,
offset, widths) with the answer known by reasoning:
  pinwheel  a square held by four fixed bars in a pinwheel: interlocked under
            translation, separable under rigid motion (it turns)
  opened    the pinwheel with one bar left out: separable
  stack     rectangles of various widths stacked on a fixed floor: separable
"""

import argparse
import random
import sys
import time

import interlock
from interlock import batch


def pinwheel(scale: int, dx: int, dy: int, bars: int = 4) -> interlock.Assembly:
    a, t = 2 * scale, 2 * scale
    square = [(-a, -a), (a, -a), (a, a), (-a, a)]
    arms = {"right": [(a, 0), (a + t, 0), (a + t, a + t), (a, a + t)],
            "top": [(-a - t, a), (0, a), (0, a + t), (-a - t, a + t)],
            "left": [(-a - t, -a - t), (-a, -a - t), (-a, 0), (-a - t, 0)],
            "bottom": [(0, -a - t), (a + t, -a - t), (a + t, -a), (0, -a)]}
    names = list(arms)[:bars]
    polygons = {"A": square, **{name: arms[name] for name in names}}
    shifted = {name: [(x + dx, y + dy) for x, y in points] for name, points in polygons.items()}
    return interlock.Assembly.from_polygons(shifted, fixed=names)


def stack(widths: list, offsets: list) -> interlock.Assembly:
    floor = [(-20, -1), (20, -1), (20, 0), (-20, 0)]
    polygons = {"floor": floor}
    for level, (width, offset) in enumerate(zip(widths, offsets)):
        polygons[f"R{level}"] = [(offset, level), (offset + width, level), (offset + width, level + 1),
                                 (offset, level + 1)]
    return interlock.Assembly.from_polygons(polygons, fixed=["floor"])


def generated(count: int, seed: int = 1) -> dict:
    """`count` assemblies, keyed "pinwheel-0007" etc.; the same for the same seed."""
    rng = random.Random(seed)
    out = {}
    for i in range(count):
        family = ("pinwheel", "opened", "stack")[i % 3]
        if family == "stack":
            levels = rng.randint(2, 6)
            widths = [rng.randint(2, 6) for _ in range(levels)]
            # Each rectangle overlaps the one below by at least one unit.
            offsets = [rng.randint(-3, 0)]
            for level in range(1, levels):
                below = (offsets[-1], offsets[-1] + widths[level - 1])
                offsets.append(rng.randint(below[0] - widths[level] + 1, below[1] - 1))
            out[f"{family}-{i:04d}"] = stack(widths, offsets)
        else:
            out[f"{family}-{i:04d}"] = pinwheel(rng.randint(1, 5), rng.randint(-9, 9), rng.randint(-9, 9),
                                                4 if family == "pinwheel" else 3)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", required=True, help="JSON Lines file (appended to, then rewritten in order)")
    parser.add_argument("--count", type=int, default=300)
    parser.add_argument("--motion", choices=interlock.MOTIONS, default="rigid")
    parser.add_argument("--method", choices=interlock.METHODS, default="auto")
    parser.add_argument("--scheduler", help="address of a running dask scheduler, e.g. tcp://host:8786")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (no --scheduler)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--chunk", type=int, default=8, help="assemblies per Dask task")
    args = parser.parse_args(argv)

    from distributed import Client, LocalCluster
    inputs = generated(args.count, args.seed)
    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, host="127.0.0.1",
                               dashboard_address="127.0.0.1:0", processes=True)
        client = Client(cluster)
    try:
        start = time.perf_counter()
        records = batch.run(inputs, args.output, motion=args.motion, method=args.method, client=client,
                            chunk=args.chunk)
        seconds = time.perf_counter() - start
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    counts = {}
    for record in records:
        counts[record["result"]] = counts.get(record["result"], 0) + 1
    print(f"{len(records)} assemblies ({args.motion}) in {seconds:.2f} s: "
          + ", ".join(f"{n} {result}" for result, n in sorted(counts.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
