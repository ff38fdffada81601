#!/usr/bin/env python3
"""Times scipy and OpenCV on the same .npy maps that envrep's JMH DistanceBenchmark reads, and reports ratios.

  peers.py time OUTDIR MAP.npy...       -> OUTDIR/peers.json (median of 5 runs after 1 warm-up)
  peers.py report OUTDIR --command CMD  -> joins OUTDIR/jmh-*.json with peers.json, prints and writes report.md

Maps: 2-D uint8, 1 = occupied, 0 = free, 0.05 m cells (written by io.envrep.bench.BenchMaps).
"""
import os

# Only this process: OpenBLAS reads these when numpy loads it, so drop them before the import.
for _var in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"):
    os.environ.pop(_var, None)

import glob
import json
import platform
import subprocess
import sys
import time

import cv2
import numpy as np
import scipy
from scipy import ndimage

RES = 0.05   # metres per cell, as BenchMaps.RESOLUTION
RUNS = 5     # timed runs per peer; the median is reported
# The disc of DistanceBenchmark.inflateDisc: r = 0.30 m = 6 cells, open rule (dx*dx + dy*dy < 36): 13x13.
_y, _x = np.mgrid[-6:7, -6:7]
DISC = ((_x * _x + _y * _y) < 36).astype(np.uint8)


def median_ms(fn, threads=None):
    """Median wall time in ms of RUNS calls after one warm-up call; threads sets OpenCV's pool first."""
    if threads is not None:
        cv2.setNumThreads(threads)
    fn()
    times = []
    for _ in range(RUNS):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) * 1e3)
    return float(np.median(times)), times


def scipy_sdf(grid):
    """The seed's SDF: edt(free) * res outside, -edt(occ) * res on occupied cells (two transforms)."""
    occ = grid != 0
    sdf = ndimage.distance_transform_edt(~occ) * RES
    sdf[occ] = -(ndimage.distance_transform_edt(occ) * RES)[occ]
    return sdf


def check(warnings, name, ok, detail):
    """Records a failed correctness check as a warning line (printed now and in the report)."""
    if not ok:
        line = f"WARNING {name}: {detail}"
        print(line, flush=True)
        warnings.append(line)


def time_map(path):
    grid = np.ascontiguousarray(np.load(path))
    assert grid.ndim == 2 and grid.dtype == np.uint8, f"{path}: want 2-D uint8, got {grid.shape} {grid.dtype}"
    grid_u8 = (grid != 0).astype(np.uint8)  # occupied = 1: what cv2.dilate grows
    free_u8 = (grid == 0).astype(np.uint8)  # free = non-zero: cv2.distanceTransform measures to the zeros
    name = os.path.basename(path)
    warnings = []

    # Cheap correctness checks, one call of each peer, before any timing.
    ref = ndimage.distance_transform_edt(grid == 0)
    cv_l2 = cv2.distanceTransform(free_u8, cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
    err = float(np.max(np.abs(cv_l2 - ref)))
    check(warnings, name, err <= 1e-3, f"cv2 DIST_L2 precise differs from scipy edt by up to {err:.4g} cells")
    dil = cv2.dilate(grid_u8, DISC)
    want = (ref < 6).astype(np.uint8)  # sdf < r, r = 6 cells; occupied cells have edt 0
    bad = int(np.count_nonzero(dil != want))
    check(warnings, name, bad == 0, f"cv2.dilate disagrees with (scipy edt < 6 cells) on {bad} cells")
    cv_l1 = cv2.distanceTransform(free_u8, cv2.DIST_L1, 3)
    ref_l1 = ndimage.distance_transform_cdt(grid == 0, metric="taxicab")
    err = float(np.max(np.abs(cv_l1 - ref_l1)))
    check(warnings, name, err == 0, f"cv2 DIST_L1 differs from scipy taxicab cdt by up to {err:.4g} cells")
    del ref, cv_l2, dil, want, cv_l1, ref_l1

    rows = []

    def add(peer, op, threads, fn, cv_threads=None):
        ms, runs = median_ms(fn, cv_threads)
        rows.append({"map": name, "peer": peer, "peer_of": op, "threads": threads, "ms": ms, "runs_ms": runs})
        print(f"  {name:16} {peer:34} t={threads}  {ms:10.3f} ms", flush=True)

    # scipy is single-threaded C: the peer of envrep threads=1 (cv2 pool set to 1 so nothing else runs).
    add("scipy distance_transform_edt", "edt", 1, lambda: ndimage.distance_transform_edt(grid == 0), 1)
    add("scipy sdf (2x edt)", "sdf", 1, lambda: scipy_sdf(grid), 1)
    for t in (1, 2):
        add("cv2 distanceTransform L2 precise", "edt", t,
            lambda: cv2.distanceTransform(free_u8, cv2.DIST_L2, cv2.DIST_MASK_PRECISE), t)
        add("cv2 dilate 13x13 disc", "inflateDisc", t, lambda: cv2.dilate(grid_u8, DISC), t)
        add("cv2 distanceTransform L1", "brushfireL1", t, lambda: cv2.distanceTransform(free_u8, cv2.DIST_L1, 3), t)
    return rows, warnings


def cmd_time(outdir, maps):
    print(f"peers: median of {RUNS} runs after 1 warm-up, ms", flush=True)
    rows, warnings = [], []
    for path in maps:
        r, w = time_map(path)
        rows += r
        warnings += w
    with open(os.path.join(outdir, "peers.json"), "w") as f:
        json.dump({"rows": rows, "warnings": warnings}, f, indent=1)


def first_line(cmd):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
        return ((p.stdout or "") + (p.stderr or "")).strip().splitlines()[0]
    except (OSError, IndexError, subprocess.SubprocessError):
        return "?"


def machine():
    model = "?"
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        model = next((l.split(":", 1)[1].strip() for l in out.splitlines() if l.startswith("Model name")), "?")
    except OSError:
        pass
    return [f"CPU: {model}", f"nproc: {len(os.sched_getaffinity(0))}", f"java: {first_line(['java', '-version'])}",
            f"python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
            f"opencv {cv2.__version__}"]


def cmd_report(outdir, command):
    with open(os.path.join(outdir, "peers.json")) as f:
        peers = json.load(f)
    jmh = {}  # (map, method, threads) -> (score, error)
    for path in sorted(glob.glob(os.path.join(outdir, "jmh-*.json"))):
        with open(path) as f:
            for b in json.load(f):
                key = (os.path.basename(b["params"]["map"]), b["benchmark"].rsplit(".", 1)[1],
                       int(b["params"]["threads"]))
                jmh[key] = (b["primaryMetric"]["score"], b["primaryMetric"]["scoreError"])

    lines = ["# envrep vs scipy / OpenCV", "", f"Command: `{command}`", ""]
    lines += [f"- {m}" for m in machine()]
    lines += ["", "Same .npy maps on both sides. envrep: JMH average time (± 99.9% error when JMH gives one); peers: median of "
              f"{RUNS} runs after 1 warm-up. Ratio = envrep / peer: below 1 means envrep is faster. "
              "inflateDisc and brushfireL1 are sequential in envrep whatever `threads` says.", ""]
    lines += ["| map | envrep method | envrep threads | envrep ms | peer | peer threads | peer ms | ratio |",
              "|---|---|---:|---:|---|---:|---:|---:|"]
    missing = []
    for p in peers["rows"]:
        # scipy (1 thread) and OpenCV 1 thread pair with envrep threads=1; OpenCV 2 threads with threads=2.
        key = (p["map"], p["peer_of"], p["threads"])
        if key not in jmh:
            missing.append(key)
            continue
        score, err = jmh[key]
        err = f" ± {err:.3f}" if isinstance(err, (int, float)) and err == err else ""  # JMH: "NaN" if < 3 iterations
        lines.append(f"| {p['map']} | {p['peer_of']} | {p['threads']} | {score:.3f}{err} | {p['peer']} | "
                     f"{p['threads']} | {p['ms']:.3f} | {score / p['ms']:.2f} |")
    lines.append("")
    lines += [f"- no JMH score for {k}" for k in missing]
    lines += [f"- {w}" for w in peers["warnings"]] or ["- peer correctness checks: all passed"]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(outdir, "report.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "time":
        cmd_time(sys.argv[2], sys.argv[3:])
    elif len(sys.argv) == 5 and sys.argv[1] == "report" and sys.argv[3] == "--command":
        cmd_report(sys.argv[2], sys.argv[4])
    else:
        sys.exit(__doc__)
