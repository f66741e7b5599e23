#!/usr/bin/env python3
"""The doc test: every command transcript in README.md, docs/*.md and
examples/**/README.md runs and prints what the page shows.

A transcript is a fenced code block with a line beginning with `$ `. Each
`$ ` line is a command (a line ending in a backslash continues on the next),
the lines after it, up to the next `$ ` line or the end of the block, are its
expected stdout and stderr together. Fenced blocks without `$ ` lines (setup
recipes, file formats, code) are not run. Rules for the expected text:

- a line that is only `...` (indented or not) stands for any number of lines;
- times (`0.031 s`, `12 ms`, JSON's `"seconds": 0.031`) compare equal
  whatever their value;
- exit codes are not compared; show one with `; echo "exit $?"` if it matters.

The commands of one page run in order, with bash, in one fresh directory that
looks like the repository root (a symbolic link to each of its top-level
entries) with `build/apps/interlock` the binary under test, so a page may
write a file in the current directory and read it back later. Writing into
the repository's folders (`docs/pictures/...`) would change the source tree:
transcripts write to the current directory only.

A block after the line `<!-- doctest: skip because REASON -->` is not run; the
skipped blocks are listed with their reasons. Keep them rare: a transcript
that cannot run is usually one to shorten.
"""

import argparse
import dataclasses
import difflib
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

FENCE = re.compile(r"^(\s*)(`{3,}|~{3,})")
SKIP = re.compile(r"^\s*<!--\s*doctest:\s*skip because\s+(.+?)\s*-->\s*$")
TIME = re.compile(r"\b\d+(?:\.\d+)?(?:e[-+]?\d+)? (s|ms)\b")
JSON_TIME = re.compile(r'("\w*seconds": ?)-?\d+(?:\.\d+)?(?:e[-+]?\d+)?')
ELLIPSIS = "..."
COMMAND_TIMEOUT = 120  # seconds; a doc's command should take a few at most


@dataclasses.dataclass
class Command:
    page: pathlib.Path
    line: int  # 1-based, of the `$ ` line
    text: str  # for bash: continuation lines kept with their backslashes
    expected: list  # of (line number, text)


@dataclasses.dataclass
class Block:
    line: int  # of the opening fence
    commands: list
    skip_reason: str = ""


def blocks_of(page: pathlib.Path) -> list:
    """The page's fenced blocks that hold a `$ ` line, in order."""
    lines = page.read_text(encoding="utf-8").splitlines()
    found, i = [], 0
    while i < len(lines):
        opening = FENCE.match(lines[i])
        if not opening:
            i += 1
            continue
        end = next((j for j in range(i + 1, len(lines)) if lines[j].strip().startswith(opening.group(2))), len(lines))
        indent = len(opening.group(1))  # a block in a list item: its lines indented as its fence
        body = [(n + 1, lines[n][indent:] if not lines[n][:indent].strip() else lines[n]) for n in range(i + 1, end)]
        if any(text.startswith("$ ") for _, text in body):
            previous = next((lines[n] for n in range(i - 1, -1, -1) if lines[n].strip()), "")
            skip = SKIP.match(previous)
            found.append(Block(i + 1, commands_of(page, body), skip.group(1) if skip else ""))
        i = end + 1
    return found


def commands_of(page: pathlib.Path, body: list) -> list:
    commands, k = [], 0
    while k < len(body):
        number, text = body[k]
        if not text.startswith("$ "):
            raise SystemExit(f"{page}:{number}: a transcript block must begin with a `$ ` line")
        command = [text[2:]]
        while command[-1].endswith("\\") and k + 1 < len(body):
            k += 1
            command.append(body[k][1])
        k += 1
        expected = []
        while k < len(body) and not body[k][1].startswith("$ "):
            expected.append((body[k][0], body[k][1].rstrip()))
            k += 1
        commands.append(Command(page, number, "\n".join(command), expected))
    return commands


def normalised(text: str) -> str:
    return JSON_TIME.sub(r"\1<time>", TIME.sub(r"<time> \1", text.rstrip()))


def first_mismatch(expected: list, got: list):
    """None if `got` matches `expected` (`...` lines matching any run of
    lines), else (k, p): expected[k] matched nowhere, got[p] the first line
    it could have matched."""
    positions = {0}  # where in `got` expected[k:] may begin
    for k, line in enumerate(expected):
        before = min(positions)
        if line.strip() == ELLIPSIS:
            positions = set(range(before, len(got) + 1))
        else:
            positions = {p + 1 for p in positions if p < len(got) and normalised(got[p]) == normalised(line)}
        if not positions:
            return k, before
    return None if len(got) in positions else (len(expected), max(positions))


def sandbox(root: pathlib.Path, interlock: pathlib.Path, python: str, where: pathlib.Path) -> dict:
    """`where` made to look like the repository root; the environment to run in."""
    for entry in root.iterdir():
        if not entry.name.startswith("build") and entry.name != ".git":
            (where / entry.name).symlink_to(entry)
    (where / "build" / "apps").mkdir(parents=True)
    (where / "build" / "apps" / "interlock").symlink_to(interlock)
    tools = where / ".doctest-bin"
    tools.mkdir()
    (tools / "python3").write_text(f'#!/bin/sh\nexec "{python}" "$@"\n')  # a script: a venv's python stays one
    (tools / "python3").chmod(0o755)
    return dict(os.environ, PATH=f"{tools}{os.pathsep}{os.environ.get('PATH', '')}", LC_ALL="C",
                PYTHONDONTWRITEBYTECODE="1")


def run(command: Command, where: pathlib.Path, environment: dict) -> list:
    try:
        done = subprocess.run(["bash", "-c", command.text], cwd=where, env=environment, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, timeout=COMMAND_TIMEOUT)
        output = done.stdout
    except subprocess.TimeoutExpired as e:
        output = (e.stdout or b"").decode(errors="replace") + f"<doctest: no answer within {COMMAND_TIMEOUT} s>\n"
    output = output.replace(f"{where}/", "")
    return [line.rstrip() for line in output.rstrip("\n").split("\n")] if output.strip() else []


def report(command: Command, root: pathlib.Path, got: list, mismatch: tuple) -> str:
    k, p = mismatch
    page = command.page.relative_to(root)
    printed = repr(got[p]) if p < len(got) else "the end of the output"
    if k < len(command.expected):
        number, line = command.expected[k]
        place = f"{page}:{number}: expected {line!r}, printed {printed}"
    else:
        place = f"{page}:{command.line}: the output goes on after the last line shown, with {printed}"
    diff = difflib.unified_diff([normalised(text) for _, text in command.expected], [normalised(x) for x in got],
                                "shown in the page", "printed", lineterm="", n=2)
    return "\n".join([f"{page}:{command.line}: $ {command.text}", place, *diff, ""])


def check_page(page: pathlib.Path, root: pathlib.Path, interlock: pathlib.Path):
    """The page's failure reports, how many commands ran, the skip notes."""
    failures, ran, skipped = [], 0, []
    name = page.relative_to(root)
    blocks = blocks_of(page)
    if not blocks:
        return failures, ran, skipped
    with tempfile.TemporaryDirectory(prefix="interlock-doctest-") as directory:
        where = pathlib.Path(directory)
        environment = sandbox(root, interlock, sys.executable, where)
        for block in blocks:
            if block.skip_reason:
                skipped.append(f"{name}:{block.line}: skipped because {block.skip_reason}")
                continue
            for command in block.commands:
                start = time.monotonic()
                got = run(command, where, environment)
                ran += 1
                if time.monotonic() - start > 10:
                    print(f"{name}:{command.line}: slow ({time.monotonic() - start:.0f} s) for a doc")
                mismatch = first_mismatch([text for _, text in command.expected], got)
                if mismatch is not None:
                    failures.append(report(command, root, got, mismatch))
    return failures, ran, skipped


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--interlock", required=True, type=pathlib.Path, help="the binary under test")
    parser.add_argument("--root", required=True, type=pathlib.Path, help="the repository")
    parser.add_argument("pages", nargs="*", type=pathlib.Path, help="default: every page with transcripts")
    arguments = parser.parse_args()
    root = arguments.root.resolve()
    pages = [p.resolve() for p in arguments.pages] or sorted(
        {root / "README.md", *root.glob("docs/*.md"), *root.glob("examples/**/README.md")})

    failures, ran, skipped = [], 0, []
    for page in pages:
        page_failures, page_ran, page_skipped = check_page(page, root, arguments.interlock.resolve())
        failures += page_failures
        ran += page_ran
        skipped += page_skipped

    print(*failures, sep="\n")
    print(*skipped, sep="\n")
    print(f"doc test: {ran} commands run, {len(failures)} printed other than shown, {len(skipped)} blocks skipped")
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
