"""Notes read as the CLI prints them (the library gives data; the shared
renderer apps/note_text.h phrases it for both)."""

import json

import interlock
from conftest import cli_json

CLOCKWISE = {"format": "interlock-polygons/1", "parts": [
    {"name": "a", "polygon": [[0, 0], [0, 1], [1, 1], [1, 0], [1, 0]]},
    {"name": "b", "polygon": [[1, 0], [2, 0], [2, 1], [1, 1]]}]}


def test_notes_are_the_clis_sentences(tmp_path):
    path = tmp_path / "clockwise.json"
    path.write_text(json.dumps(CLOCKWISE))
    assembly = interlock.read_assembly(path)
    expected = ['part "a": dropped 1 repeated consecutive points (zero-length edges)',
                'part "a": clockwise polygon reversed to counter-clockwise']
    assert assembly.notes == expected
    assert interlock.find_contacts(assembly).notes == expected
    cli = cli_json("solve", path)["contacts"]
    assert cli["notes"] == expected
    assert [note["kind"] for note in cli["note_data"]] == ["repeated_points", "clockwise_polygon"]
    assert cli["note_data"][0] == {"kind": "repeated_points", "part": "a", "count": 1}
