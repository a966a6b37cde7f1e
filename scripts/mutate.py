#!/usr/bin/env python3
"""Mutation testing of marea's physics and optics code (run on demand, not in CI).

Applies each mutation of scripts/mutations.py one at a time (an exact textual
search/replace that must match exactly once), rebuilds only the affected test
executables with ninja in an existing build directory, runs them (filtered to
the relevant tests), restores the file and prints a table: mutation, file,
killed/survived, by which test.

The original bytes of the mutated file are kept in memory and in a journal
(<build>/mutate/journal.json + a copy of the file); the file is restored in a
`finally` block, on SIGINT/SIGTERM/SIGHUP, and, should the script itself be
killed -9, by the next run before it does anything else. At the end the build
is brought back to the unmutated sources.

  scripts/mutate.py [--build build] [--only REGEX] [--skip-exe REGEX] [--list]
                    [--markdown FILE] [--timeout 600]

A mutation is *killed* when a test fails or crashes, the build fails, or the
run exceeds the timeout; *survived* when every selected test passes.
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from mutations import MUTATIONS  # noqa: E402


class Interrupted(Exception):
    pass


def on_signal(signum, _frame):
    raise Interrupted(f"signal {signum}")


def journal_paths(build):
    d = os.path.join(build, "mutate")
    return d, os.path.join(d, "journal.json"), os.path.join(d, "original")


def recover(build):
    """Restores a file a previous, killed run left mutated."""
    _, journal, original = journal_paths(build)
    if not os.path.exists(journal):
        return
    with open(journal) as f:
        path = json.load(f)["path"]
    shutil.copyfile(original, os.path.join(ROOT, path))
    os.remove(journal)
    print(f"mutate: restored {path} left mutated by an interrupted run", file=sys.stderr)


class Mutated:
    """Context manager: the file holds the mutation inside the `with` only."""

    def __init__(self, build, m):
        self.build, self.m = build, m
        self.path = os.path.join(ROOT, m["file"])

    def __enter__(self):
        with open(self.path, "rb") as f:
            self.original = f.read()
        text = self.original.decode()
        count = text.count(self.m["find"])
        if count != 1:
            raise ValueError(f"{self.m['id']}: search text occurs {count} times in {self.m['file']} (must be 1)")
        d, journal, original = journal_paths(self.build)
        os.makedirs(d, exist_ok=True)
        with open(original, "wb") as f:
            f.write(self.original)
        with open(journal, "w") as f:
            json.dump({"path": self.m["file"]}, f)
        with open(self.path, "wb") as f:
            f.write(text.replace(self.m["find"], self.m["replace"]).encode())
        return self

    def __exit__(self, *exc):
        with open(self.path, "wb") as f:
            f.write(self.original)
        with open(self.path, "rb") as f:
            assert f.read() == self.original, f"could not restore {self.path}"
        _, journal, _ = journal_paths(self.build)
        if os.path.exists(journal):
            os.remove(journal)
        return False


def ninja(build, targets, timeout):
    r = subprocess.run(["ninja", "-C", build, "-j2", *targets], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, timeout=timeout)
    return r.returncode == 0, r.stdout


def find_exe(build, name):
    for sub in ("tests", "."):
        p = os.path.join(build, sub, name)
        if os.path.exists(p):
            return p
    raise FileNotFoundError(f"test executable {name} not found under {build}")


def run_tests(build, m, timeout):
    """Runs the mutation's test executables; returns (killed, by-which-tests)."""
    failed = []
    deadline = time.monotonic() + timeout
    for exe, gfilter in m["tests"]:
        cmd = [find_exe(build, exe), f"--gtest_filter={gfilter}", "--gtest_brief=1"]
        try:
            r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               timeout=max(1.0, deadline - time.monotonic()), cwd=os.path.join(build, "tests"))
        except subprocess.TimeoutExpired:
            failed.append(f"{exe} (timeout)")
            continue
        names = re.findall(r"^\[  FAILED  \] (\S+?)(?:,|\s|$)", r.stdout, re.M)
        names = sorted(set(n for n in names if "." in n))
        if r.returncode != 0 and not names:
            names = [f"{exe} (exit {r.returncode})"]
        failed += names
    return bool(failed), failed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--only", default="", help="regex on mutation ids")
    ap.add_argument("--skip-exe", default="", help="regex: leave these test executables out (e.g. to measure "
                    "which mutations the suite without some tests kills)")
    ap.add_argument("--list", action="store_true", help="list the mutations and exit")
    ap.add_argument("--markdown", help="also write the table as Markdown to this file")
    ap.add_argument("--timeout", type=float, default=600, help="seconds per mutation for build + tests")
    args = ap.parse_args()
    build = os.path.abspath(args.build)
    if not os.path.exists(os.path.join(build, "build.ninja")):
        sys.exit(f"mutate: {build} is not a configured Ninja build directory (run scripts/build.sh first)")
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, on_signal)
    recover(build)

    chosen = [m for m in MUTATIONS if re.search(args.only, m["id"])]
    if args.skip_exe:
        chosen = [dict(m, tests=[t for t in m["tests"] if not re.fullmatch(args.skip_exe, t[0])]) for m in chosen]
        chosen = [m for m in chosen if m["tests"]]
    if args.list:
        for m in chosen:
            print(f"{m['id']:28} {m['file']:40} {m['what']}")
        return 0
    ids = [m["id"] for m in MUTATIONS]
    assert len(ids) == len(set(ids)), "duplicate mutation ids"

    # The unmutated sources must build and pass the selected tests, or every
    # mutation would look killed.
    targets = sorted({exe for m in chosen for exe, _ in m["tests"]})
    ok, log = ninja(build, targets, args.timeout * 4)
    if not ok:
        sys.exit("mutate: the unmutated build fails:\n" + log[-3000:])
    baseline_fail = []
    for pair in sorted({tuple(t) for m in chosen for t in m["tests"]}):
        killed, by = run_tests(build, {"tests": [pair]}, args.timeout)
        if killed:
            baseline_fail.append(f"{pair[0]} --gtest_filter={pair[1]}: {', '.join(by)}")
    if baseline_fail:
        sys.exit("mutate: tests fail without any mutation:\n  " + "\n  ".join(baseline_fail))

    rows = []
    try:
        for i, m in enumerate(chosen, 1):
            t0 = time.monotonic()
            print(f"[{i}/{len(chosen)}] {m['id']}: {m['what']}", flush=True)
            try:
                with Mutated(build, m):
                    ok, log = ninja(build, [exe for exe, _ in m["tests"]], args.timeout)
                    if not ok:
                        status, by = "killed", ["build error"]
                    else:
                        killed, by = run_tests(build, m, args.timeout - (time.monotonic() - t0))
                        status = "killed" if killed else "SURVIVED"
            except ValueError as e:
                status, by = "not applied", [str(e)]
            except subprocess.TimeoutExpired:
                status, by = "killed", ["timeout"]
            rows.append((m["id"], m["file"], status, by, time.monotonic() - t0))
            print(f"    -> {status} {'; '.join(by[:3])}{' ...' if len(by) > 3 else ''} ({rows[-1][4]:.0f} s)",
                  flush=True)
    except Interrupted as e:
        print(f"mutate: interrupted ({e}); the file was restored", file=sys.stderr)
    finally:
        # Bring the build back to the unmutated sources.
        ninja(build, targets, args.timeout * 4)

    print_table(rows, args.markdown)
    if any(r[2] == "not applied" for r in rows):
        return 2
    return 1 if any(r[2] == "SURVIVED" for r in rows) else 0


def print_table(rows, markdown):
    w = max([len(r[0]) for r in rows] + [8])
    print(f"\n{'mutation':{w}}  {'file':40}  {'result':11}  by")
    for id_, file, status, by, _ in rows:
        print(f"{id_:{w}}  {file:40}  {status:11}  {', '.join(by[:2])}{' (+%d)' % (len(by) - 2) if len(by) > 2 else ''}")
    killed = sum(r[2] == "killed" for r in rows)
    print(f"\n{killed}/{len(rows)} killed, {sum(r[2] == 'SURVIVED' for r in rows)} survived")
    if markdown:
        with open(markdown, "w") as f:
            f.write("| mutation | file | result | killed by |\n|---|---|---|---|\n")
            for id_, file, status, by, _ in rows:
                shown = ", ".join(f"`{b}`" for b in by[:2]) + (f" (+{len(by) - 2})" if len(by) > 2 else "")
                f.write(f"| {id_} | {file} | {status} | {shown} |\n")
            f.write(f"\n{killed}/{len(rows)} killed.\n")


if __name__ == "__main__":
    sys.exit(main())
