#!/usr/bin/env bash
# Side-by-side benchmark on the very same inputs: envrep's JMH DistanceBenchmark against scipy / OpenCV on office
# maps, and GeometryBenchmark.rasterizeScanline against cv2.fillPoly on the same polygons.
#   bash envrep-bench/peers/run.sh [--quick] [--rounds N] [--distance-only | --geometry-only] [SIZE...]
#   (sizes default to 1024 4096; --quick = 512, short JMH, one round unless --rounds says otherwise)
# The distance part (only it) runs N rounds (default 3), each the peers and then JMH on the same maps, and reports per
# method the median of the rounds' ratios and their range: on a shared machine both sides drift, so a ratio is
# taken within a round and the rounds are summarised by their median.
# Output: envrep-bench/peers/out/ (maps/, round-K/{peers.json,jmh-*.json}, geometry/, geometry-jmh.json,
# peers-geometry.json, report.md).
set -euo pipefail

COMMAND="$(printf '%q ' bash "$0" "$@")"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
JAR="$ROOT/envrep-bench/target/benchmarks.jar"
OUT="$HERE/out"

JMH_ITER=(-wi 3 -i 5)
ROUNDS=
SIZES=()
DISTANCE=1
GEOMETRY=1
USAGE="usage: $0 [--quick] [--rounds N] [--distance-only | --geometry-only] [SIZE...]"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) JMH_ITER=(-wi 1 -i 2 -r 1 -w 1); QUICK=1 ;;
    --rounds)
      if [ $# -lt 2 ] || ! [[ "$2" =~ ^[1-9][0-9]?$ ]]; then
        echo "error: --rounds needs a count from 1 to 99, got '${2:-}'" >&2; exit 2
      fi
      ROUNDS="$2"; shift ;;
    --distance-only) GEOMETRY=0 ;;
    --geometry-only) DISTANCE=0 ;;
    [0-9]*) SIZES+=("$1") ;;
    *) echo "$USAGE" >&2; exit 2 ;;
  esac
  shift
done
if [ "$DISTANCE" = 0 ] && [ "$GEOMETRY" = 0 ]; then
  echo "usage: --distance-only and --geometry-only exclude each other" >&2; exit 2
fi
if [ -z "$ROUNDS" ]; then
  if [ -n "${QUICK:-}" ]; then ROUNDS=1; else ROUNDS=3; fi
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

rm -rf "$OUT"/round-* "$OUT"/jmh-*.json "$OUT/peers.json"
rm -f "$OUT/geometry-jmh.json" "$OUT/peers-geometry.json" "$OUT/report.md"

if [ "$DISTANCE" = 1 ]; then
  # 2. The maps both sides read: office-SIZE.npy from envrep's own generator (seed 42, 0.05 m).
  mkdir -p "$OUT/maps"
  java -cp "$JAR" io.envrep.bench.BenchMaps "$OUT/maps" "${SIZES[@]}"
  MAPS=()
  for s in "${SIZES[@]}"; do MAPS+=("$OUT/maps/office-$s.npy"); done

  for round in $(seq 1 "$ROUNDS"); do
    DIR="$OUT/round-$round"
    mkdir -p "$DIR"
    echo "== round $round of $ROUNDS"
    # 3. Peers: scipy edt / sdf (1 thread), OpenCV L2 precise, its sdf (two of them), dilate, L1 at 1 and 2 threads.
    "$PY" "$HERE/peers.py" time "$DIR" "${MAPS[@]}"

    # 4. envrep: the four methods that have a peer, threads 1 and 2, one fork per map (size unused with map=).
    for m in "${MAPS[@]}"; do
      name="$(basename "$m" .npy)"
      echo "JMH on $name (log: $DIR/jmh-$name.log)"
      if ! java -jar "$JAR" 'DistanceBenchmark\.(edt|sdf|inflateDisc|brushfireL1)$' \
          -p map="$m" -p size=1024 -p threads=1,2 -f 1 "${JMH_ITER[@]}" \
          -rf json -rff "$DIR/jmh-$name.json" > "$DIR/jmh-$name.log" 2>&1; then
        tail -n 40 "$DIR/jmh-$name.log" >&2
        exit 1
      fi
    done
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
