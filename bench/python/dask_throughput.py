#!/usr/bin/env python3
"""Throughput of the Dask batch (examples/python/dask_batch.py): the same
generated batch decided with 1 and with 2 LocalCluster workers, each run
into a fresh output file, timing batch.run only (the cluster started
before). The files must be identical (the batch is deterministic).

    PYTHONPATH=build/python /usr/bin/python3 bench/python/dask_throughput.py [--count 300] [--chunk 8] [--repeat 2] [--json]

Needs dask.distributed (Debian's python3-distributed, for /usr/bin/python3).
"""

import argparse
import json
import os
import pathlib
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "python"))

import dask_batch  # noqa: E402  (the example's generated batch)
from interlock import batch  # noqa: E402


def run_once(inputs, workers, chunk, motion, output) -> float:
    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=workers, threads_per_worker=1, host="127.0.0.1", dashboard_address="127.0.0.1:0",
                      processes=True) as cluster, Client(cluster) as client:
        client.wait_for_workers(workers)
        start = time.perf_counter()
        batch.run(inputs, output, motion=motion, client=client, chunk=chunk, progress=False)
        return time.perf_counter() - start


def measure(count, chunk, repeat, motion) -> dict:
    inputs = dask_batch.generated(count)
    seconds, files = {}, {}
    with tempfile.TemporaryDirectory() as scratch:
        for workers in (1, 2):
            for k in range(repeat):
                output = os.path.join(scratch, f"w{workers}-{k}.jsonl")
                seconds.setdefault(workers, []).append(run_once(inputs, workers, chunk, motion, output))
                with open(output, "rb") as file:
                    files.setdefault(workers, set()).add(file.read())
    best = {w: min(s) for w, s in seconds.items()}
    return {"count": count, "chunk": chunk, "motion": motion, "seconds": seconds,
            "per_second": {w: count / s for w, s in best.items()}, "speedup": best[1] / best[2],
            "identical": len(files[1] | files[2]) == 1, "load": os.getloadavg()[0]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--count", type=int, default=300)
    parser.add_argument("--chunk", type=int, default=8)
    parser.add_argument("--repeat", type=int, default=2, help="runs per worker count (the fastest counts)")
    parser.add_argument("--motion", default="rigid")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    found = measure(args.count, args.chunk, args.repeat, args.motion)
    if args.json:
        print(json.dumps(found))
        return
    for workers in (1, 2):
        print(f"{workers} worker(s): {found['per_second'][workers]:.0f} assemblies/s "
              f"(runs {', '.join(f'{s:.2f} s' for s in found['seconds'][workers])})")
    print(f"speedup {found['speedup']:.2f}x, files identical: {found['identical']}")


if __name__ == "__main__":
    main()
