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


def test_the_package_docstring_runs_as_written(monkeypatch):
    import interlock
    monkeypatch.chdir(ROOT)
    failures, tried = doctest.testmod(interlock)
    assert tried >= 3 and failures == 0
