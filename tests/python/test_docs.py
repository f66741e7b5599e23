"""docs/python.md's examples run as written (doctest), from a directory
that holds only the repository's examples/."""

import doctest
import os

from conftest import ROOT


def test_the_guide_runs_as_written(tmp_path, monkeypatch):
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    monkeypatch.chdir(tmp_path)
    failures, tried = doctest.testfile(str(ROOT / "docs" / "python.md"), module_relative=False,
                                       optionflags=doctest.ELLIPSIS)
    assert tried > 20 and failures == 0
    assert (tmp_path / "results.jsonl").exists()
    assert os.path.getsize(tmp_path / "results.jsonl") > 0
