#!/usr/bin/python3
"""The mutation check behind scripts/mutate.sh (docs/reliability.md, "Mutation check").

Applies each mutation of scripts/mutations.txt ALONE to a scratch copy of the tree, builds it
and runs the whole test suite, and reports whether the suite caught the mutation and by which
test (the first failing one). Exit code 0 only if every mutation run was caught; 2 when the
check itself cannot be trusted (a mutation's text not found exactly once, a failing baseline).

The scratch copy: the working tree's tracked and untracked-but-not-ignored files, configured
once with the ci preset (warnings are errors) into a build folder inside the scratch folder,
benchmarks off; every test target stays. Per mutation:
  1. the file is replaced by its pristine text with the one replacement;
  2. incremental build (a failure is reported as "does not build": fix the mutation);
  3. tests: the GoogleTest binary (unit + regression) in two shards side by side, each
     stopping at its first failure, then, if they pass, every other ctest test (CLI, C
     interface, Python, install) with `ctest --stop-on-failure -j2`. Together that is the
     whole ctest suite, checked against `ctest -N` once after the baseline;
  4. revert: the pristine file is copied back with its original time stamp, the object files
     the mutated build rewrote get the baseline's bytes back (kept once after the baseline
     build) under the time stamps ninja recorded, and the linked outputs are deleted: the next
     build recompiles nothing of the mutation and only relinks. A final unmutated build and suite run at the end checks that the
     reverts left nothing behind (it must compile nothing and pass).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TABLE = REPO / "scripts" / "mutations.txt"
GTEST_BINARY = "tests/suspsim_tests"  # in the build folder
GTEST_SHARDS = 2
TEST_TIMEOUT_S = 900  # a hung mutation (endless loop) counts as caught by the timeout


class CheckError(Exception):
    """The check cannot be trusted: stop, exit 2."""


@dataclass
class Mutation:
    id: str
    file: str
    what: str
    original: str
    replacement: str
    line: int  # of the block in mutations.txt


@dataclass
class Result:
    mutation: Mutation
    outcome: str = ""  # caught / not caught / does not build
    caught_by: str = ""
    build_s: float = 0.0
    test_s: float = 0.0
    total_s: float = 0.0
    notes: list[str] = field(default_factory=list)


# ---- the table ---------------------------------------------------------------------------


def decode(text: str) -> str:
    """\\n -> newline, \\\\ -> backslash; any other backslash stays as it is."""
    out = []
    i = 0
    while i < len(text):
        if text[i] == "\\" and i + 1 < len(text) and text[i + 1] in "n\\":
            out.append("\n" if text[i + 1] == "n" else "\\")
            i += 2
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def parse_table(path: Path) -> list[Mutation]:
    mutations: list[Mutation] = []
    current: dict[str, str] | None = None
    start = 0

    def close() -> None:
        if current is None:
            return
        missing = [k for k in ("file", "what", "from", "to") if k not in current]
        if missing:
            raise CheckError(f"{path.name}:{start}: [{current['id']}]: missing {', '.join(missing)}")
        if not current["from"]:
            raise CheckError(f"{path.name}:{start}: [{current['id']}]: empty from")
        mutations.append(Mutation(current["id"], current["file"], current["what"],
                                  decode(current["from"]), decode(current["to"]), start))

    for number, raw in enumerate(path.read_text().splitlines(), start=1):
        line = raw.rstrip("\n")
        if not line.strip() or line.startswith("#"):
            continue
        m = re.fullmatch(r"\[([A-Za-z0-9_.-]+)\]\s*", line)
        if m:
            close()
            current, start = {"id": m.group(1)}, number
            continue
        m = re.fullmatch(r"(file|what|from|to):(?: (.*))?", line)
        if not m or current is None:
            raise CheckError(f"{path.name}:{number}: cannot parse: {line!r}")
        if m.group(1) in current:
            raise CheckError(f"{path.name}:{number}: [{current['id']}]: {m.group(1)} twice")
        current[m.group(1)] = m.group(2) or ""
    close()
    ids = [m.id for m in mutations]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise CheckError(f"{path.name}: duplicate ids: {', '.join(duplicates)}")
    return mutations


def check_applies(mutations: list[Mutation], root: Path) -> list[str]:
    """Every mutation's original text must occur exactly once in its file."""
    problems = []
    for m in mutations:
        path = root / m.file
        if not path.is_file():
            problems.append(f"[{m.id}] (mutations.txt:{m.line}): {m.file}: no such file")
            continue
        count = path.read_text().count(m.original)
        if count != 1:
            problems.append(f"[{m.id}] (mutations.txt:{m.line}): the original text occurs "
                            f"{count} times in {m.file}, expected exactly once: {m.original!r}")
        elif m.original == m.replacement:
            problems.append(f"[{m.id}]: from and to are the same text")
    return problems


# ---- running things ------------------------------------------------------------------------


def log(message: str) -> None:
    print(f"[mutate {time.strftime('%H:%M:%S')}] {message}", flush=True)


def run(cmd: list[str], log_path: Path, cwd: Path, timeout: float | None = None) -> int:
    with open(log_path, "a") as out:
        out.write(f"$ {' '.join(cmd)}\n")
        out.flush()
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True)
        try:
            return proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            kill_group(proc)
            out.write(f"\n*** timed out after {timeout} s\n")
            return -999


def kill_group(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


class Scratch:
    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.tree = folder / "tree"
        self.build = folder / "build"
        self.pristine = folder / "pristine"  # the mutated files as they were, time stamps kept
        self.objects = folder / "objects"    # the baseline's object files
        self.logs = folder / "logs"
        self.other_tests: list[str] = []     # ctest names that are not GoogleTest cases
        self.linked: list[Path] = []         # outputs of link steps
        self.compiled: list[Path] = []       # outputs of compile steps
        self.exclude = ""                    # --exclude-ctest

    # -- setup --
    def copy_tree(self, mutations: list[Mutation]) -> None:
        """Copies the working tree's files (on --reuse: those that differ from the copy)."""
        listing = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=REPO,
                                 check=True, capture_output=True).stdout.decode()
        count = 0
        wanted = {rel for rel in filter(None, listing.split("\0"))
                  if not rel.startswith("build/") and (REPO / rel).is_file()}  # not if deleted
        if self.tree.is_dir():  # --reuse: files gone from the working tree go here too
            for path in [p for p in self.tree.rglob("*") if p.is_file() or p.is_symlink()]:
                if path.relative_to(self.tree).as_posix() not in wanted:
                    path.unlink()
                    count += 1
        for rel in sorted(wanted):
            src = REPO / rel
            dst = self.tree / rel
            if dst.is_file() and dst.read_bytes() == src.read_bytes():
                continue
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(src, dst)  # a new time stamp: a kept build sees the change
            shutil.copymode(src, dst)
            count += 1
        log(f"copied or removed {count} files in {self.tree}")
        for m in mutations:
            dst = self.pristine / m.file
            if not dst.exists() or dst.read_bytes() != (self.tree / m.file).read_bytes():
                dst.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(self.tree / m.file, dst)

    def configure(self) -> None:
        # Benchmarks test nothing: off. gold rather than ld.bfd when it is there (every mutation
        # relinks the test binaries, the CLI and the Python module, whose link is pybind11's
        # LTO, which gold runs through GCC's plugin and lld cannot): the linker does not change
        # what the code does.
        flags = [f"-DCMAKE_{kind}_LINKER_FLAGS=-fuse-ld=gold"
                 for kind in ("EXE", "SHARED", "MODULE")] if shutil.which("ld.gold") else []
        code = run(["cmake", "--preset", "ci", "-B", str(self.build),
                    "-DSUSPSIM_BUILD_BENCHMARKS=OFF", *flags], self.logs / "configure.log",
                   self.tree)
        if code != 0:
            raise CheckError(f"configure failed, see {self.logs / 'configure.log'}")

    def build_tree(self, log_path: Path) -> bool:
        return run(["cmake", "--build", str(self.build), "-j2"], log_path, self.tree) == 0

    def object_files(self) -> list[Path]:
        """The outputs of the project's compile steps (not, say, the objects the install test
        builds in its work folder)."""
        if not self.compiled:
            targets = subprocess.run(["ninja", "-C", str(self.build), "-t", "targets", "all"],
                                     check=True, capture_output=True, text=True).stdout
            self.compiled = [self.build / line.rsplit(": ", 1)[0]
                             for line in targets.splitlines()
                             if "COMPILER" in line.rsplit(": ", 1)[-1]]
            if not self.compiled:
                raise CheckError("ninja -t targets: no compile step found")
        return [p for p in self.compiled if p.is_file()]

    def keep_objects(self) -> None:
        for obj in self.object_files():
            dst = self.objects / obj.relative_to(self.build)
            if dst.exists() and dst.stat().st_mtime == obj.stat().st_mtime:
                continue
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(obj, dst)

    def list_tests(self) -> None:
        """Splits the ctest suite into the GoogleTest cases and the rest, and checks that the
        GoogleTest binary lists as many cases as ctest discovered (so that running it alone
        covers them all)."""
        shown = subprocess.run(["ctest", "--show-only=json-v1"], cwd=self.build, check=True,
                               capture_output=True, text=True).stdout
        tests = json.loads(shown)["tests"]
        gtest = [t for t in tests if t.get("command") and
                 Path(t["command"][0]).name == Path(GTEST_BINARY).name]
        self.other_tests = [t["name"] for t in tests if t not in gtest]
        if self.exclude:
            left_out = [n for n in self.other_tests if re.search(self.exclude, n)]
            self.other_tests = [n for n in self.other_tests if n not in left_out]
            log(f"NOT RUN (--exclude-ctest): {', '.join(left_out) or 'no test matched'}")
        listing = subprocess.run([str(self.build / GTEST_BINARY), "--gtest_list_tests"],
                                 cwd=self.build / "tests", check=True, capture_output=True,
                                 text=True).stdout
        cases = [ln for ln in listing.splitlines() if ln.startswith("  ")]
        if len(cases) != len(gtest):
            raise CheckError(f"ctest has {len(gtest)} GoogleTest cases, the binary lists "
                             f"{len(cases)}: running the binary would not be the same suite")
        log(f"suite: {len(tests)} ctest tests = {len(gtest)} GoogleTest cases (run in "
            f"{GTEST_SHARDS} shards) + {len(self.other_tests)} others")

    # -- one run of the suite: "" when it passed, else the first failing test --
    def run_suite(self, log_path: Path) -> str:
        failed = self.run_gtest(log_path)
        if failed:
            return failed
        return self.run_other_tests(log_path)

    def run_gtest(self, log_path: Path) -> str:
        binary = str(self.build / GTEST_BINARY)
        shard_logs = [log_path.with_suffix(f".gtest{i}.log") for i in range(GTEST_SHARDS)]
        procs = []
        for i, shard_log in enumerate(shard_logs):
            env = dict(os.environ, GTEST_TOTAL_SHARDS=str(GTEST_SHARDS), GTEST_SHARD_INDEX=str(i))
            out = open(shard_log, "w")
            procs.append((subprocess.Popen([binary, "--gtest_fail_fast", "--gtest_brief=1"],
                                           cwd=self.build / "tests", env=env, stdout=out,
                                           stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                           start_new_session=True), out))
        start = time.monotonic()
        failed_shard = None
        timed_out = False
        while any(p.poll() is None for p, _ in procs):
            for i, (p, _) in enumerate(procs):
                if p.poll() is not None and p.returncode != 0 and failed_shard is None:
                    failed_shard = i
            if failed_shard is not None:
                break
            if time.monotonic() - start > TEST_TIMEOUT_S:
                timed_out = True
                break
            time.sleep(0.2)
        for i, (p, out) in enumerate(procs):
            if p.poll() is None:
                kill_group(p)
            out.close()
            if failed_shard is None and p.returncode != 0 and not timed_out:
                failed_shard = i
        with open(log_path, "a") as combined:
            for shard_log in shard_logs:
                combined.write(shard_log.read_text())
        if timed_out and failed_shard is None:
            return f"timeout ({TEST_TIMEOUT_S} s) in {Path(GTEST_BINARY).name}"
        if failed_shard is None:
            return ""
        text = shard_logs[failed_shard].read_text()
        m = re.search(r"^\[  FAILED  \] (\S+)", text, re.MULTILINE)
        if m:
            return m.group(1)
        code = procs[failed_shard][0].returncode
        running = re.findall(r"^\[ RUN      \] (\S+)", text, re.MULTILINE)
        what = f"signal {-code}" if code < 0 else f"exit {code}"
        # --gtest_brief prints no RUN lines; name the crash by the binary then
        return f"{running[-1] if running else Path(GTEST_BINARY).name} ({what})"

    def run_other_tests(self, log_path: Path) -> str:
        names = "|".join(re.escape(n) for n in self.other_tests)
        cmd = ["ctest", "--stop-on-failure", "-j2", "-R", f"^({names})$", "--timeout",
               str(TEST_TIMEOUT_S)]
        before = log_path.stat().st_size if log_path.exists() else 0
        code = run(cmd, log_path, self.build)
        with open(log_path) as f:
            f.seek(before)
            text = f.read()
        m = re.search(r"Test +#\d+: (\S+) \.*\s*(\*\*\*\w+|\w+.*Failed|Exception|Not Run)",
                      text)
        if m:
            return m.group(1)
        if code != 0:
            return "ctest (exit {code}, no failing test named)".format(code=code)
        ran = re.search(r"tests passed, \d+ tests failed out of (\d+)", text)
        if not ran or int(ran.group(1)) != len(self.other_tests):
            raise CheckError(f"ctest did not run the {len(self.other_tests)} tests: {log_path}")
        return ""

    # -- one mutation --
    def apply(self, m: Mutation) -> None:
        text = (self.pristine / m.file).read_text()
        assert text.count(m.original) == 1
        (self.folder / "mutation-in-progress").write_text(m.file)
        (self.tree / m.file).write_text(text.replace(m.original, m.replacement))

    def recover(self) -> None:
        """--reuse after a run that stopped inside a mutation: the file is copied again by
        copy_tree; its objects may be the mutated ones, so the file gets a new time stamp."""
        marker = self.folder / "mutation-in-progress"
        if marker.exists():
            path = self.tree / marker.read_text()
            if path.exists():
                os.utime(path)
            marker.unlink()

    def find_linked(self) -> None:
        """The outputs of link steps (library, executables, the module): ninja's targets."""
        targets = subprocess.run(["ninja", "-C", str(self.build), "-t", "targets", "all"],
                                 check=True, capture_output=True, text=True).stdout
        self.linked = [self.build / line.rsplit(": ", 1)[0] for line in targets.splitlines()
                       if "LINKER" in line.rsplit(": ", 1)[-1]]
        if not any(p.name == Path(GTEST_BINARY).name for p in self.linked):
            raise CheckError("ninja -t targets: no link step of the test binary found")

    def revert(self, m: Mutation, since: float) -> int:
        """The file back with its original time stamp; the object files the mutated build
        wrote get the baseline's bytes under the time stamp ninja recorded for them (so that
        ninja sees them up to date), and what was linked from them is deleted (relinked by
        the next build)."""
        shutil.copy2(self.pristine / m.file, self.tree / m.file)
        restored = 0
        for obj in self.object_files():
            st = obj.stat()
            if st.st_mtime >= since:
                kept = self.objects / obj.relative_to(self.build)
                if not kept.exists():
                    raise CheckError(f"{obj}: rebuilt by [{m.id}] but not in the baseline")
                shutil.copyfile(kept, obj)
                os.utime(obj, ns=(st.st_atime_ns, st.st_mtime_ns))
                restored += 1
        for output in self.linked:
            if output.exists() and output.stat().st_mtime >= since:
                output.unlink()
        (self.folder / "mutation-in-progress").unlink()
        return restored


def compiled_count(log_path: Path) -> int:
    return len(re.findall(r"Building (?:CXX|C) object", log_path.read_text()))


def excerpt(log_path: Path, pattern: str, lines: int = 6) -> str:
    text = log_path.read_text().splitlines()
    for i, line in enumerate(text):
        if re.search(pattern, line):
            return "\n".join(text[i:i + lines])
    return "\n".join(text[-lines:])


# ---- the report ------------------------------------------------------------------------------


def table(results: list[Result]) -> str:
    rows = ["| id | file | mutation | result | time |", "|---|---|---|---|---:|"]
    for r in results:
        m = r.mutation
        if r.outcome == "caught":
            result = f"caught by `{r.caught_by}`"
        else:
            result = f"**{r.outcome.upper()}**"
        rows.append(f"| `{m.id}` | {m.file} | {m.what} | {result} | {r.total_s:.0f} s |")
    return "\n".join(rows)


def main() -> int:
    parser = argparse.ArgumentParser(
        prog="scripts/mutate.sh",
        description="Mutation check: applies each mutation of scripts/mutations.txt alone to a "
                    "scratch copy of the tree, builds, runs the whole suite and reports the test "
                    "that caught it. Exit 0 only if every mutation was caught.")
    parser.add_argument("--only", help="comma-separated mutation ids to run")
    parser.add_argument("--list", action="store_true", help="print the mutations and exit")
    parser.add_argument("--keep", action="store_true", help="keep the scratch folder")
    parser.add_argument("--reuse", metavar="DIR",
                        help="use the scratch folder a --keep run left, built already: the files "
                             "that changed since are copied again (implies --keep)")
    parser.add_argument("--report", metavar="FILE", help="also write the table to FILE")
    parser.add_argument("--exclude-ctest", metavar="REGEX", default="",
                        help="leave out the non-GoogleTest ctest tests matching REGEX (a test "
                             "that fails unmutated for a reason of its own); named in the output")
    args = parser.parse_args()

    mutations = parse_table(TABLE)
    problems = check_applies(mutations, REPO)
    if args.list:
        for m in mutations:
            print(f"{m.id:36} {m.file:40} {m.what}")
        print(f"{len(mutations)} mutations")
    if problems:
        for p in problems:
            print(f"mutate: MUTATION DOES NOT APPLY: {p}", file=sys.stderr)
        return 2
    if args.list:
        return 0
    selected = mutations
    if args.only:
        wanted = [w for w in args.only.split(",") if w]
        unknown = [w for w in wanted if w not in {m.id for m in mutations}]
        if unknown:
            print(f"mutate: unknown mutation id(s): {', '.join(unknown)}; see --list",
                  file=sys.stderr)
            return 2
        selected = [m for m in mutations if m.id in wanted]

    start = time.monotonic()
    if args.reuse:
        scratch = Scratch(Path(args.reuse).resolve())
        if not (scratch.objects.is_dir() and (scratch.build / "CMakeCache.txt").is_file()):
            print(f"mutate: {args.reuse}: not a scratch folder kept by --keep", file=sys.stderr)
            return 2
        keep = True
    else:
        scratch = Scratch(Path(tempfile.mkdtemp(prefix="suspsim-mutate.")))
        keep = args.keep
    scratch.exclude = args.exclude_ctest
    scratch.logs.mkdir(parents=True, exist_ok=True)
    log(f"scratch folder {scratch.folder}; {len(selected)} of {len(mutations)} mutations")

    results: list[Result] = []
    try:
        scratch.copy_tree(mutations)
        scratch.recover()
        t = time.monotonic()
        scratch.configure()
        log(f"configured in {time.monotonic() - t:.0f} s")
        t = time.monotonic()
        if not scratch.build_tree(scratch.logs / "baseline.build.log"):
            keep = True
            raise CheckError(f"the unmutated tree does not build: {scratch.logs}/baseline.build.log")
        log(f"baseline built in {time.monotonic() - t:.0f} s")
        scratch.keep_objects()
        scratch.find_linked()
        scratch.list_tests()
        t = time.monotonic()
        failed = scratch.run_suite(scratch.logs / "baseline.test.log")
        if failed:
            keep = True
            raise CheckError(f"the unmutated suite fails ({failed}): every mutation would look "
                             f"caught; see {scratch.logs}/baseline.test.log")
        baseline_s = time.monotonic() - t
        log(f"baseline suite passed in {baseline_s:.0f} s")

        for n, m in enumerate(selected, start=1):
            r = Result(m)
            log(f"({n}/{len(selected)}) [{m.id}] {m.file}: {m.what}")
            t0 = time.monotonic()
            since = time.time() - 1.0  # object files written after this are the mutation's
            build_log = scratch.logs / f"{m.id}.build.log"
            test_log = scratch.logs / f"{m.id}.test.log"
            for old_log in scratch.logs.glob(f"{m.id}.*"):  # of an earlier --reuse run
                old_log.unlink()
            scratch.apply(m)
            try:
                built = scratch.build_tree(build_log)
                r.build_s = time.monotonic() - t0
                if not built:
                    r.outcome = "does not build"
                    r.notes.append(excerpt(build_log, r"error|FAILED"))
                else:
                    t1 = time.monotonic()
                    failed = scratch.run_suite(test_log)
                    r.test_s = time.monotonic() - t1
                    r.outcome, r.caught_by = ("caught", failed) if failed else ("not caught", "")
            finally:
                restored = scratch.revert(m, since)
            r.total_s = time.monotonic() - t0
            results.append(r)
            log(f"    {r.outcome}{' by ' + r.caught_by if r.caught_by else ''} "
                f"(build {r.build_s:.0f} s, {compiled_count(build_log)} compiled, tests "
                f"{r.test_s:.0f} s; {restored} object files restored)")
            for note in r.notes:
                print("    " + note.replace("\n", "\n    "), flush=True)

        # The reverts must leave the baseline behind: nothing to compile, and the suite passes.
        t = time.monotonic()
        final_log = scratch.logs / "final.build.log"
        if not scratch.build_tree(final_log):
            raise CheckError(f"the reverted tree does not build: {final_log}")
        stale = compiled_count(final_log)
        if stale:
            raise CheckError(f"the reverted tree recompiled {stale} files: a revert was not exact")
        for m in selected:
            if (scratch.tree / m.file).read_bytes() != (scratch.pristine / m.file).read_bytes():
                raise CheckError(f"{m.file} differs from its pristine copy after the reverts")
        failed = scratch.run_suite(scratch.logs / "final.test.log")
        if failed:
            raise CheckError(f"the reverted tree fails {failed}: a revert was not exact")
        log(f"reverted tree: nothing recompiled, suite passed ({time.monotonic() - t:.0f} s)")
    except CheckError as e:
        print(f"mutate: {e}", file=sys.stderr)
        if results:
            print(table(results))
        return 2
    except KeyboardInterrupt:
        keep = True
        print(f"mutate: interrupted; scratch folder kept: {scratch.folder}", file=sys.stderr)
        return 130
    finally:
        if keep:
            log(f"scratch folder kept: {scratch.folder}")
        else:
            shutil.rmtree(scratch.folder, ignore_errors=True)

    report = table(results)
    caught = sum(r.outcome == "caught" for r in results)
    total = time.monotonic() - start
    summary = (f"{caught} of {len(results)} mutations caught; total {total / 60:.1f} min "
               f"(baseline suite {baseline_s:.0f} s)")
    if args.exclude_ctest:
        summary += f"; ctest tests matching {args.exclude_ctest!r} NOT RUN"
    print()
    print(report)
    print()
    print(summary)
    if args.report:
        Path(args.report).write_text(report + "\n\n" + summary + "\n")
    return 0 if caught == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
