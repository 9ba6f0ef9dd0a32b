#!/usr/bin/env python3
"""Runs piglit's GL 1.0-1.5 tests (gl1x_tests.txt) twice, in window mode (-auto), each on a private
Xvfb: against our libGL.so.1 (LD_LIBRARY_PATH=<lib-dir>) and against Mesa posing as GL 1.5.
Writes <out>/piglit_gl1x.{md,csv} and one log per test and run under <out>/logs/.

Exits non-zero when a REQUIRED test, or a test Mesa passes, does not pass on ours, unless
known_failures.txt lists it (then it is reported, not failed). A listed test that now passes is
reported as stale.

    tests/piglit/run_piglit.py --lib-dir build/lib --out build/piglit            # full list
    tests/piglit/run_piglit.py --lib-dir build/lib --out build/piglit --subset   # what CTest runs
    tests/piglit/run_piglit.py --lib-dir build/lib --out build/piglit fog-modes clipflat
"""
import argparse
import csv
import json
import os
import queue
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
PIGLIT_BIN = Path("/usr/lib/x86_64-linux-gnu/piglit/bin")

# The lighting / fog / material / shade-model / display-list tests the library must pass.
REQUIRED = [
    "gl-1.0-spot-light", "infinite-spot-light", "two-sided-lighting",
    "two-sided-lighting-separate-specular", "gl-1.2-rescale-normal", "fog-modes", "clipflat",
    "gl-1.1-color-material-array", "gl-1.1-color-material-unused-normal-array",
    "dlist-color-material", "gl-1.0-dlist-materials", "gl-1.0-dlist-shademodel",
]

# Mesa as the reference, limited to what a GL 1.5 driver of 2003 would offer (Xvfb: llvmpipe).
# A test whose run peaks above this (either library) is named in the summary, so that a memory-heavy
# test is noticed and judged for resource_bound.txt before some machine's outcome differs.
HEAVY_MIB = 400

# Ours may take three times Mesa's timeout: a test that passes here in 6 s must not turn into a
# timeout on a slower or busier machine (a verdict may not depend on the machine). Mesa's own timeout
# only decides whether a test is gated, and resource_bound.txt holds the tests where that varies.
OURS_TIMEOUT_FACTOR = 3

MESA_ENV = {"MESA_GL_VERSION_OVERRIDE": "1.5", "MESA_EXTENSION_MAX_YEAR": "2003",
            "GALLIUM_DRIVER": "llvmpipe"}


class Test:
    def __init__(self, name, command):
        self.name = name                      # e.g. "spec@!opengl 1.1@fog-modes"
        self.short = name.split("@", 2)[2]    # unique within the 1.x groups
        self.command = command.split()        # no argument has a space (gen_gl1x_list.py)


def read_tests():
    tests = []
    for line in (HERE / "gl1x_tests.txt").read_text().splitlines():
        if line and not line.startswith("#"):
            name, _concurrent, command = line.split("\t")
            tests.append(Test(name, command))
    return tests


def read_known_failures(file_name="known_failures.txt"):
    """known_failures.txt: `short-name: reason`, one a line."""
    known = {}
    for line in (HERE / file_name).read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            name, _, reason = line.partition(":")
            known[name.strip()] = reason.strip()
    return known


def read_resource_bound():
    """resource_bound.txt: `short-name: what it costs`, the tests whose outcome depends on the machine's
    memory or speed (on Mesa or on ours): run and reported, never gating."""
    return read_known_failures("resource_bound.txt")


def ctest_subset(tests):
    """REQUIRED plus every second test of the rest (by list order: deterministic), multisample
    variants left out (they only skip on a GL 1.x library), to stay within a few minutes."""
    rest = [t for t in tests if t.short not in REQUIRED and "samples=" not in t.short]
    return [t for t in tests if t.short in REQUIRED] + rest[::2]


class Xvfb:
    """A private X server; -displayfd picks a free display number and tells us which."""

    def __init__(self):
        read_end, write_end = os.pipe()
        self.process = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write_end), "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
            pass_fds=[write_end], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_end)
        with os.fdopen(read_end) as pipe:
            number = pipe.readline().strip()
        if not number:
            raise RuntimeError("Xvfb did not start")
        self.display = ":" + number

    def stop(self):
        self.process.terminate()
        self.process.wait()


def environment(config, lib_dir, display):
    env = {k: v for k, v in os.environ.items()
           if k != "LD_LIBRARY_PATH" and not k.startswith(("MESA_", "LIBGL_", "GALLIUM_"))}
    env["DISPLAY"] = display
    if config == "ours":
        env["LD_LIBRARY_PATH"] = str(lib_dir)
    else:
        env.update(MESA_ENV)
    return env


def run_one(command, env, timeout, cwd):
    """Returns (result, log, seconds, peak_rss_mib). Judged as piglit does: the PIGLIT: lines of
    stdout, a signal is a crash, a non-zero exit turns pass into warn and anything else into fail.
    The peak resident memory comes from wait4's rusage of the test process itself."""
    if not Path(command[0]).exists():
        return "notrun", f"{command[0]} is not in this piglit package\n", 0.0, 0.0
    started = time.monotonic()
    process = subprocess.Popen(command, env=env, cwd=cwd, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, start_new_session=True, text=True,
                               errors="replace")
    streams = {}
    readers = [threading.Thread(target=lambda name, f: streams.__setitem__(name, f.read()),
                                args=(name, f)) for name, f in (("out", process.stdout),
                                                                ("err", process.stderr))]
    for reader in readers:
        reader.start()
    timed_out = threading.Event()

    def kill_on_timeout():
        timed_out.set()
        os.killpg(process.pid, signal.SIGKILL)  # its own session: only this test and its children

    timer = threading.Timer(timeout, kill_on_timeout)
    timer.start()
    _, status, usage = os.wait4(process.pid, 0)
    timer.cancel()
    process.returncode = os.waitstatus_to_exitcode(status)
    for reader in readers:
        reader.join()
    out, err = streams.get("out", ""), streams.get("err", "")
    seconds = time.monotonic() - started
    peak_mib = usage.ru_maxrss / 1024
    if timed_out.is_set():
        return "timeout", out + err + f"\n[timeout after {timeout} s]\n", seconds, peak_mib
    result = None
    for line in out.split("\n"):
        if line.startswith("PIGLIT:"):
            try:
                result = json.loads(line[8:]).get("result", result)
            except ValueError:
                pass
    if process.returncode < 0:
        result = "crash"
    elif process.returncode != 0:
        result = "warn" if result == "pass" else "fail"
    elif result is None:
        result = "fail"  # piglit says notrun: the test printed no verdict
    log = f"{out}\n--- stderr ---\n{err}\n[exit {process.returncode}, {seconds:.1f} s, {peak_mib:.0f} MiB]\n"
    return result, log, seconds, peak_mib


def which_libgl(config, lib_dir, display, cwd):
    """Which libGL.so.1 the dynamic loader really initialises (waffle dlopens it), and GL_VERSION."""
    env = environment(config, lib_dir, display)
    env["LD_DEBUG"] = "libs"
    _, output, _, _ = run_one([str(PIGLIT_BIN / "glinfo"), "-auto"], env, 20, cwd)
    path = re.search(r"calling init: (\S*libGL\.so\.1)\s*$", output, re.M)
    version = re.search(r"^GL_VERSION = (.*)$", output, re.M)
    renderer = re.search(r"^GL_RENDERER = (.*)$", output, re.M)
    return (path.group(1) if path else "?", version.group(1) if version else "?",
            renderer.group(1) if renderer else "?")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--lib-dir", required=True, type=Path)
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--subset", action="store_true", help="REQUIRED + every second test of the rest")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=10,
                        help="seconds a test may take on Mesa; ours gets OURS_TIMEOUT_FACTOR times it")
    parser.add_argument("names", nargs="*", help="short test names (default: the whole list)")
    args = parser.parse_args()
    lib_dir = args.lib_dir.resolve()

    tests = read_tests()
    known = read_known_failures()
    resource_bound = read_resource_bound()
    if args.names:
        tests = [t for t in tests if t.short in args.names]
    elif args.subset:
        tests = ctest_subset(tests)
    logs = args.out / "logs"
    for config in ("mesa", "ours"):
        (logs / config).mkdir(parents=True, exist_ok=True)
    scratch = tempfile.TemporaryDirectory(prefix="swgl-piglit-")  # tests run (and write) here

    # One X server per worker so that no two test windows ever overlap (piglit runs its
    # run_concurrent=False tests alone for that reason).
    servers = [Xvfb() for _ in range(args.jobs)]
    results, costs = {}, {}
    try:
        loaded = {c: which_libgl(c, lib_dir, servers[0].display, scratch.name) for c in ("mesa", "ours")}
        for config, (path, version, renderer) in loaded.items():
            print(f"{config}: {path} -- GL {version} -- {renderer}")
        if not loaded["ours"][0].startswith(str(lib_dir)) or loaded["mesa"][0].startswith(str(lib_dir)):
            print("FAIL: the runs do not load the libGL.so.1 they should")
            return 1

        work = queue.Queue()
        for test in tests:
            work.put(test)

        def worker(server):
            while True:
                try:
                    test = work.get_nowait()
                except queue.Empty:
                    return
                command = [str(PIGLIT_BIN / test.command[0])] + test.command[1:] + ["-auto"]
                for config in ("mesa", "ours"):
                    env = environment(config, lib_dir, server.display)
                    timeout = args.timeout * (OURS_TIMEOUT_FACTOR if config == "ours" else 1)
                    result, output, seconds, peak_mib = run_one(command, env, timeout, scratch.name)
                    results[test.name, config] = result
                    costs[test.name, config] = (seconds, peak_mib)
                    log = logs / config / (re.sub(r"[^\w.-]+", "_", test.short) + ".txt")
                    log.write_text(" ".join(command) + "\n" + output)

        threads = [threading.Thread(target=worker, args=(s,)) for s in servers]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
    finally:
        for server in servers:
            server.stop()

    # The verdict per test.
    rows, failing, known_seen, stale, heavy = [], [], [], [], []
    for test in tests:
        mesa, ours = results[test.name, "mesa"], results[test.name, "ours"]
        required = test.short in REQUIRED
        must_pass = required or (mesa == "pass" and test.short not in resource_bound)
        note = ""
        if test.short in resource_bound and not required:
            note = "resource-bound, not gated: " + resource_bound[test.short]
        elif ours != "pass" and must_pass:
            if test.short in known:
                note = "known: " + known[test.short]
                known_seen.append((test.short, ours, known[test.short]))
            else:
                note = "REQUIRED FAILS" if required else "REGRESSION (Mesa passes)"
                failing.append((test.short, mesa, ours))
        elif test.short in known and ours == "pass":
            note = "passes: remove from known_failures.txt"
            stale.append(test.short)
        (mesa_s, mesa_mib), (ours_s, ours_mib) = costs[test.name, "mesa"], costs[test.name, "ours"]
        if test.short not in resource_bound and max(mesa_mib, ours_mib) > HEAVY_MIB:
            heavy.append((test.short, mesa_mib, ours_mib))
        rows.append((test.name, "yes" if required else "", mesa, ours, note,
                     f"{mesa_s:.1f}", f"{mesa_mib:.0f}", f"{ours_s:.1f}", f"{ours_mib:.0f}"))

    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "piglit_gl1x.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["test", "required", "mesa", "ours", "note", "mesa_s", "mesa_mib", "ours_s",
                         "ours_mib"])
        writer.writerows(rows)
    with open(args.out / "piglit_gl1x.md", "w") as f:
        f.write(f"Mesa: {' -- '.join(loaded['mesa'])}\n\nours: {' -- '.join(loaded['ours'])}\n\n")
        f.write("| test | required | Mesa | ours | note | Mesa s | Mesa MiB | ours s | ours MiB |\n"
                "|---|---|---|---|---|---|---|---|---|\n")
        for row in rows:
            f.write("| " + " | ".join(row) + " |\n")

    mesa_counts = Counter(results[t.name, "mesa"] for t in tests)
    ours_counts = Counter(results[t.name, "ours"] for t in tests)
    print(f"\n{len(tests)} tests      {'Mesa 1.5':>9} {'ours':>6}")
    for result in sorted(set(mesa_counts) | set(ours_counts)):
        print(f"  {result:14} {mesa_counts[result]:7} {ours_counts[result]:6}")
    both = sum(1 for t in tests if results[t.name, "mesa"] == results[t.name, "ours"] == "pass")
    print(f"  pass on both   {both:7}")
    for name, ours, reason in known_seen:
        print(f"known failure: {name} ({ours}): {reason}")
    for name, mesa_mib, ours_mib in heavy:
        print(f"note: {name} peaked at {mesa_mib:.0f} MiB on Mesa, {ours_mib:.0f} MiB on ours: "
              "if its outcome can depend on the machine, list it in resource_bound.txt")
    for name in stale:
        print(f"now passes, remove from known_failures.txt: {name}")
    for name, mesa, ours in failing:
        print(f"FAIL: {name}: Mesa {mesa}, ours {ours}"
              f"{' (required)' if name in REQUIRED else ''}; log: {logs / 'ours'}")
    print(f"table: {args.out / 'piglit_gl1x.md'}")
    return 1 if failing else 0


if __name__ == "__main__":
    sys.exit(main())
