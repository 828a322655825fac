#!/bin/sh
# Benchmark: how the ways of finding the nearest hit grow with the scene.
# Scenes of N separate small objects (triangles, spheres and boxes in
# equal shares, scattered by a fixed generator, over a floor, one light)
# for N = 10, 100, ... up to MAX; for each, scry with --accel bvh (the
# default), grid, none (every object tested, only up to NONE_MAX) and
# "first-hit" (the hierarchy with --first-hit, the first-hit buffer for
# camera rays):
# build time of the structure, peak memory of the run, and render time,
# from scry's --stats and GNU time.  One run each.  Writes
# bench/results/accel.txt and, when gnuplot is installed,
# bench/results/accel.png (render time against N, log-log).
#
#   bench/accel.sh [SCRY]      default SCRY: src/scry
#   MAX=10000000 NONE_MAX=1000 W=320 H=240 bench/accel.sh   (the defaults;
#   the 10,000,000 scene takes about four minutes and 5 GB)
#
# Absolute times on a shared machine are noise; the growth curves and the
# ratios between the structures, measured side by side, are the result.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
scry=${1:-$top/src/scry}
max=${MAX:-10000000}
none_max=${NONE_MAX:-1000}
w=${W:-320}
h=${H:-240}
out=$top/bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
[ -x /usr/bin/time ] || { echo "accel.sh: needs GNU time (/usr/bin/time)" >&2; exit 2; }

# N objects in a box of side proportional to the cube root of N (so the
# density, and what a ray meets, stays about the same), sizes 0.3 to 1.
gen() {
  awk -v n="$1" 'BEGIN {
    side = 4 * exp(log(n) / 3)
    print "#version 3.7;"
    print "global_settings { assumed_gamma 1.0 }"
    printf "camera { location <0, %.3f, %.3f> look_at <0, 0, 0> right x*4/3 angle 50 }\n", 0.9 * side, -1.6 * side
    printf "light_source { <%.3f, %.3f, %.3f> color rgb 1 }\n", -side, 2 * side, -side
    printf "plane { y, %.3f pigment { rgb 0.7 } }\n", -side / 2 - 1
    s = 12345
    for (i = 0; i < n; i++) {
      for (k = 0; k < 5; k++) { s = (s * 1103515245 + 12345) % 2147483648; u[k] = s / 2147483648 }
      x = (u[0] - 0.5) * side; y = (u[1] - 0.5) * side; z = (u[2] - 0.5) * side
      r = 0.15 + 0.35 * u[3]
      col = sprintf("pigment { rgb <%.2f, %.2f, 0.6> }", 0.3 + 0.7 * u[4], 1 - 0.7 * u[4])
      if (i % 3 == 0)
        printf "triangle { <%.4f,%.4f,%.4f>, <%.4f,%.4f,%.4f>, <%.4f,%.4f,%.4f> %s }\n", x, y, z, x + 2 * r, y, z + r, x + r, y + 2 * r, z, col
      else if (i % 3 == 1)
        printf "sphere { <%.4f,%.4f,%.4f>, %.4f %s }\n", x, y, z, r, col
      else
        printf "box { <%.4f,%.4f,%.4f>, <%.4f,%.4f,%.4f> %s }\n", x - r, y - r, z - r, x + r, y + r, z + r, col
    }
  }' > "$tmp/scene.pov"
}

# "build-s render-s peak-KB" of one run with structure $1.
run() {
  case $1 in
    first-hit) how="--accel bvh --first-hit" ;;
    *) how="--accel $1" ;;
  esac
  # shellcheck disable=SC2086
  /usr/bin/time -f '%M' -o "$tmp/mem" "$scry" --stats --quiet $how \
    +W"$w" +H"$h" +WT2 +O"$tmp/$1.png" "$tmp/scene.pov" > "$tmp/stats" 2>&1 ||
    { cat "$tmp/stats" >&2; return 1; }
  b=$(sed -n 's/^Build time *\([0-9.]*\) s/\1/p' "$tmp/stats")
  r=$(sed -n 's/^Render time *\([0-9.]*\) s/\1/p' "$tmp/stats")
  echo "$b $r $(tail -1 "$tmp/mem")"
}

{
  echo "scenes of N objects (triangles, spheres, boxes), ${w}x${h}, 2 threads, one run each"
  printf '%9s  %-9s %10s %10s %10s\n' N accel "build s" "render s" "peak KB"
  n=10
  while [ "$n" -le "$max" ]; do
    gen "$n"
    for a in bvh grid none first-hit; do
      [ "$a" = none ] && [ "$n" -gt "$none_max" ] && continue
      set -- $(run "$a")
      printf '%9d  %-9s %10.3f %10.3f %10d\n' "$n" "$a" "$1" "$2" "$3"
      echo "$n $a $1 $2 $3" >> "$tmp/data"
    done
    for a in grid first-hit; do
      [ -x "$top/tests/tools/scry-compare" ] || break
      "$top/tests/tools/scry-compare" --tolerance 0 --min-share 1 "$tmp/$a.png" "$tmp/bvh.png" > /dev/null 2>&1 ||
        echo "           ($a and bvh images differ)"
    done
    n=$((n * 10))
  done
} | tee "$out/accel.txt"
command -v gnuplot > /dev/null || { echo "gnuplot is not installed: no plot"; exit 0; }
sed -n 's/^\([0-9]*\) bvh /\1 /p' "$tmp/data" > "$tmp/bvh.dat"
sed -n 's/^\([0-9]*\) grid /\1 /p' "$tmp/data" > "$tmp/grid.dat"
sed -n 's/^\([0-9]*\) none /\1 /p' "$tmp/data" > "$tmp/none.dat"
sed -n 's/^\([0-9]*\) first-hit /\1 /p' "$tmp/data" > "$tmp/first-hit.dat"
gnuplot << EOF
set terminal pngcairo size 1000,450 font ",10"
set output "$out/accel.png"
set multiplot layout 1,2 title "Finding the nearest hit: scenes of N objects (${w}x${h}, 2 threads)"
set logscale xy
set grid
set key top left
set xlabel "objects"
set ylabel "render time, s"
plot "$tmp/bvh.dat" using 1:3 with linespoints title "bvh", \
     "$tmp/grid.dat" using 1:3 with linespoints title "grid", \
     "$tmp/none.dat" using 1:3 with linespoints title "none", \
     "$tmp/first-hit.dat" using 1:3 with linespoints title "bvh + first-hit buffer"
set ylabel "peak memory, KB"
plot "$tmp/bvh.dat" using 1:4 with linespoints title "bvh", \
     "$tmp/grid.dat" using 1:4 with linespoints title "grid", \
     "$tmp/none.dat" using 1:4 with linespoints title "none", \
     "$tmp/first-hit.dat" using 1:4 with linespoints title "bvh + first-hit buffer"
unset multiplot
EOF
echo "plot: $out/accel.png"
