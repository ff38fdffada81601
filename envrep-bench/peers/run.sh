#!/usr/bin/env bash
# Side-by-side benchmark on the very same inputs: envrep's JMH DistanceBenchmark against scipy / OpenCV on office
# maps, and GeometryBenchmark.rasterizeScanline against cv2.fillPoly on the same polygons.
#   bash envrep-bench/peers/run.sh [--quick] [--distance-only | --geometry-only] [SIZE...]
#   (sizes default to 1024 4096; --quick = 512, short JMH)
# Output: envrep-bench/peers/out/ (maps/, jmh-*.json, peers.json, geometry/, geometry-jmh.json,
# peers-geometry.json, report.md).
set -euo pipefail

COMMAND="$(printf '%q ' bash "$0" "$@")"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
JAR="$ROOT/envrep-bench/target/benchmarks.jar"
OUT="$HERE/out"

JMH_ITER=(-wi 3 -i 5)
SIZES=()
DISTANCE=1
GEOMETRY=1
for arg in "$@"; do
  case "$arg" in
    --quick) JMH_ITER=(-wi 1 -i 2 -r 1 -w 1); QUICK=1 ;;
    --distance-only) GEOMETRY=0 ;;
    --geometry-only) DISTANCE=0 ;;
    [0-9]*) SIZES+=("$arg") ;;
    *) echo "usage: $0 [--quick] [--distance-only | --geometry-only] [SIZE...]" >&2; exit 2 ;;
  esac
done
if [ "$DISTANCE" = 0 ] && [ "$GEOMETRY" = 0 ]; then
  echo "usage: --distance-only and --geometry-only exclude each other" >&2; exit 2
fi
if [ ${#SIZES[@]} -eq 0 ]; then
  if [ -n "${QUICK:-}" ]; then SIZES=(512); else SIZES=(1024 4096); fi
fi

if [ ! -f "$JAR" ]; then
  echo "error: $JAR is missing; build it first: (cd $ROOT && mvn -q -DskipTests package)" >&2
  exit 1
fi

# 1. Python peers: a virtualenv of our own with the pinned numpy / scipy / OpenCV.
if [ ! -x "$HERE/.venv/bin/python" ]; then
  python3 -m venv "$HERE/.venv"
fi
PY="$HERE/.venv/bin/python"
"$PY" -m pip install -q --disable-pip-version-check -r "$HERE/requirements.txt"

rm -f "$OUT"/jmh-*.json "$OUT/peers.json" "$OUT/geometry-jmh.json" "$OUT/peers-geometry.json" "$OUT/report.md"

if [ "$DISTANCE" = 1 ]; then
  # 2. The maps both sides read: office-SIZE.npy from envrep's own generator (seed 42, 0.05 m).
  mkdir -p "$OUT/maps"
  java -cp "$JAR" io.envrep.bench.BenchMaps "$OUT/maps" "${SIZES[@]}"
  MAPS=()
  for s in "${SIZES[@]}"; do MAPS+=("$OUT/maps/office-$s.npy"); done

  # 3. Peers: scipy edt / sdf (1 thread), OpenCV L2 precise, dilate, L1 at 1 and 2 threads.
  "$PY" "$HERE/peers.py" time "$OUT" "${MAPS[@]}"

  # 4. envrep: the four methods that have a peer, threads 1 and 2, one fork per map (size param unused with map=).
  for m in "${MAPS[@]}"; do
    name="$(basename "$m" .npy)"
    echo "JMH on $name (log: $OUT/jmh-$name.log)"
    if ! java -jar "$JAR" 'DistanceBenchmark\.(edt|sdf|inflateDisc|brushfireL1)$' \
        -p map="$m" -p size=1024 -p threads=1,2 -f 1 "${JMH_ITER[@]}" \
        -rf json -rff "$OUT/jmh-$name.json" > "$OUT/jmh-$name.log" 2>&1; then
      tail -n 40 "$OUT/jmh-$name.log" >&2
      exit 1
    fi
  done
fi

if [ "$GEOMETRY" = 1 ]; then
  # 4b. Rasterisation: GeometryInputs writes the benchmark's polygons (WKT) and envrep's CENTER raster (.npy);
  # the peer fills the same polygons with cv2.fillPoly, counts the cells where the rules differ and times it.
  java -cp "$JAR" io.envrep.bench.GeometryInputs "$OUT/geometry"
  "$PY" "$HERE/peers.py" fillpoly "$OUT"
  echo "JMH GeometryBenchmark.rasterizeScanline (log: $OUT/geometry-jmh.log)"
  if ! java -jar "$JAR" 'GeometryBenchmark\.rasterizeScanline$' -f 1 "${JMH_ITER[@]}" \
      -rf json -rff "$OUT/geometry-jmh.json" > "$OUT/geometry-jmh.log" 2>&1; then
    tail -n 40 "$OUT/geometry-jmh.log" >&2
    exit 1
  fi
fi

# 5. One markdown table of envrep / peer ratios, printed and written to out/report.md.
"$PY" "$HERE/peers.py" report "$OUT" --command "${COMMAND% }"
