#!/usr/bin/env python3
"""Mutation testing of marea's physics and optics code (run on demand, not in CI).

Applies each mutation of scripts/mutations.py one at a time (an exact textual
search/replace that must match exactly once), rebuilds only the affected test
executables with ninja in an existing build directory, runs them (filtered to
the relevant tests), restores the file and prints a table: mutation, file,
killed/survived, by which test.

The original bytes of the mutated file(s) are kept in memory and in a journal
(<build>/mutate/journal.json + copies); the files are restored in a
`finally` block, on SIGINT/SIGTERM/SIGHUP, and, should the script itself be
killed -9, by the next run before it does anything else. At the end the build
is brought back to the unmutated sources.

  scripts/mutate.py [--build build] [--only REGEX] [--skip-exe REGEX] [--list]
                    [--markdown FILE] [--timeout 600] [--test-timeout 120]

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

sys.dont_write_bytecode = True  # no scripts/__pycache__ in the tree
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from mutations import MUTATIONS  # noqa: E402


class Interrupted(Exception):
    pass


def on_signal(signum, _frame):
    raise Interrupted(f"signal {signum}")


def journal_paths(build):
    d = os.path.join(build, "mutate")
    return d, os.path.join(d, "journal.json")


def edits_of(m):
    """A mutation's (file, find, replace) edits: one, or several for a bug in two copies of a formula."""
    return m.get("edits") or [(m["file"], m["find"], m["replace"])]


def recover(build):
    """Restores the files a previous, killed run left mutated."""
    d, journal = journal_paths(build)
    if not os.path.exists(journal):
        return
    with open(journal) as f:
        saved = json.load(f)
    for i, path in enumerate(saved["paths"]):
        shutil.copyfile(os.path.join(d, f"original.{i}"), os.path.join(ROOT, path))
        print(f"mutate: restored {path} left mutated by an interrupted run", file=sys.stderr)
    os.remove(journal)


def check_applies(m):
    """None when every edit's search text occurs exactly once (edits in one file apply in turn), else why not."""
    texts = {}
    for file, find, replace in edits_of(m):
        if file not in texts:
            with open(os.path.join(ROOT, file)) as f:
                texts[file] = f.read()
        count = texts[file].count(find)
        if count != 1:
            return f"{m['id']}: search text occurs {count} times in {file} (must be 1)"
        texts[file] = texts[file].replace(find, replace)
    return None


class Mutated:
    """Context manager: the files hold the mutation inside the `with` only."""

    def __init__(self, build, m):
        self.build, self.m = build, m
        self.originals = {}  # absolute path -> original bytes, in edit order

    def __enter__(self):
        # Check every edit applies exactly once before touching anything.
        problem = check_applies(self.m)
        if problem:
            raise ValueError(problem)
        texts = {}
        for file, find, replace in edits_of(self.m):
            path = os.path.join(ROOT, file)
            if path not in texts:
                with open(path, "rb") as f:
                    self.originals[path] = f.read()
                texts[path] = self.originals[path].decode()
            texts[path] = texts[path].replace(find, replace)
        # Journal first (the originals and their paths), then write the mutants.
        d, journal = journal_paths(self.build)
        os.makedirs(d, exist_ok=True)
        for i, original in enumerate(self.originals.values()):
            with open(os.path.join(d, f"original.{i}"), "wb") as f:
                f.write(original)
        with open(journal, "w") as f:
            json.dump({"paths": [os.path.relpath(p, ROOT) for p in self.originals]}, f)
        for path, text in texts.items():
            with open(path, "wb") as f:
                f.write(text.encode())
        return self

    def __exit__(self, *exc):
        for path, original in self.originals.items():
            with open(path, "wb") as f:
                f.write(original)
            with open(path, "rb") as f:
                assert f.read() == original, f"could not restore {path}"
        _, journal = journal_paths(self.build)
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
    """Runs the mutation's test executables in order until one fails; returns (killed, by-which-tests)."""
    failed = []
    deadline = time.monotonic() + timeout
    for exe, gfilter in m["tests"]:
        cmd = [find_exe(build, exe), f"--gtest_filter={gfilter}", "--gtest_brief=1"]
        try:
            r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               timeout=max(1.0, deadline - time.monotonic()), cwd=os.path.join(build, "tests"))
        except subprocess.TimeoutExpired:
            failed.append(f"{exe} (timeout)")
            break
        names = re.findall(r"^\[  FAILED  \] (\S+?)(?:,|\s|$)", r.stdout, re.M)
        names = sorted(set(n for n in names if "." in n))
        if r.returncode != 0 and not names:
            names = [f"{exe} (exit {r.returncode})"]
        failed += names
        if failed:
            break  # killed: the executables after this one need not run
    return bool(failed), failed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--only", default="", help="regex on mutation ids")
    ap.add_argument("--skip-exe", default="", help="regex: leave these test executables out (e.g. to measure "
                    "which mutations the suite without some tests kills)")
    ap.add_argument("--list", action="store_true", help="list the mutations and exit")
    ap.add_argument("--markdown", help="also write the table as Markdown to this file")
    ap.add_argument("--timeout", type=float, default=600, help="seconds per mutation for the build")
    ap.add_argument("--test-timeout", type=float, default=120,
                    help="seconds per mutation for its tests (unmutated they take < 30 s; a mutant that "
                    "hangs, e.g. a root finder that never brackets, counts as killed)")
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
        bad = [problem for m in chosen for problem in [check_applies(m)] if problem]
        for problem in bad:
            print(f"mutate: {problem}", file=sys.stderr)
        return 2 if bad else 0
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
        killed, by = run_tests(build, {"tests": [pair]}, args.test_timeout)
        if killed:
            baseline_fail.append(f"{pair[0]} --gtest_filter={pair[1]}: {', '.join(by)}")
    if baseline_fail:
        sys.exit("mutate: tests fail without any mutation:\n  " + "\n  ".join(baseline_fail))

    rows = []
    interrupted = False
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
                        killed, by = run_tests(build, m, args.test_timeout)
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
        interrupted = True
    finally:
        # Bring the build back to the unmutated sources.
        ninja(build, targets, args.timeout * 4)

    print_table(rows, args.markdown)
    if interrupted:
        return 130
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
