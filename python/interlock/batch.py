"""Deciding many assemblies at once, on this machine or on a Dask cluster.

    from interlock import batch
    records = batch.run({"wall 1": assembly, "engine": "examples/engine"}, "results.jsonl",
                        motion="rigid", client=dask_client)

Each input (a path, an Assembly or a ContactSet, under a key that names it)
is decided and gives one record, a JSON object on one line of the output
file (JSON Lines):

    {"input": KEY, "motion": ..., "method_requested": ..., "check_certificates": ...,
     "hands": "two" | "any", "certificate": false | true,
     "result": "separable" | "interlocked" | "undecided" | "locked" | "mobile" | "error",
     "subset": [...], "twist": ["p/q", ...], "method": ..., "bound": ..., "parts": N,
     "error": null | {"file": ..., "place": ..., "problem": ...}}

With hands "any" (the multi-handed test) "subset" lists the parts that
move and "motion_field" maps each to its twist ("method" is null). With
certificate true the worker also checks the answer's certificate with the
C++ checker: "certified" is "valid", "invalid" or null (undecided: no
certificate).

Resumable: inputs whose record (same key and settings) is already in the
file are not decided again; records are appended as they come, so an
interrupted run loses nothing. Deterministic: at the end the file is
rewritten with the records in input order (records of other inputs the
file held are kept after them), and records hold no timings, so the same
inputs give the same file whatever the number of workers. Paths are read by
the workers (they must see the same files); Assemblies and ContactSets are
pickled to them exactly.
"""

from __future__ import annotations

import json
import os
import sys
from typing import Any, Callable, Iterable, Mapping, Optional, Union

import interlock

Item = Union[str, os.PathLike, "interlock.Assembly", "interlock.ContactSet"]
SETTINGS = ("motion", "method_requested", "check_certificates", "hands", "certificate")


def decide(key: str, item: Item, motion: str = "translation", method: str = "auto",
           check_certificates: bool = False, hands: str = "two", certificate: bool = False) -> dict:
    """One input's record. Bad input is a record with result "error"."""
    record = {"input": key, "motion": motion, "method_requested": method, "check_certificates": check_certificates,
              "hands": hands, "certificate": certificate, "result": "error", "subset": [], "twist": [],
              "method": None, "bound": None, "parts": None, "error": None}
    options = dict(motion=motion, method=method, check_certificates=check_certificates, hands=hands,
                   certificate=certificate, threads=1)
    try:
        if isinstance(item, interlock.ContactSet):
            answer, parts = interlock.partition(item, **options), item.parts
        else:
            assembly = item if isinstance(item, interlock.Assembly) else interlock.read_assembly(item)
            answer, parts = interlock.solve(assembly, **options), assembly.parts
    except interlock.InputError as error:
        record["error"] = {"file": error.file, "place": error.place, "problem": error.problem}
        return record
    record.update(result=answer.result, bound=answer.bound, parts=len(parts))
    if isinstance(answer, interlock.MultiHand):
        record.update(subset=answer.moving,
                      motion_field={part: [str(x) for x in twist] for part, twist in answer.motion_field.items()})
    else:
        record.update(subset=answer.subset, twist=[str(x) for x in answer.twist], method=answer.method)
    if certificate:
        record["certified"] = None if answer.certificate is None else (
            "valid" if interlock.check_certificate(answer).valid else "invalid")
    return record


def _keyed(inputs: Union[Mapping[str, Item], Iterable[Any]]) -> list:
    pairs = list(inputs.items()) if isinstance(inputs, Mapping) else [
        item if isinstance(item, tuple) else (str(item), item) for item in inputs]
    keys = [key for key, _ in pairs]
    if len(set(keys)) != len(keys):
        raise interlock.InputError.at("", "inputs", "two inputs with the same key")
    return pairs


def _line(record: dict) -> str:
    return json.dumps(record, sort_keys=True, ensure_ascii=False) + "\n"


def _read(output: str) -> list:
    records = []
    if os.path.exists(output):
        with open(output, encoding="utf-8") as file:
            for line in file:
                try:
                    records.append(json.loads(line))
                except json.JSONDecodeError:
                    pass  # the last line of an interrupted run, cut short: decided again
    return records


def _settings(record: dict) -> tuple:
    return tuple(record.get(name) for name in ("input", *SETTINGS))


class _Progress:
    """A text progress bar on stderr (or nothing)."""

    def __init__(self, total: int, enabled: bool, stream=None):
        self.total, self.done, self.enabled = total, 0, enabled and total > 0
        self.stream = stream or sys.stderr
        self.show()

    def step(self) -> None:
        self.done += 1
        self.show()

    def show(self) -> None:
        if self.enabled:
            filled = 30 * self.done // self.total
            self.stream.write(f"\r[{'#' * filled}{'.' * (30 - filled)}] {self.done}/{self.total}")
            if self.done == self.total:
                self.stream.write("\n")
            self.stream.flush()


def decide_all(pairs: list, settings: dict) -> list:
    """decide for each (key, item), in order: one Dask task."""
    return [decide(key, item, **settings) for key, item in pairs]


def _computed(todo: list, settings: dict, client: Any, chunk: int) -> Iterable[dict]:
    if client is None:
        yield from decide_all(todo, settings)
        return
    from distributed import as_completed
    # Several inputs per task: small assemblies take milliseconds, about what a task costs the scheduler.
    futures = [client.submit(decide_all, todo[start:start + chunk], settings, pure=False)
               for start in range(0, len(todo), chunk)]
    for future in as_completed(futures):
        yield from future.result()


def run(inputs: Union[Mapping[str, Item], Iterable[Any]], output: Union[str, os.PathLike], motion: str = "translation",
        method: str = "auto", check_certificates: bool = False, client: Any = None,
        progress: Union[bool, Callable[[int, int], None]] = True, chunk: int = 8, hands: str = "two",
        certificate: bool = False) -> list:
    """Decides every input not yet in ``output`` (JSON Lines), on ``client``
    (a dask.distributed Client) or here; returns the records of ``inputs``
    in their order. ``inputs``: a mapping key -> item, or items (paths,
    keyed by their text) or (key, item) pairs. On a client, ``chunk``
    inputs make one task. ``hands`` and ``certificate`` as in
    interlock.partition (see the module's docstring for the records)."""
    if chunk < 1:
        raise interlock.InputError.at("", "chunk", f"{chunk} inputs per task (at least 1)")
    pairs = _keyed(inputs)
    settings = dict(motion=motion, method=method, check_certificates=check_certificates, hands=hands,
                    certificate=certificate)
    output = os.fspath(output)
    # In the order of _settings: the key, then SETTINGS.
    wanted = {key: (key, motion, method, check_certificates, hands, certificate) for key, _ in pairs}
    kept = {}
    for record in _read(output):
        kept.setdefault(_settings(record), record)
    todo = [(key, item) for key, item in pairs if wanted[key] not in kept]
    bar = _Progress(len(todo), progress is True)
    with open(output, "a", encoding="utf-8") as file:
        for record in _computed(todo, settings, client, chunk):
            file.write(_line(record))
            file.flush()
            kept[_settings(record)] = record
            bar.step()
            if callable(progress):
                progress(bar.done, bar.total)
    ours = [kept[wanted[key]] for key, _ in pairs]
    chosen = set(wanted.values())
    others = [record for settings_key, record in kept.items() if settings_key not in chosen]
    temporary = output + ".tmp"
    with open(temporary, "w", encoding="utf-8") as file:
        file.writelines(_line(record) for record in ours + others)
    os.replace(temporary, output)
    return ours
