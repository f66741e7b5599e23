#!/usr/bin/env python3
"""The synopsis at the top of docs/cli.md names exactly the options that each
subcommand's --help lists: an option added to the program without a word
in the synopsis (or one the synopsis still shows after it went) fails."""

import argparse
import pathlib
import re
import subprocess
import sys

OPTION = re.compile(r"--[a-z][a-z-]*")
HELP_OPTION = re.compile(r"^\s+(?:-\w,)?(--[a-z][a-z-]*)", re.MULTILINE)


def synopsis(page: pathlib.Path) -> dict:
    """Subcommand -> the options its lines of the first fenced block name."""
    block = page.read_text(encoding="utf-8").split("```")[1]
    options, current = {}, None
    for line in block.splitlines():
        start = re.match(r"\s*interlock (\w+)", line)
        if start:
            current = start.group(1)
        if current and not line.lstrip().startswith("interlock --"):
            options.setdefault(current, set()).update(OPTION.findall(line))
    return options


def listed_by_help(interlock: pathlib.Path, subcommand: str) -> set:
    shown = subprocess.run([str(interlock), subcommand, "--help"], capture_output=True, text=True, check=True)
    return set(HELP_OPTION.findall(shown.stdout)) - {"--help"}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--interlock", required=True, type=pathlib.Path)
    parser.add_argument("--page", required=True, type=pathlib.Path, help="docs/cli.md")
    arguments = parser.parse_args()
    problems = []
    for subcommand, shown in synopsis(arguments.page).items():
        listed = listed_by_help(arguments.interlock, subcommand)
        where = f"{arguments.page}: synopsis of `{subcommand}`"
        problems += [f"{where} lacks {option} (in --help)" for option in sorted(listed - shown)]
        problems += [f"{where} shows {option}, not in --help" for option in sorted(shown - listed)]
    print(*problems, sep="\n")
    print(f"synopsis: {len(problems)} differences from --help")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
