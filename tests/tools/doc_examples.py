#!/usr/bin/env python3
"""Runs the shell examples of Markdown files (README.md, the pages of docs/) as written.

Every ```sh block is run with bash (-e -u -o pipefail), in file order, the files in the
order given (--doc, repeated; then, with --pages DIR, every DIR/*.md not named by --doc,
by name), in one scratch folder that holds links to the repository's samples/, scripts/, tests/ and build/ (so the
examples' relative paths work) and with the heatcover under test first on PATH. A block
is annotated by HTML comments on the lines right above its fence:

  <!-- example: skip: REASON -->     not run (REASON is printed; it must not be empty)
  <!-- example: before: COMMAND -->  run before the block (an input the text names but
                                     no earlier block writes); several lines allowed
  <!-- example: after: COMMAND -->   run after it (tidying up, checks)

Blocks in other languages (```text for synopses, ```csv, ```json) are not run. Exit
status 0 when every block not skipped exits 0; 1 otherwise, naming the block's line and
its stderr. A block that names an output with `-o FILE` must have written FILE; FILE (and
what --save-model, --report, ... name) is removed before the block runs, after its `before`
commands, as if the example were started afresh (heatcover refuses to replace a file
without --overwrite). --work DIR: the scratch folder, emptied first.

A page may use what an earlier page wrote (the heat raster of docs/classify.md, the routes
of docs/plan.md): the pages run in one folder, as a reader going through them would.

Usage: doc_examples.py --doc README.md [--doc docs/PAGE.md ...] [--pages docs]
                       --heatcover BIN [--repo DIR] [--work DIR]
                       [--list] [--only [PAGE.md:]LINE,...] [--keep]
"""
import argparse
import glob
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

# Options by which heatcover names a file it writes.
OUTPUT_OPTIONS = {"-o", "--save-model", "--report", "--classes-out", "--probabilities",
                  "--suggest-out", "--json"}
ANNOTATION = re.compile(r"^<!--\s*example:\s*(skip|before|after)\s*:\s*(.*?)\s*-->\s*$")


def tracked_folders(repo):
    try:
        names = subprocess.run(["git", "-C", repo, "ls-files", "-z"], stdout=subprocess.PIPE,
                               stderr=subprocess.DEVNULL, check=True).stdout.decode().split("\0")
        tops = {n.split("/")[0] for n in names if "/" in n}
    except (OSError, subprocess.CalledProcessError):  # not a git checkout: every folder but outputs
        tops = {n for n in os.listdir(repo) if n not in ("build", "out")}
    return sorted(n for n in tops if not n.startswith(".") and os.path.isdir(os.path.join(repo, n)))


# Ground-station formats written one file per UAV: `-o mission.plan` writes
# mission-uav1.plan, mission-uav2.plan, ... beside it (docs/export.md); a route
# over its app's waypoint ceiling writes -part1, -part2, ... (docs/fly-dji-litchi.md).
PER_UAV_EXTENSIONS = (".plan", ".waypoints", ".kmz", ".csv")


def written(work, f):
    path = os.path.join(work, f)
    if os.path.exists(path):
        return True
    stem, ext = os.path.splitext(path)
    return ext in PER_UAV_EXTENSIONS and any(glob.glob(glob.escape(stem) + suffix + ext) for suffix in ("-uav*", "-part*"))


def blocks(path):
    """Yields (line, language, text, annotations) for every fenced block of the file."""
    lines = open(path, encoding="utf-8").read().split("\n")
    i = 0
    while i < len(lines):
        m = re.match(r"^```(\w*)\s*$", lines[i])
        if not m:
            i += 1
            continue
        start, lang = i + 1, m.group(1)
        notes = []
        k = i - 1
        while k >= 0 and ANNOTATION.match(lines[k]):
            kind, value = ANNOTATION.match(lines[k]).groups()
            notes.insert(0, (kind, value))
            k -= 1
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        yield start, lang, "\n".join(lines[i + 1:j]), notes
        i = j + 1


def outputs(text):
    """The files a block says it writes with -o (not '-', not a folder ending in /)."""
    found = []
    joined = text.replace("\\\n", " ")
    for line in joined.split("\n"):
        code = line.split(" #", 1)[0]
        try:
            words = shlex.split(code, comments=True)
        except ValueError:
            continue
        for a, b in zip(words, words[1:]):
            if a in OUTPUT_OPTIONS and b != "-" and not b.endswith("/"):
                found.append(b)
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--doc", action="append", default=[], help="a Markdown file (repeatable, run in order)")
    ap.add_argument("--pages", help="a folder whose other *.md files run after the --doc files, by name")
    ap.add_argument("--heatcover", required=True)
    ap.add_argument("--repo", default=os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__)))))
    ap.add_argument("--work")
    ap.add_argument("--list", action="store_true", help="list the blocks and what is done with them")
    ap.add_argument("--only", help="comma-separated fence lines (PAGE.md:LINE or LINE): run only these blocks")
    ap.add_argument("--keep", action="store_true", help="keep the scratch folder")
    args = ap.parse_args()

    docs = [os.path.abspath(d) for d in args.doc]
    if args.pages:
        docs += sorted(p for p in glob.glob(os.path.join(os.path.abspath(args.pages), "*.md"))
                       if p not in docs)
    if not docs:
        print("doc_examples.py: no file to run (--doc or --pages)", file=sys.stderr)
        return 1
    repo = os.path.abspath(args.repo)
    only = set(args.only.split(",")) if args.only else None
    pages = []
    for doc in docs:
        sh = [b for b in blocks(doc) if b[1] == "sh"]
        bad_notes = [b[0] for b in sh for kind, value in b[3] if kind == "skip" and not value]
        if bad_notes:
            print(f"{doc}: a skip needs a reason (blocks at lines {bad_notes})", file=sys.stderr)
            return 1
        pages.append((doc, sh))
    if args.list:
        for doc, sh in pages:
            for line, _, text, notes in sh:
                skip = [v for k, v in notes if k == "skip"]
                first = text.strip().split("\n")[0]
                print(f"{os.path.basename(doc)}:{line}\t{'skip: ' + skip[0] if skip else 'run'}\t{first}")
        return 0

    # A fresh scratch folder each run (a --work folder left by an earlier run is emptied;
    # rmtree removes the links to the repository, never what they point to).
    work = os.path.abspath(args.work) if args.work else tempfile.mkdtemp(prefix="doc-examples-")
    if args.work and os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work, exist_ok=True)
    # The repository's own folders (samples/, scripts/, qgis/, ...), linked: those git tracks,
    # so that what a user made in the checkout (out/ of the quick start, build/) is neither
    # seen nor written by the examples.
    linked = tracked_folders(repo)
    for name in linked:
        os.symlink(os.path.join(repo, name), os.path.join(work, name))
    bindir = os.path.join(work, ".bin")
    os.makedirs(bindir, exist_ok=True)
    wrapper = os.path.join(bindir, "heatcover")
    if not os.path.lexists(wrapper):
        os.symlink(os.path.abspath(args.heatcover), wrapper)
    env = dict(os.environ)
    env["PATH"] = bindir + os.pathsep + env.get("PATH", "")
    env.setdefault("QT_QPA_PLATFORM", "offscreen")
    failures, total_ran = [], 0
    for doc, sh in pages:
        ran, skipped, failed = run_page(doc, sh, work, linked, env, only, failures)
        total_ran += ran
        print(f"{os.path.basename(doc)}: {ran} blocks run, {skipped} skipped, {failed} failed",
              file=sys.stderr)
    for f in failures:
        print(f, file=sys.stderr)
    if not args.keep and not args.work:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures or total_ran == 0 else 0


def run_page(doc, sh, work, linked, env, only, failures):
    """Runs the ```sh blocks of one file; returns (run, skipped, failed)."""
    ran, skipped, failed = 0, 0, 0
    name = os.path.basename(doc)
    for line, _, text, notes in sh:
        if only is not None and str(line) not in only and f"{name}:{line}" not in only:
            continue
        skip = [v for k, v in notes if k == "skip"]
        where = f"{name}:{line}"
        if skip:
            skipped += 1
            print(f"{where}: skipped: {skip[0]}", file=sys.stderr)
            continue
        # Each example is run as a user starting it would: what it writes (-o and the other
        # output options) is not there yet, since heatcover refuses to replace a file
        # without --overwrite. Removed after the block's `before` commands, inside the
        # scratch folder only.
        removals = []
        for f in outputs(text):
            norm = os.path.normpath(f)
            if os.path.isabs(norm) or norm.startswith("..") or norm.split(os.sep)[0] in linked:
                continue
            removals.append("rm -rf -- " + shlex.quote(norm))
            stem, ext = os.path.splitext(norm)
            if ext in PER_UAV_EXTENSIONS:
                removals.append(f"rm -f -- {shlex.quote(stem)}-uav*{ext}")
        script = "\n".join([v for k, v in notes if k == "before"] + removals + [text] +
                           [v for k, v in notes if k == "after"])
        t0 = time.monotonic()
        proc = subprocess.run(["bash", "-euo", "pipefail", "-c", script], cwd=work, env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        ran += 1
        missing = [f for f in outputs(text) if not written(work, f)]
        status = "ok" if proc.returncode == 0 and not missing else "FAILED"
        print(f"{where}: {status} ({time.monotonic() - t0:.1f} s)", file=sys.stderr)
        if proc.returncode != 0:
            tail = "\n".join(proc.stderr.strip().split("\n")[-8:])
            failures.append(f"{where}: exit {proc.returncode}\n{tail}")
            failed += 1
        elif missing:
            failures.append(f"{where}: did not write {', '.join(missing)}")
            failed += 1
    return ran, skipped, failed


if __name__ == "__main__":
    sys.exit(main())
