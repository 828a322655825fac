#!/bin/sh
# Benchmark: a generated scene of 10,000 spheres at 800x600, rendered by
# scry and, when it is installed, by POV-Ray 3.7 (+WT2) in the same run.
# Prints both wall-clock times (the median of RUNS runs each) and the
# ratio POV-Ray / scry (above 1: scry is faster).
#
#   bench/spheres.sh [SCRY]       default SCRY: src/scry
#   RUNS=5 N=10000 W=800 H=600 bench/spheres.sh
#   BONDS=1 bench/spheres.sh      the spheres in a chain, each joined to
#                                 the next by a cylinder (N spheres and
#                                 N - 1 cylinders, the shape of a
#                                 molecular viewer's export)
#
# Absolute times on a shared machine are noise; the ratio, measured
# side by side, is the result.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
scry=${1:-$top/src/scry}
runs=${RUNS:-3}
n=${N:-10000}
w=${W:-800}
h=${H:-600}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The scene: spheres scattered by a fixed linear congruential generator
# (the same file on every run and machine), a floor, two lights.
awk -v n="$n" -v bonds="${BONDS:-0}" 'BEGIN {
  print "#version 3.7;"
  print "global_settings { assumed_gamma 1.0 }"
  print "camera { location <0, 40, -90> look_at <0, 0, 0> right x*4/3 angle 50 }"
  print "light_source { <-100, 200, -150> color rgb 1 }"
  print "light_source { <150, 100, -50> color rgb 0.4 }"
  print "plane { y, 0 pigment { rgb <0.6, 0.6, 0.55> } }"
  s = 12345
  for (i = 0; i < n; i++) {
    s = (s * 1103515245 + 12345) % 2147483648; x = s / 2147483648
    s = (s * 1103515245 + 12345) % 2147483648; z = s / 2147483648
    s = (s * 1103515245 + 12345) % 2147483648; r = s / 2147483648
    s = (s * 1103515245 + 12345) % 2147483648; c = s / 2147483648
    rad = 0.3 + r * 0.9
    px = (x - 0.5) * 160; pz = (z - 0.5) * 120 + 20
    if (bonds && i > 0) {
      # a chain, as the bonds of a molecule are short: a random step from the
      # atom before, kept inside the area of the floor
      px = lx + (x - 0.5) * 4; pz = lz + (z - 0.5) * 4
      if (px < -80 || px > 80) px = lx - (x - 0.5) * 4
      if (pz < -40 || pz > 80) pz = lz - (z - 0.5) * 4
    }
    printf "sphere { <%.4f, %.4f, %.4f>, %.4f pigment { rgb <%.3f, %.3f, %.3f> } finish { phong 0.5 } }\n",
      px, rad, pz, rad, 0.3 + 0.7 * c, 0.3 + 0.7 * (1 - c), 0.6
    if (bonds && i > 0)
      printf "cylinder { <%.4f, %.4f, %.4f>, <%.4f, %.4f, %.4f>, 0.15 pigment { rgb 0.7 } }\n",
        lx, lr, lz, px, rad, pz
    lx = px; lr = rad; lz = pz
  }
}' > "$tmp/spheres.pov"

# Median wall time of a command over $runs runs, in seconds.
median_time() {
  for i in $(seq "$runs"); do
    start=$(date +%s.%N)
    "$@" > "$tmp/out.log" 2>&1 || { cat "$tmp/out.log" >&2; exit 1; }
    end=$(date +%s.%N)
    echo "$end - $start" | bc
  done | sort -n | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }'
}

what="$n spheres"
[ "${BONDS:-0}" = 0 ] || what="$n spheres and $((n - 1)) cylinders"
echo "scene: $what, ${w}x${h}, no anti-aliasing, median of $runs runs"
t_scry=$(median_time "$scry" --quiet +W"$w" +H"$h" +WT2 +O"$tmp/scry.png" "$tmp/spheres.pov")
printf 'scry    %8.3f s\n' "$t_scry"
if command -v povray >/dev/null; then
  t_pov=$(median_time povray -D -V +W"$w" +H"$h" +WT2 +FN +O"$tmp/pov.png" "$tmp/spheres.pov")
  printf 'POV-Ray %8.3f s\n' "$t_pov"
  printf 'ratio   %8.2f  (POV-Ray time / scry time)\n' "$(echo "$t_pov / $t_scry" | bc -l)"
  if [ -x "$top/tests/tools/scry-compare" ]; then
    printf 'images: '
    "$top/tests/tools/scry-compare" "$tmp/scry.png" "$tmp/pov.png" || true
  fi
else
  echo "POV-Ray is not installed (apt-get install povray): no comparison"
fi
