"""Long calls release the GIL: Python keeps running while one decides, and
threads deciding at once get the answers they get alone."""

import ctypes
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import interlock
from conftest import ROOT


def longest_pause_during(call, *arguments) -> float:
    """The longest time this thread could not run while `call` ran in another (from its start: a call that
    takes the GIL at once and keeps it may block thread.start() itself until it ends)."""
    thread = threading.Thread(target=call, args=arguments)
    longest, last = 0.0, time.perf_counter()
    thread.start()
    while True:
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
        if not thread.is_alive():
            break
    thread.join()
    return longest


def test_the_measure_sees_a_call_that_holds_the_gil():
    holding = ctypes.PyDLL(None).usleep  # PyDLL calls keep the GIL
    assert longest_pause_during(holding, 200000) > 0.15
    assert longest_pause_during(ctypes.CDLL(None).usleep, 200000) < 0.1 or \
        longest_pause_during(ctypes.CDLL(None).usleep, 200000) < 0.1


def test_python_runs_while_the_library_works():
    assembly = interlock.read_assembly(ROOT / "examples/engine/assembly.json")
    start = time.perf_counter()
    interlock.solve(assembly, motion="rigid")
    alone = time.perf_counter() - start
    assert alone > 0.05
    # Holding the GIL would stop this thread for about the whole call (see the test above); a busy machine
    # may pause it too, so it is given three tries.
    pauses = []
    for _ in range(3):
        pauses.append(longest_pause_during(interlock.solve, assembly, "rigid"))
        if pauses[-1] < alone / 2:
            return
    raise AssertionError(f"paused {pauses} s during calls of {alone} s")


def test_threads_at_once_agree_with_one_at_a_time():
    paths = ["examples/six_tetrahedra/assembly.json", "examples/dovetail/assembly.json",
             "examples/polygons/pinwheel.json", "examples/three_part_rotation/assembly.json"]
    assemblies = [interlock.read_assembly(ROOT / path) for path in paths]
    alone = [interlock.solve(a, motion="rigid") for a in assemblies]
    with ThreadPoolExecutor(4) as pool:
        together = list(pool.map(lambda a: interlock.solve(a, motion="rigid"), assemblies))
    assert [(r.result, r.subset, r.twist) for r in together] == [(r.result, r.subset, r.twist) for r in alone]
