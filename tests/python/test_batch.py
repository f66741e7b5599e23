"""interlock.batch and examples/python/dask_batch.py on a two-worker
LocalCluster on the loopback address: the same file as deciding one by one
here, resumable, with errors as records."""

import json
import sys

import pytest

import interlock
from conftest import ROOT
from interlock import batch

sys.path.insert(0, str(ROOT / "examples" / "python"))
import dask_batch  # noqa: E402


@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address="127.0.0.1:0",
                      processes=True) as cluster, Client(cluster) as connected:
        yield connected


def inputs():
    out = dict(dask_batch.generated(12, seed=3))
    out["six tetrahedra"] = str(ROOT / "examples/six_tetrahedra/assembly.json")
    out["corner contacts"] = interlock.read_contacts(ROOT / "examples/contacts/corner_touch_2d.json")
    out["missing"] = str(ROOT / "examples/no_such_assembly.json")
    return out


def test_the_generated_families_have_their_answers(tmp_path):
    records = batch.run(dask_batch.generated(9), tmp_path / "families.jsonl", motion="translation", progress=False)
    for record in records:
        family = record["input"].split("-")[0]
        assert record["result"] == ("interlocked" if family == "pinwheel" else "separable"), record


def test_cluster_gives_the_file_of_a_local_run(client, tmp_path):
    here, there = tmp_path / "here.jsonl", tmp_path / "there.jsonl"
    local = batch.run(inputs(), here, motion="rigid", progress=False)
    distributed = batch.run(inputs(), there, motion="rigid", client=client, progress=False)
    one_each = batch.run(inputs(), tmp_path / "one.jsonl", motion="rigid", client=client, progress=False, chunk=1)
    assert local == distributed == one_each
    assert here.read_bytes() == there.read_bytes() == (tmp_path / "one.jsonl").read_bytes()
    by_key = {record["input"]: record for record in local}
    six = by_key["six tetrahedra"]
    direct = interlock.solve(interlock.read_assembly(ROOT / "examples/six_tetrahedra/assembly.json"), motion="rigid")
    assert (six["result"], six["subset"], six["twist"]) == (direct.result, direct.subset, [str(x) for x in direct.twist])
    missing = by_key["missing"]
    assert missing["result"] == "error" and missing["error"]["file"].endswith("no_such_assembly.json")
    assert by_key["corner contacts"]["result"] == "separable"


def test_resume_decides_only_what_is_missing(client, tmp_path):
    output = tmp_path / "batch.jsonl"
    complete = batch.run(inputs(), output, motion="translation", client=client, progress=False)
    expected = output.read_bytes()
    lines = expected.decode().splitlines(keepends=True)
    # An interrupted run: five records in another order, then a line cut short.
    output.write_text("".join(lines[7:12]) + lines[12][:20])
    calls = []
    again = batch.run(inputs(), output, motion="translation", client=client, progress=lambda d, t: calls.append(t))
    assert again == complete and output.read_bytes() == expected
    assert calls and calls[0] == len(complete) - 5
    calls.clear()
    batch.run(inputs(), output, motion="translation", progress=lambda d, t: calls.append(t))
    assert calls == [] and output.read_bytes() == expected
    # Other settings are other records: kept, after those asked for.
    batch.run({"six": str(ROOT / "examples/six_tetrahedra/assembly.json")}, output, motion="rigid", progress=False)
    records = [json.loads(line) for line in output.read_text().splitlines()]
    assert records[0]["input"] == "six" and len(records) == len(complete) + 1


def test_the_example_script_on_a_local_cluster(tmp_path, capsys):
    output = tmp_path / "example.jsonl"
    assert dask_batch.main(["--count", "6", "--workers", "2", "--output", str(output)]) == 0
    assert "6 assemblies (rigid)" in capsys.readouterr().out
    assert len(output.read_text().splitlines()) == 6


def test_any_hands_and_certificates_in_records(tmp_path, root):
    square = interlock.read_contacts(root / "examples/contacts/square_in_frame_2d.json")
    inputs = {"square": square, "burr": str(root / "examples/voxels/burr3.puz")}
    records = batch.run(inputs, tmp_path / "hands.jsonl", motion="rigid", hands="any", certificate=True,
                        progress=False)
    by_key = {record["input"]: record for record in records}
    assert (by_key["square"]["result"], by_key["square"]["subset"]) == ("mobile", ["B1", "B2"])
    assert by_key["square"]["motion_field"] == {"B1": ["0", "0", "-1"], "B2": ["0", "0", "-1"]}
    assert (by_key["burr"]["result"], by_key["burr"]["bound"]) == ("locked", "outer")
    assert all(record["certified"] == "valid" for record in records)
    two = batch.run(inputs, tmp_path / "hands.jsonl", motion="rigid", certificate=True, progress=False)
    assert [r["hands"] for r in two] == ["two", "two"] and all(r["certified"] == "valid" for r in two)
    assert len((tmp_path / "hands.jsonl").read_text().splitlines()) == 4  # the other settings' records kept
