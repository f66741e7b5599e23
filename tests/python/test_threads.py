"""Long calls release the GIL: Python keeps running while one decides, and
threads deciding at once get the answers they get alone."""

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import interlock
from conftest import ROOT


def test_python_runs_while_the_library_works():
    assembly = interlock.read_assembly(ROOT / "examples/engine/assembly.json")
    start = time.perf_counter()
    interlock.solve(assembly, motion="translation")
    alone = time.perf_counter() - start
    thread = threading.Thread(target=interlock.solve, args=(assembly, "translation"))
    thread.start()
    longest_gap, last = 0.0, time.perf_counter()
    while thread.is_alive():
        now = time.perf_counter()
        longest_gap, last = max(longest_gap, now - last), now
    thread.join()
    # Holding the GIL would stop this loop for about the whole call (checked with sorted(), which holds it).
    assert alone > 0.05
    assert longest_gap < alone / 2, (longest_gap, alone)


def test_threads_at_once_agree_with_one_at_a_time():
    paths = ["examples/six_tetrahedra/assembly.json", "examples/dovetail/assembly.json",
             "examples/polygons/pinwheel.json", "examples/three_part_rotation/assembly.json"]
    assemblies = [interlock.read_assembly(ROOT / path) for path in paths]
    alone = [interlock.solve(a, motion="rigid") for a in assemblies]
    with ThreadPoolExecutor(4) as pool:
        together = list(pool.map(lambda a: interlock.solve(a, motion="rigid"), assemblies))
    assert [(r.result, r.subset, r.twist) for r in together] == [(r.result, r.subset, r.twist) for r in alone]
