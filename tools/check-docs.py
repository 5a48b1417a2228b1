#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Checks the documentation a user reads first (standard library only).

  python3 tools/check-docs.py [--studio BINARY] [--scratch DIR] [--links-only]

1. Links: every relative link and image in README.md, CHANGELOG.md, CONTRIBUTING.md,
   docs/**/*.md and resources/dataset/README.md must name a file or folder of the repository,
   and a "#fragment" a heading of the file it points to (as a git forge makes anchors) —
   outside code blocks and code spans; links with a scheme (https:, mailto:) are not followed.
2. The quick start: every command of README.md's quick-start block (the ```sh block between
   <!-- quick-start --> and <!-- /quick-start -->) is run, in order, in a scratch folder with
   BINARY's folder first on PATH — at tiny scale: `--preset quick` becomes a configuration of
   the same pipeline on the classes the block's text needs, with one training epoch and six
   generations (as tests/e2e run tiny jobs), so the check costs seconds. Each must exit 0.

Exits 1 naming each dead link or failing command. Registered as the docs_check_test test
(cmake/CalligraphyDocs.cmake).
"""

import argparse
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import unicodedata
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# The quick start's main job at tiny scale: the quick preset's pipeline, small. The classes are
# what the quick start's write-text needs (its characters' strokes and their stand-ins).
TINY_CONFIG = {
    "description": "tools/check-docs.py: the README's quick start at tiny scale",
    "classes": ["heng"],
    "evaluator": {"epochs": 1},
    "classifier": {"epochs": 1, "per_type": 10, "fakes": 60},
    "verification": {"strokes_per_grade": 5},
    "learning": {"population": 6, "generations": 6, "samples": 2, "checkpoint_every": 2},
    "render": {"width": 192, "height": 108},
}


def documents():
    names = ["README.md", "CHANGELOG.md", "CONTRIBUTING.md", "resources/dataset/README.md"]
    files = [ROOT / name for name in names if (ROOT / name).exists()]
    files += sorted((ROOT / "docs").rglob("*.md"))
    return files


FENCE = re.compile(r"^\s*(```|~~~)")
LINK = re.compile(r"!?\[(?:[^\]\\]|\\.)*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE = re.compile(r"^\s*\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
HTML_ANCHOR = re.compile(r"<a\s+(?:name|id)=\"([^\"]+)\"")


def prose_lines(text):
    """Yields (number, line) outside fenced code blocks, with code spans blanked."""
    fenced = False
    for number, line in enumerate(text.splitlines(), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if fenced or line.startswith("    ") and not line.lstrip().startswith(("-", "*", "|")):
            continue
        yield number, re.sub(r"`+[^`]*`+", lambda m: " " * len(m.group(0)), line)


def slug(heading):
    """The anchor a git forge (GitHub, GitLab, Gitea) gives a heading."""
    text = re.sub(r"`([^`]*)`", r"\1", heading)
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = re.sub(r"<[^>]+>", "", text).strip().lower()
    kept = []
    for char in text:
        category = unicodedata.category(char)
        if char in " -":
            kept.append("-" if char == " " else char)
        elif char == "_" or category[0] in "LNM":
            kept.append(char)
    return "".join(kept)


def anchors(path, cache={}):
    if path not in cache:
        found, counts = set(), {}
        for _, line in prose_lines(path.read_text(encoding="utf-8")):
            match = HEADING.match(line)
            if match:
                base = slug(match.group(2))
                n = counts.get(base, 0)
                counts[base] = n + 1
                found.add(base if n == 0 else f"{base}-{n}")
            found.update(HTML_ANCHOR.findall(line))
        cache[path] = found
    return cache[path]


def check_links():
    problems = []
    for document in documents():
        text = document.read_text(encoding="utf-8")
        for number, line in prose_lines(text):
            targets = LINK.findall(line)
            reference = REFERENCE.match(line)
            if reference:
                targets.append(reference.group(1))
            for target in targets:
                if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target):
                    continue  # https:, mailto: …: not ours to check
                where = f"{document.relative_to(ROOT)}:{number}"
                path_part, _, fragment = target.partition("#")
                linked = (document.parent / path_part).resolve() if path_part else document
                if not linked.exists():
                    problems.append(f"{where}: dead link {target}: no {path_part}")
                    continue
                try:
                    linked.relative_to(ROOT)
                except ValueError:
                    problems.append(f"{where}: link {target} leaves the repository")
                    continue
                if fragment and linked.suffix == ".md" and fragment not in anchors(linked):
                    problems.append(f"{where}: dead link {target}: {linked.relative_to(ROOT)} "
                                    f"has no heading #{fragment}")
    return problems


def quick_start_commands():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    match = re.search(r"<!-- quick-start -->(.*?)<!-- /quick-start -->", readme, re.S)
    if not match:
        raise SystemExit("check-docs: README.md has no <!-- quick-start --> block")
    block = re.search(r"```sh\n(.*?)```", match.group(1), re.S)
    if not block:
        raise SystemExit("check-docs: README.md's quick start has no ```sh block")
    commands, pending = [], ""
    for line in block.group(1).splitlines():
        line = re.sub(r"\s+#.*$", "", line) if not line.lstrip().startswith("#") else ""
        pending += line.rstrip("\\").strip() + " "
        if not line.endswith("\\") and pending.strip():
            commands.append(pending.strip())
            pending = ""
    if not commands:
        raise SystemExit("check-docs: README.md's quick start has no commands")
    return commands


def run_quick_start(studio, scratch):
    studio = Path(studio).resolve()
    if scratch:
        folder = Path(scratch)
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir(parents=True)
    else:
        folder = Path(tempfile.mkdtemp(prefix="calligraphy-check-docs-"))
    bin_dir = folder / "bin"
    bin_dir.mkdir()
    # The quick start calls the program by name, as an installed package provides it.
    (bin_dir / "calligraphy-studio").symlink_to(studio)
    (folder / "tiny.json").write_text(json.dumps(TINY_CONFIG, indent=2), encoding="utf-8")
    environment = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}",
                       QT_QPA_PLATFORM="offscreen")
    problems = []
    for command in quick_start_commands():
        words = shlex.split(command)
        if words[0] != "calligraphy-studio":
            problems.append(f"quick start: `{command}` does not run calligraphy-studio")
            continue
        tiny = " ".join(words).replace("--preset quick", f"--config {folder / 'tiny.json'}")
        result = subprocess.run(shlex.split(tiny), cwd=folder, env=environment,
                                capture_output=True, text=True, timeout=240)
        print(f"check-docs: quick start: {command} → exit {result.returncode}", file=sys.stderr)
        if result.returncode != 0:
            problems.append(f"quick start: `{command}` (run as `{tiny}`) exited "
                            f"{result.returncode}:\n{result.stderr[-2000:]}")
    if not problems and not scratch:
        shutil.rmtree(folder, ignore_errors=True)
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--studio", help="the calligraphy-studio binary (for the quick start)")
    parser.add_argument("--scratch", help="the quick start's folder (default: a temporary one)")
    parser.add_argument("--links-only", action="store_true", help="skip the quick start")
    arguments = parser.parse_args()
    problems = check_links()
    if not arguments.links_only:
        if not arguments.studio:
            parser.error("--studio BINARY is needed for the quick start (or --links-only)")
        problems += run_quick_start(arguments.studio, arguments.scratch)
    for problem in problems:
        print(f"check-docs: {problem}", file=sys.stderr)
    if problems:
        return 1
    checked = "links" if arguments.links_only else "links and quick start"
    print(f"check-docs: {len(documents())} documents, {checked} fine", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
