#!/bin/sh
# Benchmark: primary-ray throughput of scry's mesh hierarchy against Intel
# Embree's single-ray rtcIntersect1, on bench/mesh2.sh's triangles (about
# TRIS, default 1,000,000) and its camera's rays (W x H, default
# 1920x1080), on 1 and THREADS (default 2) threads, the best of REPS
# (default 3) runs each; both build their hierarchy first (timed).  The issue's target: scry at least half of
# Embree's rays per second.  See bench/embree.c.  Writes
# bench/results/embree.txt.
#
#   bench/embree.sh
#   TRIS=200000 W=960 H=540 THREADS=2 bench/embree.sh
#
# SCRY_BINARY_BVH=1 bench/embree.sh measures scry's binary traversal of
# the mesh hierarchy instead of the default four-wide one.
#
# Embree is a benchmark-only dependency (apt-get install libembree-dev);
# without it this says so and measures scry alone.  Needs the tree built
# (make): it links libscry.a.  Absolute times on a shared machine are
# noise; the ratio, measured side by side, is the result.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
tris=${TRIS:-1000000}
w=${W:-1920}
h=${H:-1080}
threads=${THREADS:-2}
reps=${REPS:-3}
out=$top/bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
[ -f "$top/libscry.a" ] || { echo "embree.sh: build the tree first (make)" >&2; exit 2; }
cc=${CC:-gcc}
# Embree 3, when its header and library are there
embree=
if printf '#include <embree3/rtcore.h>\nint main(void){rtcNewDevice(0);return 0;}\n' |
   $cc -x c -o "$tmp/probe" - -lembree3 > /dev/null 2>&1; then
  embree="-DHAVE_EMBREE -lembree3"
else
  echo "embree.sh: Embree 3 (embree3/rtcore.h, -lembree3) is not installed:" \
       "measuring scry alone (apt-get install libembree-dev for the comparison)"
fi
# the same floating-point rules scry is built with (no contraction)
$cc -std=c11 -O2 -ffp-contract=off -D_GNU_SOURCE -I"$top/src" -I"$top" \
  -o "$tmp/embree" "$top/bench/embree.c" "$top/libscry.a" $embree -lm -lpthread
{
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg) (2 cores, shared)"
  "$tmp/embree" "$tris" "$w" "$h" "$threads" "$reps"
} | tee "$out/embree.txt"
