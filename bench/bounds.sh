#!/bin/sh
# Benchmark: the costs behind src/accel/bound.c's choice of bounding
# volume, nanoseconds per exact intersection test of typical objects
# (spheres, ellipsoids, boxes and rotated ones, cylinders, cones, tori,
# a superellipsoid, a triangle) against one bounding-sphere test and one
# oriented-box test, for rays aimed at each object's box from 10 sizes
# away (the median of RUNS runs of N rays).  The "cost" column is what
# bound.c's constants should be near; "area/box" is the best volume's
# surface area over the box's.  Writes bench/results/bounds.txt.
#
#   bench/bounds.sh          N=200000 RUNS=5 (needs the tree built: make)
#
# Absolute times on a shared machine are noise; the ratios are the result.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
n=${N:-200000}
runs=${RUNS:-5}
out=$top/bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
[ -f "$top/libscry.a" ] || { echo "bounds.sh: build the tree first (make)" >&2; exit 2; }
${CC:-gcc} -std=c11 -O2 -include "$top/config.h" -I"$top/src" \
  -I"$top/grammar" -o "$tmp/bounds" "$top/bench/bounds.c" \
  "$top/libscry.a" "$top/libgrammar.a" "$top/libscry.a" -lpng -lm -lpthread
"$tmp/bounds" "$n" "$runs" 12345 | tee "$out/bounds.txt"
