#!/bin/sh
# Accuracy against time for soft effects: area lights of every grid size
# (with POV-Ray's default full subdivision and with adaptive 0 and 1) and
# focal blur at every sample count.  Each setting is rendered (median of
# RUNS runs) and compared with a reference render of the same scene at a
# setting far beyond the others (a 65x65 area light; 1024 blur samples):
# mean absolute error per channel (in 1/255) and the share of pixels off by
# more than 8/255.  Writes bench/results/soft.txt and, when gnuplot is
# installed (apt-get install gnuplot-nox), bench/results/soft.png.
#
#   bench/soft.sh [SCRY]      default SCRY: src/scry
#   RUNS=3 W=320 H=240 bench/soft.sh
#
# Absolute times on a shared machine are noise; compare rows with each
# other.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
scry=${1:-$top/src/scry}
cmp=$top/tests/tools/scry-compare
runs=${RUNS:-3}
w=${W:-320}
h=${H:-240}
out=$top/bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
[ -x "$cmp" ] || { echo "soft.sh: build tests/tools/scry-compare first (make check)" >&2; exit 2; }

# The scene: objects casting long soft shadows, a light whose area_light
# line is AREA, and a camera whose focal blur line is BLUR.
scene() {
  cat <<EOF
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 1, 0> right x*4/3 angle 50 $2 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-1.5, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.6 } }
box { <0.8, 0, -0.8>, <2.4, 1.6, 0.8> pigment { rgb <0.3, 0.6, 1> } }
cylinder { <0, 0, 2>, <0, 2.5, 2>, 0.3 pigment { rgb <0.4, 1, 0.4> } }
cylinder { <-4, 0.2, 4>, <4, 0.2, -3>, 0.1 pigment { rgb 1 } }
light_source { <3, 8, -4>, rgb 1 $1 }
EOF
}

median_time() {
  for i in $(seq "$runs"); do
    start=$(date +%s.%N)
    "$@" > "$tmp/log" 2>&1 || { cat "$tmp/log" >&2; exit 1; }
    end=$(date +%s.%N)
    echo "$end - $start" | bc
  done | sort -n | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }'
}

# Renders one setting, prints "seconds mean_error share_off" against $ref.
measure() {
  scene "$1" "$2" > "$tmp/s.pov"
  t=$(median_time "$scry" --quiet +W"$w" +H"$h" +O"$tmp/s.png" "$tmp/s.pov")
  line=$("$cmp" --tolerance 8 "$tmp/s.png" "$ref" | tail -1)
  mean=$(echo "$line" | sed -n 's/.*mean \([0-9.]*\).*/\1/p')
  within=$(echo "$line" | sed -n 's/.*8\/255: \([0-9.]*\)%.*/\1/p')
  printf '%8.3f %10.4f %10.3f\n' "$t" "$mean" "$(echo "100 - $within" | bc -l)"
}

{
  echo "# soft effects, ${w}x${h}, median of $runs runs"
  echo "# setting                       seconds   mean error   % pixels off > 8/255"
  scene "area_light <3, 0, 0>, <0, 0, 3>, 65, 65" "" > "$tmp/ref.pov"
  "$scry" --quiet +W"$w" +H"$h" +O"$tmp/ref.png" "$tmp/ref.pov"
  ref=$tmp/ref.png
  for n in 2 3 5 9 17 33; do
    for a in "" "adaptive 1" "adaptive 0"; do
      r=$(measure "area_light <3, 0, 0>, <0, 0, 3>, $n, $n $a" "")
      printf 'area %2dx%-2d %-12s %s\n' "$n" "$n" "${a:-full}" "$r"
    done
  done
  scene "" "aperture 0.6 blur_samples 1024 focal_point <-1.5, 1, 0>" > "$tmp/ref.pov"
  "$scry" --quiet +W"$w" +H"$h" +O"$tmp/ref.png" "$tmp/ref.pov"
  for n in 4 8 16 32 64 128 256; do
    r=$(measure "" "aperture 0.6 blur_samples $n focal_point <-1.5, 1, 0>")
    printf 'blur %-4d samples           %s\n' "$n" "$r"
  done
} | tee "$out/soft.txt"

if command -v gnuplot >/dev/null; then
  grep '^area' "$out/soft.txt" | awk '{ print $(NF-2), $(NF-1), $2 "-" $3 }' > "$tmp/area.dat"
  grep '^blur' "$out/soft.txt" | awk '{ print $(NF-2), $(NF-1), $2 }' > "$tmp/blur.dat"
  gnuplot <<EOF
set terminal png size 900,600
set output "$out/soft.png"
set xlabel "seconds"
set ylabel "mean error (1/255)"
set logscale xy
set title "soft shadows and focal blur: accuracy against time"
plot "$tmp/area.dat" using 1:2:3 with labels point pt 7 offset char 1,0.5 title "area light", \
     "$tmp/blur.dat" using 1:2:3 with labels point pt 5 offset char 1,-0.5 title "focal blur"
EOF
  echo "plot: $out/soft.png"
fi
