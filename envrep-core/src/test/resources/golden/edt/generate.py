"""Golden exact squared EDTs of the six test maps, from scipy.

Usage (from this folder; numpy + scipy): python generate.py ../../../../../../testdata/maps

Each map is loaded here independently of envrep (PGM P5 8-bit + the YAML's thresholds, nav2's trinary rule
p = (255 - v) / 255, occupied if p >= occupied_thresh, free if p <= free_thresh, else unknown; negate 0 in all six;
the image's top row becomes the last grid row). Obstacles are the occupied AND unknown cells (envrep's default).

Exact call: scipy.ndimage.distance_transform_edt(free, return_distances=False, return_indices=True), where
free = (grid == FREE); scipy measures every non-zero (free) cell to the nearest zero (obstacle) cell. The squared
distance is computed exactly from the feature transform: (i0 - i)^2 + (j0 - j)^2 as int32, and checked against
edt(free)**2. Written as NAME.npy.gz (int32, row 0 = bottom row).
"""
import gzip
import io
import os
import sys

import numpy as np
import scipy
from scipy.ndimage import distance_transform_edt

MAPS = ["warehouse/warehouse.yaml", "depot/depot.yaml", "tb3_sandbox/tb3_sandbox.yaml",
        "willow_full/willow-full-0.05.yaml", "lse_arena/lse_arena.yaml", "ten_by_ten/TenByTen.yaml"]


def read_yaml(path):
    meta = {}
    for line in open(path):
        line = line.split("#")[0].strip()
        if ":" in line:
            k, v = line.split(":", 1)
            meta[k.strip()] = v.strip()
    return meta


def read_pgm(path):
    data = open(path, "rb").read()
    tokens, pos = [], 2
    assert data[:2] == b"P5"
    while len(tokens) < 3:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            while data[pos:pos + 1] not in (b"\n", b"\r"):
                pos += 1
            continue
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        tokens.append(int(data[start:pos]))
    w, h, maxval = tokens
    assert maxval == 255
    return np.frombuffer(data[pos + 1:pos + 1 + w * h], dtype=np.uint8).reshape(h, w)


def main():
    root = sys.argv[1]
    here = os.path.dirname(os.path.abspath(__file__))
    for m in MAPS:
        yaml = os.path.join(root, m)
        meta = read_yaml(yaml)
        img = read_pgm(os.path.join(os.path.dirname(yaml), meta["image"]))
        p = (255.0 - img.astype(np.float64)) / 255.0
        occ, free_t = float(meta["occupied_thresh"]), float(meta["free_thresh"])
        free = (p <= free_t) & ~(p >= occ)
        free = free[::-1, :]  # image top row = map's max-y row
        idx = distance_transform_edt(free, return_distances=False, return_indices=True)
        ii, jj = np.indices(free.shape)
        sq = ((idx[0] - ii) ** 2 + (idx[1] - jj) ** 2).astype(np.int32)
        assert np.allclose(distance_transform_edt(free) ** 2, sq, atol=1e-6)
        buf = io.BytesIO()
        np.save(buf, sq)
        name = os.path.basename(m).replace(".yaml", ".npy.gz")
        with gzip.GzipFile(os.path.join(here, name), "wb", mtime=0) as f:
            f.write(buf.getvalue())
        print(m, free.shape, int(sq.max()))
    with open(os.path.join(here, "VERSIONS.txt"), "w") as v:
        v.write("python %s\nnumpy %s\nscipy %s\n" % (sys.version.split()[0], np.__version__, scipy.__version__))


if __name__ == "__main__":
    main()
