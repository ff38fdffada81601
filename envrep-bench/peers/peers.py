#!/usr/bin/env python3
"""Times scipy and OpenCV on the same inputs that envrep's JMH benchmarks read, and reports ratios.

  peers.py time DIR MAP.npy...          -> DIR/peers.json (after 1 warm-up, the median of at least 5 runs and of
                                           as many as fill 1 s, up to 200)
  peers.py fillpoly OUTDIR              -> OUTDIR/peers-geometry.json: cv2.fillPoly on OUTDIR/geometry/polygons.wkt,
                                           timed (median of 101 runs after 1 warm-up) and compared cell by cell with
                                           OUTDIR/geometry/envrep-center.npy
  peers.py report OUTDIR --command CMD  -> joins each round's OUTDIR/round-K/jmh-*.json with its peers.json
                                           (the median of the rounds' ratios) and OUTDIR/geometry-jmh.json with
                                           peers-geometry.json (each part if present), prints and writes report.md

Maps: 2-D uint8, 1 = occupied, 0 = free, 0.05 m cells (written by io.envrep.bench.BenchMaps).
Polygons and envrep's CENTER raster: written by io.envrep.bench.GeometryInputs (the GeometryBenchmark input).
"""
import os

# Only this process: OpenBLAS reads these when numpy loads it, so drop them before the import.
for _var in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"):
    os.environ.pop(_var, None)

import glob
import json
import re
import platform
import subprocess
import sys
import time

import cv2
import numpy as np
import scipy
from scipy import ndimage

RES = 0.05   # metres per cell, as BenchMaps.RESOLUTION
RUNS = 5     # timed runs per peer at least; the median is reported
MIN_SECONDS = 1.0  # ... and as many more as fill this time (fast calls: a median of many, as JMH's 2 s iterations)
MAX_RUNS = 200
# The disc of DistanceBenchmark.inflateDisc: r = 0.30 m = 6 cells, open rule (dx*dx + dy*dy < 36): 13x13.
_y, _x = np.mgrid[-6:7, -6:7]
DISC = ((_x * _x + _y * _y) < 36).astype(np.uint8)


def median_ms(fn, threads=None):
    """Median wall time in ms, after one warm-up call, of at least RUNS calls and of as many more as fill
    MIN_SECONDS (at most MAX_RUNS); threads sets OpenCV's pool first."""
    if threads is not None:
        cv2.setNumThreads(threads)
    fn()
    times = []
    start = time.perf_counter()
    while len(times) < RUNS or (len(times) < MAX_RUNS and time.perf_counter() - start < MIN_SECONDS):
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


def cv2_sdf(grid_u8, free_u8):
    """The same SDF from OpenCV: two precise L2 transforms (cv2 measures to the zero cells)."""
    sdf = cv2.distanceTransform(free_u8, cv2.DIST_L2, cv2.DIST_MASK_PRECISE) * RES
    occ = grid_u8 != 0
    sdf[occ] = -(cv2.distanceTransform(grid_u8, cv2.DIST_L2, cv2.DIST_MASK_PRECISE) * RES)[occ]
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
    err = float(np.max(np.abs(cv2_sdf(grid_u8, free_u8) - scipy_sdf(grid)))) / RES
    check(warnings, name, err <= 1e-3, f"cv2 sdf (2x L2 precise) differs from scipy's by up to {err:.4g} cells")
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
        add("cv2 sdf (2x L2 precise)", "sdf", t, lambda: cv2_sdf(grid_u8, free_u8), t)
        add("cv2 dilate 13x13 disc", "inflateDisc", t, lambda: cv2.dilate(grid_u8, DISC), t)
        add("cv2 distanceTransform L1", "brushfireL1", t, lambda: cv2.distanceTransform(free_u8, cv2.DIST_L1, 3), t)
    return rows, warnings


def cmd_time(outdir, maps):
    print(f"peers: median of at least {RUNS} runs (and {MIN_SECONDS:g} s) after 1 warm-up, ms", flush=True)
    rows, warnings = [], []
    for path in maps:
        r, w = time_map(path)
        rows += r
        warnings += w
    with open(os.path.join(outdir, "peers.json"), "w") as f:
        json.dump({"rows": rows, "warnings": warnings}, f, indent=1)


# --- Rasterisation: envrep's scanline CENTER rule against cv2.fillPoly on the same polygons --------------------------

FILL_RUNS = 101  # fillPoly takes milliseconds: many runs for a stable median on a busy machine
FILL_SHIFT = 16  # fractional bits of the fixed-point vertices (OpenCV's maximum, XY_SHIFT)


def read_polygons(path):
    """The exterior rings of a WKT MULTIPOLYGON without holes (as GeometryInputs writes it), each an (n, 2) array."""
    with open(path) as f:
        text = f.read()
    assert text.startswith("MULTIPOLYGON") and "), (" not in text.replace(")), ((", ""), "want polygons without holes"
    rings = []
    for body in re.findall(r"\(\(([^()]*)\)\)", text):
        # Python's float() rounds correctly, so the shortest round-trip decimals give back Java's exact doubles
        rings.append(np.array([[float(v) for v in pair.split()] for pair in body.split(",")], dtype=np.float64))
    return rings


def to_pixels(rings):
    """World metres to OpenCV fixed point: pixel (col, row) has its centre at the integer point (col, row), cell
    (r, c) of envrep has its centre at ((c + 0.5) res, (r + 0.5) res), so X = x / res - 0.5; rows are not flipped
    (image row i = grid row i, row 0 at y = 0)."""
    scale = float(1 << FILL_SHIFT)
    return [np.round((ring / RES - 0.5) * scale).astype(np.int32) for ring in rings]


def fill_cv2(pts, shape):
    """One fillPoly call per polygon, so that overlaps are a union as in envrep (one call with every contour
    would fill by parity)."""
    img = np.zeros(shape, dtype=np.uint8)
    for p in pts:
        cv2.fillPoly(img, [p], 1, lineType=cv2.LINE_8, shift=FILL_SHIFT)
    return img


def boundary_distance_cells(rings, cells):
    """Distance in cells from each (row, col) cell centre to the nearest polygon edge (exact, brute force)."""
    a = np.concatenate([r[:-1] for r in rings]) / RES
    b = np.concatenate([r[1:] for r in rings]) / RES
    out = np.empty(len(cells))
    for k in range(0, len(cells), 256):
        c = cells[k:k + 256]
        p = np.stack([c[:, 1] + 0.5, c[:, 0] + 0.5], axis=1)[:, None, :]
        d = b - a
        t = np.clip(np.sum((p - a) * d, axis=2) / np.sum(d * d, axis=1), 0, 1)
        q = a + t[..., None] * d
        out[k:k + 256] = np.min(np.linalg.norm(p - q, axis=2), axis=1)
    return out


def cmd_fillpoly(outdir):
    geo = os.path.join(outdir, "geometry")
    rings = read_polygons(os.path.join(geo, "polygons.wkt"))
    envrep = np.load(os.path.join(geo, "envrep-center.npy"))
    assert envrep.ndim == 2 and envrep.dtype == np.uint8
    cv2.setNumThreads(1)
    pts = to_pixels(rings)
    cv = fill_cv2(pts, envrep.shape)
    ours = envrep == 1
    theirs = cv == 1
    only_cv = np.argwhere(theirs & ~ours)
    only_envrep = np.argwhere(ours & ~theirs)
    dist_cv = boundary_distance_cells(rings, only_cv) if len(only_cv) else np.zeros(0)
    dist_envrep = boundary_distance_cells(rings, only_envrep) if len(only_envrep) else np.zeros(0)
    agreement = {
        "cells": int(envrep.size), "envrep_occupied": int(ours.sum()), "cv2_occupied": int(theirs.sum()),
        "both": int((ours & theirs).sum()), "only_cv2": int(len(only_cv)), "only_envrep": int(len(only_envrep)),
        "only_cv2_max_boundary_distance_cells": float(dist_cv.max()) if len(dist_cv) else 0.0,
        "only_envrep_max_boundary_distance_cells": float(dist_envrep.max()) if len(dist_envrep) else 0.0,
    }
    print(f"fillPoly vs envrep CENTER: {agreement}", flush=True)
    ms, runs = median_ms_n(lambda: fill_cv2(pts, envrep.shape), FILL_RUNS)
    ms_conv, runs_conv = median_ms_n(lambda: fill_cv2(to_pixels(rings), envrep.shape), FILL_RUNS)
    print(f"  cv2.fillPoly (fixed-point vertices ready)  {ms:10.3f} ms", flush=True)
    print(f"  cv2.fillPoly + float->fixed conversion     {ms_conv:10.3f} ms", flush=True)
    with open(os.path.join(outdir, "peers-geometry.json"), "w") as f:
        json.dump({"polygons": len(rings), "vertices": int(sum(len(r) - 1 for r in rings)), "shape": envrep.shape,
                   "shift": FILL_SHIFT, "agreement": agreement,
                   "rows": [{"peer": "cv2.fillPoly", "ms": ms, "runs_ms": runs},
                            {"peer": "cv2.fillPoly + float->fixed conversion", "ms": ms_conv,
                             "runs_ms": runs_conv}]}, f, indent=1)


def median_ms_n(fn, runs):
    """Median wall time in ms of `runs` calls after one warm-up call."""
    fn()
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) * 1e3)
    return float(np.median(times)), times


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


def read_round(directory):
    """One round: {((map, method, threads), peer name): (envrep ms or None, peer ms)} and the peers' warnings.
    envrep's value is the median of JMH's measured iterations (each the mean of one iteration's calls), the
    peer's the median of its runs."""
    with open(os.path.join(directory, "peers.json")) as f:
        peers = json.load(f)
    jmh = {}
    for path in sorted(glob.glob(os.path.join(directory, "jmh-*.json"))):
        with open(path) as f:
            for b in json.load(f):
                key = (os.path.basename(b["params"]["map"]), b["benchmark"].rsplit(".", 1)[1],
                       int(b["params"]["threads"]))
                jmh[key] = float(np.median([v for fork in b["primaryMetric"]["rawData"] for v in fork]))
    pairs = {}
    for p in peers["rows"]:
        # scipy (1 thread) and OpenCV 1 thread pair with envrep threads=1; OpenCV 2 threads with threads=2.
        key = (p["map"], p["peer_of"], p["threads"])
        pairs[(key, p["peer"])] = (jmh.get(key), p["ms"])
    return pairs, peers["warnings"]


def round_dirs(outdir):
    """The finished rounds: directories round-K (K an integer) that hold a peers.json, in order of K."""
    found = []
    for d in glob.glob(os.path.join(outdir, "round-*")):
        m = re.fullmatch(r"round-(\d+)", os.path.basename(d))
        if m and os.path.isfile(os.path.join(d, "peers.json")):
            found.append((int(m.group(1)), d))
    return [d for _, d in sorted(found)]


def distance_lines(outdir):
    read = [read_round(d) for d in round_dirs(outdir)]
    lines = ["## Distance fields", "",
             f"Same .npy maps on both sides, {len(read)} round(s), each the peers and then JMH. Per round: envrep the "
             "median of JMH's measured iterations, a peer the median of its runs (at least "
             f"{RUNS} and {MIN_SECONDS:g} s after 1 warm-up), ratio = envrep / peer (below 1 envrep is faster). The "
             "table gives the medians over the rounds that have both sides, their number and the range of the "
             "ratios.", ""]
    lines += ["| map | envrep method | threads | envrep ms | peer | peer ms | ratio (median) | ratio range | rounds |",
              "|---|---|---:|---:|---|---:|---:|---|---:|"]
    keys = []
    for pairs, _ in read:
        keys += [k for k in pairs if k not in keys]
    missing = []
    for pair in keys:
        (name, method, threads), peer = pair
        values = [r[0][pair] for r in read if pair in r[0] and r[0][pair][0] is not None]
        if not values:
            missing.append(pair)
            continue
        ours = [v[0] for v in values]
        theirs = [v[1] for v in values]
        ratios = [o / t for o, t in zip(ours, theirs)]
        lines.append(f"| {name} | {method} | {threads} | {np.median(ours):.3f} | {peer} | {np.median(theirs):.3f} | "
                     f"{np.median(ratios):.3f} | {min(ratios):.3f}-{max(ratios):.3f} | {len(values)} |")
    lines.append("")
    lines += [f"- no JMH score in any round for {k}" for k in missing]
    warnings = sorted({w for r in read for w in r[1]})
    lines += [f"- {w}" for w in warnings] or ["- peer correctness checks: all passed"]
    return lines


def geometry_lines(outdir):
    with open(os.path.join(outdir, "peers-geometry.json")) as f:
        peers = json.load(f)
    with open(os.path.join(outdir, "geometry-jmh.json")) as f:
        (b,) = [b for b in json.load(f) if b["benchmark"].endswith(".rasterizeScanline")]
    metric = b["primaryMetric"]
    raw = [v for fork in metric["rawData"] for v in fork]
    median = float(np.median(raw))
    err = metric["scoreError"]
    err = f" ± {err:.3f}" if isinstance(err, (int, float)) and err == err else ""
    a = peers["agreement"]
    rows, cols = peers["shape"]
    lines = ["## Rasterisation", "",
             f"The same {peers['polygons']} polygons ({peers['vertices']} vertices, GeometryInputs) into the same "
             f"{rows} x {cols} grid of {RES} m cells. envrep: JMH `GeometryBenchmark.rasterizeScanline` (CENTER rule, "
             "from JTS geometry to an OccupancyGrid), mean ± 99.9% error and the median of all measured iterations; "
             f"peer: median of {FILL_RUNS} runs after 1 warm-up, one `cv2.fillPoly` call per polygon into a fresh "
             f"uint8 image, vertices in fixed point with shift={peers['shift']}, 1 OpenCV thread. "
             "Ratio = envrep median / peer: below 1 means envrep is faster.", "",
             "| envrep ms (mean) | envrep ms (median) | peer | peer ms | ratio |", "|---:|---:|---|---:|---:|"]
    for p in peers["rows"]:
        lines.append(f"| {metric['score']:.3f}{err} | {median:.3f} | {p['peer']} | {p['ms']:.3f} | "
                     f"{median / p['ms']:.2f} |")
    lines += ["", f"Agreement (the rules differ, so this is a count, not a check): envrep {a['envrep_occupied']} "
              f"occupied cells, fillPoly {a['cv2_occupied']}, both {a['both']}; {a['only_cv2']} cells only in "
              f"fillPoly (centres up to {a['only_cv2_max_boundary_distance_cells']:.3f} cells from the boundary), "
              f"{a['only_envrep']} only in envrep (up to {a['only_envrep_max_boundary_distance_cells']:.3f} cells)."]
    return lines


def cmd_report(outdir, command):
    lines = ["# envrep vs scipy / OpenCV", "", f"Command: `{command}`", ""]
    lines += [f"- {m}" for m in machine()]
    lines.append("")
    if round_dirs(outdir):
        lines += distance_lines(outdir) + [""]
    if os.path.exists(os.path.join(outdir, "peers-geometry.json")):
        lines += geometry_lines(outdir) + [""]
    text = "\n".join(lines)
    with open(os.path.join(outdir, "report.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "time":
        cmd_time(sys.argv[2], sys.argv[3:])
    elif len(sys.argv) == 3 and sys.argv[1] == "fillpoly":
        cmd_fillpoly(sys.argv[2])
    elif len(sys.argv) == 5 and sys.argv[1] == "report" and sys.argv[3] == "--command":
        cmd_report(sys.argv[2], sys.argv[4])
    else:
        sys.exit(__doc__)
