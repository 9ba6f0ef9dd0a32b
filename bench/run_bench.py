#!/usr/bin/env python3
"""Runs every benchmark scene through swgl and through Mesa's OSMesa (llvmpipe with 1 and 2 threads,
softpipe on the smaller sizes), interleaved per scene, and writes a Markdown table, a CSV and PNG plots of
run time against error (matplotlib). See bench/README.md."""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

# The plots need Debian's python3-matplotlib, which is installed for Debian's own python3: a python3
# found first on PATH (pyenv, a virtualenv) that lacks it hands the run over to /usr/bin/python3.
DEBIAN_PYTHON = "/usr/bin/python3"
try:
    import matplotlib  # noqa: F401
except ImportError:
    if os.path.exists(DEBIAN_PYTHON) and os.path.realpath(sys.executable) != os.path.realpath(DEBIAN_PYTHON):
        os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON] + sys.argv)
    raise

sys.path.insert(0, str(Path(__file__).resolve().parent))
import plots  # noqa: E402

REFERENCE = "llvmpipe-2"
# Our double-precision reference: swgl with SWGL_ACCURACY=reference (vertex stage and per-pixel lighting in
# double, src/geometry/pipeline.h). Every image is also compared with its image of the same scene.
PRECISE = "swgl-reference"
MALLOC_TUNABLE = "glibc.malloc.mmap_threshold=268435456"

# (scene, parameter, slope group, softpipe runs it). Softpipe only on the smallest size of each scene so
# the whole run stays within minutes.
FULL_CASES = [
    ("lit_spheres", 10_000, "triangles", True), ("lit_spheres", 50_000, "triangles", True),
    ("lit_spheres", 200_000, "triangles", False), ("lit_spheres", 1_000_000, "triangles", False),
    ("fill", 1024, "pixels", True), ("fill", 2048, "pixels", False),
    ("lights", 1, "lights", True), ("lights", 2, "lights", False), ("lights", 4, "lights", False),
    ("lights", 8, "lights", True),
    ("fog", 200_000, None, False), ("phong", 200_000, None, False), ("textured", 200_000, None, False),
    ("outlined", 50_000, None, True),
    ("gears", 0, None, True), ("tiny", 200_000, None, False), ("immediate", 100_000, None, True),
    ("elements", 100_000, "elements", True), ("elements", 1_000_000, "elements", False),
]
QUICK_CASES = [
    ("lit_spheres", 10_000, "triangles", True), ("lit_spheres", 50_000, "triangles", False),
    ("lit_spheres", 200_000, "triangles", False),
    ("fill", 1024, "pixels", True), ("fill", 2048, "pixels", False),
    ("lights", 1, "lights", False), ("lights", 4, "lights", False), ("lights", 8, "lights", True),
    ("fog", 50_000, None, False), ("phong", 50_000, None, False), ("textured", 50_000, None, False),
    ("outlined", 50_000, None, False),
    ("gears", 0, None, True),
    ("tiny", 50_000, None, False), ("immediate", 20_000, None, True),
    ("elements", 100_000, "elements", False), ("elements", 400_000, "elements", False),
]
# lit_spheres at 200k with one feature switched off (bench/scenes/scenes_lit.cpp): what each one costs.
FEATURES = ["none", "specular", "spot", "attenuation", "lights 2 and 3", "lighting", "depth test",
            "smooth shading", "back faces (culled)"]
FEATURE_CASES = [("feature_off", index, None, False) for index in range(len(FEATURES))]
FULL_CASES += FEATURE_CASES
QUICK_CASES += FEATURE_CASES
SLOPE_UNITS = {"triangles": ("ms per 100k triangles", 1e-5), "pixels": ("ms per megapixel", 1e-6),
               "lights": ("ms per light", 1.0), "elements": ("ms per 100k triangles (elements)", 1e-5)}


def implementations(args):
    """name -> (environment changes, text GL_RENDERER must contain, extra swgl_bench arguments). None in the
    changes removes a name. swgl's accuracy modes: swgl-fast-pow is SWGL_ACCURACY=fast (whole powers by
    repeated squaring); swgl-fastest adds GL_FASTEST on the perspective, fog and Phong hints (screen-linear
    varyings, fog per vertex, Phong lit per vertex); swgl-reference is SWGL_ACCURACY=reference, the
    double-precision reference the error columns also compare with."""
    mesa = {"LD_LIBRARY_PATH": None, "GLIBC_TUNABLES": None}
    swgl = {"LD_LIBRARY_PATH": str(args.swgl_lib), "GLIBC_TUNABLES": None, "SWGL_ACCURACY": None}
    fast = {**swgl, "SWGL_ACCURACY": "fast"}
    impls = {"swgl": (swgl, "swgl", []), "swgl-fast-pow": (fast, "swgl", []),
             "swgl-fastest": (fast, "swgl", ["--hints", "fastest"]),
             PRECISE: ({**swgl, "SWGL_ACCURACY": "reference"}, "swgl", [])}
    for threads in (1, 2):
        impls[f"llvmpipe-{threads}"] = (
            {**mesa, "GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": str(threads)}, "llvmpipe", [])
        if args.malloc_tunable:
            impls[f"llvmpipe-{threads}-mmap"] = (
                {**mesa, "GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": str(threads),
                 "GLIBC_TUNABLES": MALLOC_TUNABLE}, "llvmpipe", [])
    if not args.no_softpipe:
        impls["softpipe"] = ({**mesa, "GALLIUM_DRIVER": "softpipe"}, "softpipe", [])
    return impls


def environment(changes):
    env = dict(os.environ)
    for name, value in changes.items():
        if value is None:
            env.pop(name, None)
        else:
            env[name] = value
    return env


class MeasuredPopen(subprocess.Popen):
    """A Popen that reaps its child with wait4, keeping that child's own peak RSS (RUSAGE_CHILDREN would
    give the largest of all children so far). _try_wait is where CPython's Popen reaps on POSIX."""
    peak_rss_mib = 0.0

    def _try_wait(self, wait_flags):
        try:
            pid, status, usage = os.wait4(self.pid, wait_flags)
        except ChildProcessError:
            return self.pid, 0
        if pid == self.pid:
            self.peak_rss_mib = usage.ru_maxrss / 1024.0  # Linux: kilobytes
        return pid, status


def run_once(args, changes, renderer, extra_args, scene, param, frames, image):
    command = [str(args.bench), "--scene", scene, "--param", str(param), "--frames", str(frames),
               "--max-seconds", str(args.max_seconds), "--out", str(image)] + extra_args
    child = MeasuredPopen(command, env=environment(changes), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True)
    try:
        out, err = child.communicate(timeout=args.timeout)
    except subprocess.TimeoutExpired:
        child.kill()
        child.communicate()
        return {"error": f"timed out after {args.timeout} s"}
    if child.returncode != 0:
        return {"error": f"exit {child.returncode}: {err.strip()[-300:]}"}
    result = json.loads(out.strip().splitlines()[-1])
    if renderer not in result["renderer"]:
        return {"error": f"renderer is '{result['renderer']}', expected '{renderer}' (wrong library loaded?)"}
    result["peak_rss_mib"] = child.peak_rss_mib
    return result


def compare(args, reference, candidate):
    done = subprocess.run([str(args.bench), "--compare", str(reference), str(candidate)], capture_output=True,
                          text=True)
    return json.loads(done.stdout) if done.returncode == 0 else None


def measure_case(args, impls, case_index, case):
    scene, param, _, softpipe_ok = case
    names = [name for name in impls if softpipe_ok or name != "softpipe"]
    # Interleaving: each case starts with a different implementation, so a burst of load from other work
    # on the machine does not always land on the same one.
    shift = case_index % len(names)
    order = names[shift:] + names[:shift]
    runs = {name: [] for name in names}
    for _ in range(args.repeat):
        for name in order:
            changes, renderer, extra_args = impls[name]
            image = args.out / "images" / name / f"{scene}_{param}.pam"
            image.parent.mkdir(parents=True, exist_ok=True)
            frames = args.frames if name != "softpipe" else max(3, args.frames // 3)
            started = time.monotonic()
            result = run_once(args, changes, renderer, extra_args, scene, param, frames, image)
            print(f"  {scene:12} {param:>8} {name:16} "
                  + (f"{result['median_ms']:9.2f} ms/frame" if "error" not in result else result["error"])
                  + f"  ({time.monotonic() - started:.1f} s)", flush=True)
            runs[name].append(result)
    return merge_runs(args, scene, param, runs)


def merge_runs(args, scene, param, runs):
    rows = []
    for name, results in runs.items():
        good = [r for r in results if "error" not in r]
        row = {"scene": scene, "param": param, "impl": name}
        if not good:
            row["error"] = results[-1]["error"]
            rows.append(row)
            continue
        last = good[-1]
        row.update(width=last["width"], height=last["height"], triangles=last["triangles"], lights=last["lights"],
                   median_ms=statistics.median(r["median_ms"] for r in good), frames=last["frames"],
                   peak_rss_mib=max(r["peak_rss_mib"] for r in good), note=last["note"])
        rows.append(row)
    def image_of(impl):
        return args.out / "images" / impl / f"{scene}_{param}.pam"
    reference_ms = next((r.get("median_ms") for r in rows if r["impl"] == REFERENCE), None)
    has_precise = any(r["impl"] == PRECISE and "median_ms" in r for r in rows)
    for row in rows:
        if "median_ms" not in row:
            continue
        if reference_ms:
            row["ratio"] = row["median_ms"] / reference_ms
        difference = compare(args, image_of(REFERENCE), image_of(row["impl"]))
        if difference:
            row.update(difference)
        precise_difference = compare(args, image_of(PRECISE), image_of(row["impl"])) if has_precise else None
        if precise_difference:
            row.update({f"precise_{key}": value for key, value in precise_difference.items()})
    return rows


def fit_slope(points):
    """Least-squares slope of (x, y) points; None with fewer than two distinct x."""
    if len({x for x, _ in points}) < 2:
        return None
    mean_x = statistics.fmean(x for x, _ in points)
    mean_y = statistics.fmean(y for _, y in points)
    num = sum((x - mean_x) * (y - mean_y) for x, y in points)
    return num / sum((x - mean_x) ** 2 for x, _ in points)


def slopes(rows, cases, impl_names):
    groups = {case[0]: case[2] for case in cases if case[2]}
    table = {}
    for impl in impl_names:
        for scene, group in groups.items():
            unit, scale = SLOPE_UNITS[group]
            points = []
            for row in rows:
                if row["impl"] != impl or row["scene"] != scene or "median_ms" not in row:
                    continue
                x = {"triangles": row["triangles"], "elements": row["triangles"], "lights": row["lights"],
                     "pixels": row["width"] * row["height"]}[group] * scale
                points.append((x, row["median_ms"]))
            table[(impl, unit)] = fit_slope(points)
    return table


def format_psnr(row, key="psnr_db"):
    if key not in row:
        return ""
    return "same" if row[key] >= 999 else f"{row[key]:.1f}"


def format_error(row, prefix=""):
    """'max difference / PSNR' against one image, e.g. '1 / 88.6'."""
    if f"{prefix}max_diff" not in row:
        return "–"
    return f"{row[f'{prefix}max_diff']} / {format_psnr(row, f'{prefix}psnr_db')}"


def write_outputs(args, rows, cases, impl_names, header):
    out = args.out
    fields = ["scene", "param", "impl", "width", "height", "triangles", "lights", "frames", "median_ms", "ratio",
              "max_diff", "psnr_db", "share_over_1", "share_over_8", "precise_max_diff", "precise_psnr_db",
              "precise_share_over_1", "precise_share_over_8", "peak_rss_mib", "note", "error"]
    with open(out / "results.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)

    slope_table = slopes(rows, cases, impl_names)
    lines = [f"# swgl benchmark: {header}", "",
             f"Median ms per frame; ratio = time / {REFERENCE} (below 1 is faster); error against {REFERENCE}'s "
             "image of the same scene (max channel difference, PSNR over RGB, % pixels off by >1 LSB).", ""]
    lines += ["## Summary (ms per frame, ratio to llvmpipe-2)", "",
              "Last column: how many times faster swgl is than softpipe (the issue's 10x floor), where it ran.", "",
              "| scene | param | size | triangles | " + " | ".join(impl_names) + " | softpipe / swgl |",
              "|---|---:|---:|---:|" + "---:|" * (len(impl_names) + 1)]
    keys = list(dict.fromkeys((row["scene"], row["param"]) for row in rows))
    for scene, param in keys:
        case_rows = {row["impl"]: row for row in rows if (row["scene"], row["param"]) == (scene, param)}
        first = next((r for r in case_rows.values() if "width" in r), {})
        cells = []
        for impl in impl_names:
            row = case_rows.get(impl)
            if not row:
                cells.append("–")
            elif "median_ms" not in row:
                cells.append("failed")
            else:
                cells.append(f"{row['median_ms']:.1f} ({row.get('ratio', float('nan')):.2f}×)")
        ours, soft = case_rows.get("swgl", {}), case_rows.get("softpipe", {})
        speedup = (f"{soft['median_ms'] / ours['median_ms']:.1f}×"
                   if "median_ms" in ours and "median_ms" in soft else "–")
        lines.append(f"| {scene} | {param} | {first.get('width', '?')}² | {first.get('triangles', '?')} | "
                     + " | ".join(cells) + f" | {speedup} |")
    lines += ["", f"## Error per scene: max channel difference / PSNR dB, against {REFERENCE} and against {PRECISE}",
              "", f"{PRECISE} is swgl with its vertex stage and per-pixel lighting in double (SWGL_ACCURACY=reference).",
              f"Each cell: against {REFERENCE} · against {PRECISE}.",
              "", "| scene | param | " + " | ".join(impl_names) + " |", "|---|---:|" + "---:|" * len(impl_names)]
    for scene, param in keys:
        case_rows = {row["impl"]: row for row in rows if (row["scene"], row["param"]) == (scene, param)}
        cells = [f"{format_error(case_rows.get(impl, {}))} · {format_error(case_rows.get(impl, {}), 'precise_')}"
                 for impl in impl_names]
        lines.append(f"| {scene} | {param} | " + " | ".join(cells) + " |")
    lines += ["", "## Every run", "",
              f"| scene | param | impl | ms/frame | × {REFERENCE} | max diff | PSNR dB | >1 LSB % | vs {PRECISE}: max diff "
              "| PSNR dB | peak RSS MiB | note |",
              "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for row in rows:
        if "median_ms" not in row:
            lines.append(f"| {row['scene']} | {row['param']} | {row['impl']} | failed: {row.get('error', '')} |"
                         " | | | | | | | |")
            continue
        share = f"{100 * row['share_over_1']:.3f}" if "share_over_1" in row else ""
        lines.append(f"| {row['scene']} | {row['param']} | {row['impl']} | {row['median_ms']:.2f} | "
                     f"{row.get('ratio', float('nan')):.2f} | {row.get('max_diff', '')} | {format_psnr(row)} | "
                     f"{share} | {row.get('precise_max_diff', '')} | {format_psnr(row, 'precise_psnr_db')} | "
                     f"{row['peak_rss_mib']:.0f} | {row.get('note', '')} |")
    units = list(dict.fromkeys(unit for _, unit in slope_table))
    lines += ["", "## Cost slopes (least-squares fit of ms per frame)", "",
              "| impl | " + " | ".join(units) + " |", "|---|" + "---:|" * len(units)]
    for impl in impl_names:
        values = [slope_table.get((impl, unit)) for unit in units]
        lines.append(f"| {impl} | " + " | ".join("" if v is None else f"{v:.2f}" for v in values) + " |")
    lines += ["", "Triangles slope: lit_spheres at 1024² (3 lights); megapixel slope: fill (20 lit layers, so "
              "per layer divide by 20); light slope: lights scene (~186k triangles, coloured point lights).",
              "phong: swgl draws GL_PHONG_WIN (per-pixel lighting); Mesa has no such mode and draws GL_SMOOTH, "
              "so that row's error is the difference between the two shadings, not a bug.",
              "softpipe runs only the cases marked for it (the smaller sizes).",
              "feature_off: lit_spheres 200k with one feature switched off; param = "
              + ", ".join(f"{index} {name}" for index, name in enumerate(FEATURES)) + ".", ""]
    (out / "results.md").write_text("\n".join(lines))

    for name, against, key in (("runtime_vs_error.png", REFERENCE, "psnr_db"),
                               ("runtime_vs_reference_error.png", PRECISE, "precise_psnr_db")):
        series = {}
        for row in rows:
            if "ratio" in row and key in row and row["impl"] != against:
                label = f"{row['scene']} {row['param']}".strip()
                series.setdefault(row["impl"], []).append((row["ratio"], row[key], label))
        plots.scatter(out / name, series, against)


def main():
    here = Path(__file__).resolve().parent
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--build", type=Path, default=here.parent / "build",
                        help="build folder holding bench/scenes/swgl_bench and lib/ (default: build)")
    parser.add_argument("--swgl-lib", type=Path, help="folder with our libOSMesa.so.8 (default: BUILD/lib)")
    parser.add_argument("--out", type=Path, help="results folder (default: BUILD/bench_results)")
    parser.add_argument("--quick", action="store_true", help="smaller size set (a few minutes on 2 cores)")
    parser.add_argument("--only", action="append", help="run only these scenes (repeatable)")
    parser.add_argument("--frames", type=int, default=10, help="timed frames per run (softpipe: a third)")
    parser.add_argument("--max-seconds", type=float, default=5.0, help="stop a run's frames after this long")
    parser.add_argument("--repeat", type=int, default=1, help="interleaved runs per implementation and case")
    parser.add_argument("--timeout", type=float, default=300.0, help="seconds before a run is killed")
    parser.add_argument("--no-softpipe", action="store_true")
    parser.add_argument("--malloc-tunable", action="store_true",
                        help=f"also time llvmpipe with GLIBC_TUNABLES={MALLOC_TUNABLE}")
    args = parser.parse_args()
    args.build = args.build.resolve()
    args.bench = args.build / "bench" / "scenes" / "swgl_bench"
    args.swgl_lib = (args.swgl_lib or args.build / "lib").resolve()
    args.out = (args.out or args.build / "bench_results").resolve()
    if not args.bench.exists():
        sys.exit(f"{args.bench} is missing: cmake --build {args.build} --target swgl_bench")
    if not (args.swgl_lib / "libOSMesa.so.8").exists():
        sys.exit(f"{args.swgl_lib}/libOSMesa.so.8 is missing: build swgl_libOSMesa or pass --swgl-lib")

    cases = [c for c in (QUICK_CASES if args.quick else FULL_CASES) if not args.only or c[0] in args.only]
    impls = implementations(args)
    args.out.mkdir(parents=True, exist_ok=True)
    load = os.getloadavg()[0]
    print(f"{len(cases)} cases x {len(impls)} implementations; swgl from {args.swgl_lib}; "
          f"load average {load:.1f} on {os.cpu_count()} CPUs", flush=True)
    started = time.monotonic()
    rows = []
    for index, case in enumerate(cases):
        print(f"[{index + 1}/{len(cases)}] {case[0]} {case[1]}", flush=True)
        rows += measure_case(args, impls, index, case)
    header = (f"{'quick' if args.quick else 'full'} set, {args.frames} frames, load average {load:.1f} at "
              f"start on {os.cpu_count()} CPUs, {time.monotonic() - started:.0f} s")
    write_outputs(args, rows, cases, list(impls), header)
    print(f"\nwrote {args.out}/results.md, results.csv, runtime_vs_error.png, runtime_vs_reference_error.png\n")
    print((args.out / "results.md").read_text())


if __name__ == "__main__":
    main()
