#!/bin/sh
# Benchmark: the quartic solvers of src/math/roots.c (closed form alone,
# polished, Sturm sequences) on ray-torus quartics (rays that hit, that
# miss, from 10,000 units away, grazing) and on random quartics with four
# real roots: nanoseconds per solve (median of RUNS runs), the median and
# largest root error against a long double reference, the roots missed.
# Writes bench/results/roots.txt and, when gnuplot is installed,
# bench/results/roots.png.
#
#   bench/roots.sh                  N=100000 RUNS=5 SEED=12345
#   N=20000 RUNS=3 bench/roots.sh
#
# Absolute times on a shared machine are noise; the ratios between the
# solvers, measured side by side, are the result.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
n=${N:-100000}
runs=${RUNS:-5}
seed=${SEED:-12345}
out=$top/bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

${CC:-gcc} -std=c11 -O2 -I"$top/src" -o "$tmp/roots" \
  "$top/bench/roots.c" "$top/src/math/roots.c" -lm
"$tmp/roots" "$n" "$runs" "$seed" "$tmp/roots.dat" | tee "$out/roots.txt"

for s in closed polished sturm; do
  awk -v s="$s" '$2 == s' "$tmp/roots.dat" > "$tmp/$s.dat"
done
command -v gnuplot >/dev/null || {
  echo "gnuplot is not installed: no plot"
  exit 0
}
# One group of bars per family: time per solve, largest and median error
# (log scale; an error of 0 is drawn at 1e-17, a root missed with nothing
# near it at 10, anything above 100 at the top) for each solver.
gnuplot <<EOF
set terminal pngcairo size 1500,500 font ",10"
set output "$out/roots.png"
set multiplot layout 1,3 title "Quartic solvers ($n polynomials per family, median of $runs runs)"
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set xtics rotate by -30
set key top left
set grid ytics
set ylabel "ns per solve"
plot "$tmp/closed.dat" using 3:xtic(1) title "closed form", \
     "$tmp/polished.dat" using 3 title "polished", \
     "$tmp/sturm.dat" using 3 title "Sturm"
set logscale y
set format y "1e%T"
set yrange [1e-20:100]
set ylabel "largest error / max(1, |root|)"
plot "$tmp/closed.dat" using 4:xtic(1) title "closed form", \
     "$tmp/polished.dat" using 4 title "polished", \
     "$tmp/sturm.dat" using 4 title "Sturm"
set ylabel "median error / max(1, |root|)"
plot "$tmp/closed.dat" using 6:xtic(1) title "closed form", \
     "$tmp/polished.dat" using 6 title "polished", \
     "$tmp/sturm.dat" using 6 title "Sturm"
unset multiplot
EOF
echo "plot: $out/roots.png"
