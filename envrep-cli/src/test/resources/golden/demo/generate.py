"""Regenerates the golden files of `envrep demo` from the seed lab's own code.

Usage (from this folder; needs numpy and scipy, and the seed lab folder):
    python generate.py /path/to/shared/seed/lab

What it runs, exactly:
  polygons-euclidean   Chapter1_Lesson3.main() with SciPy (distance_transform_edt), in a scratch folder
  polygons-manhattan   Chapter1_Lesson3.main() with _HAS_SCIPY = False (the script's brushfire fallback)
  rectangles-manhattan the seed grid of Chapter1_Lesson3.java/.cpp (160 x 200, three rectangles in cell indices),
                       run through the Python lab's signed_distance_field / inflate_obstacles_via_sdf with the
                       brushfire fallback; the occupancy and inflated CSVs are also checked byte for byte against
                       the seed Java program's own output (javac Chapter1_Lesson3.java && java Chapter1_Lesson3)
  rectangles-euclidean the same grid with SciPy, as the seed MATLAB version computes it with bwdist
Each folder gets occupancy_grid.csv.gz, inflated_occupancy_grid.csv.gz, signed_distance_field.csv.gz
(gzip of exactly the bytes np.savetxt wrote) and summary.txt (what the script printed).
"""
import contextlib
import gzip
import importlib.util
import io
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import scipy

HERE = os.path.dirname(os.path.abspath(__file__))
FILES = ["occupancy_grid.csv", "inflated_occupancy_grid.csv", "signed_distance_field.csv"]


def load_lab(lab_dir):
    spec = importlib.util.spec_from_file_location("Chapter1_Lesson3", os.path.join(lab_dir, "Chapter1_Lesson3.py"))
    lab = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(lab)
    return lab


def store(name, scratch, printed):
    out = os.path.join(HERE, name)
    os.makedirs(out, exist_ok=True)
    for f in FILES:
        with open(os.path.join(scratch, f), "rb") as src:
            data = src.read()
        # mtime=0 keeps the .gz bytes reproducible
        with gzip.GzipFile(os.path.join(out, f + ".gz"), "wb", mtime=0) as dst:
            dst.write(data)
    with open(os.path.join(out, "summary.txt"), "w") as s:
        s.write(printed)


def run_main(lab, name, use_scipy):
    scratch = tempfile.mkdtemp()
    cwd = os.getcwd()
    lab._HAS_SCIPY = use_scipy
    buf = io.StringIO()
    try:
        os.chdir(scratch)
        with contextlib.redirect_stdout(buf):
            lab.main()
    finally:
        os.chdir(cwd)
    store(name, scratch, buf.getvalue())
    shutil.rmtree(scratch)


def rectangles():
    # Chapter1_Lesson3.java main(): H=160, W=200, fillRect(r0, c0, r1, c1) inclusive
    occ = np.zeros((160, 200), dtype=np.uint8)
    for r0, c0, r1, c1 in [(30, 40, 55, 100), (90, 120, 130, 180), (110, 20, 140, 45)]:
        occ[r0:r1 + 1, c0:c1 + 1] = 1
    return occ


def run_rectangles(lab, name, use_scipy):
    lab._HAS_SCIPY = use_scipy
    occ = rectangles()
    sdf = lab.signed_distance_field(occ, 0.05)
    infl = lab.inflate_obstacles_via_sdf(sdf, 0.30)
    scratch = tempfile.mkdtemp()
    np.savetxt(os.path.join(scratch, FILES[0]), occ, fmt="%d", delimiter=",")
    np.savetxt(os.path.join(scratch, FILES[1]), infl, fmt="%d", delimiter=",")
    np.savetxt(os.path.join(scratch, FILES[2]), sdf, fmt="%.6f", delimiter=",")
    printed = "Grid size (H,W): %s\nFree ratio (original): %r\nFree ratio (inflated): %r\n" % (
        occ.shape, float(np.mean(occ == 0)), float(np.mean(infl == 0)))
    store(name, scratch, printed)
    return scratch


def check_against_seed_java(lab_dir, scratch):
    java_dir = tempfile.mkdtemp()
    shutil.copy(os.path.join(lab_dir, "Chapter1_Lesson3.java"), java_dir)
    subprocess.run(["javac", "Chapter1_Lesson3.java"], cwd=java_dir, check=True)
    subprocess.run(["java", "Chapter1_Lesson3"], cwd=java_dir, check=True, stdout=subprocess.DEVNULL)
    for ours, theirs in [(FILES[0], "occupancy_grid_java.csv"), (FILES[1], "inflated_occupancy_grid_java.csv")]:
        with open(os.path.join(scratch, ours), "rb") as a, open(os.path.join(java_dir, theirs), "rb") as b:
            if a.read() != b.read():
                sys.exit("seed Java output %s differs from the Python lab's fallback" % theirs)
    shutil.rmtree(java_dir)


def main():
    lab_dir = sys.argv[1]
    lab = load_lab(lab_dir)
    run_main(lab, "polygons-euclidean", True)
    run_main(lab, "polygons-manhattan", False)
    scratch = run_rectangles(lab, "rectangles-manhattan", False)
    check_against_seed_java(lab_dir, scratch)
    shutil.rmtree(scratch)
    shutil.rmtree(run_rectangles(lab, "rectangles-euclidean", True))
    with open(os.path.join(HERE, "VERSIONS.txt"), "w") as v:
        v.write("python %s\nnumpy %s\nscipy %s\n" % (sys.version.split()[0], np.__version__, scipy.__version__))
        v.write(subprocess.run(["javac", "-version"], capture_output=True, text=True).stdout
                + subprocess.run(["javac", "-version"], capture_output=True, text=True).stderr)


if __name__ == "__main__":
    main()
