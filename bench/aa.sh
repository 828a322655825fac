#!/bin/sh
# Benchmark: anti-aliasing, time against error.  A generated scene of fine
# detail (a fan of thin wires, slats, a receding checkerboard of small
# boxes, hard shadow edges) is rendered by scry at every anti-aliasing
# setting: none; methods 1 and 2 (+AM1, +AM2) at thresholds 0.3, 0.1 and
# 0.03 and depths 2 to 4, without jitter; --samples 4, 16 and 64.  Each
# render's wall time is the median of RUNS runs; its error is measured
# against a --samples 1024 render of the same scene: the mean absolute
# error per channel (in 1/255) and the share of pixels with a channel off
# by more than 8/255.  When POV-Ray 3.7 is installed, it renders the same
# +A settings in the same run (same threads), and the ratio of the times
# is printed (above 1: scry is faster).  The first row, "startup", is a
# 1x1 render: what each program spends before and after any pixel (POV-Ray
# parses more slowly and starts its render threads), part of every row.
#
# Writes the table to bench/results/aa.txt and, when gnuplot is installed
# (apt-get install gnuplot-nox), time against error to
# bench/results/aa.png.
#
#   bench/aa.sh [SCRY]      default SCRY: src/scry
#   RUNS=3 W=640 H=480 THREADS=2 bench/aa.sh
#
# Absolute times on a shared machine are noise; the ratios, measured side
# by side, and the errors are the result.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
scry=${1:-$top/src/scry}
compare=$top/tests/tools/scry-compare
runs=${RUNS:-3}
w=${W:-640}
h=${H:-480}
threads=${THREADS:-2}
out=$top/bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
[ -x "$compare" ] || { echo "aa.sh: build $compare first (make check)" >&2; exit 2; }

cat > "$tmp/detail.pov" <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.31, 1.7, -4.2> look_at <0.12, 0.45, 0.6> right x*4/3 }
light_source { <-3.3, 7.1, -4.6> color rgb 1 }
background { rgb <0.02, 0.03, 0.06> }
plane { y, -0.2 pigment { rgb 0.05 } }
// a checkerboard of small boxes receding into the distance
#for (I, -12, 11)
  #for (J, -4, 40)
    box { <I*0.2 + 0.004, -0.05, J*0.2 + 0.004>, <I*0.2 + 0.196, 0, J*0.2 + 0.196>
      #if (mod(I + J + 100, 2) = 0) pigment { rgb 0.95 } #else pigment { rgb <0.03, 0.03, 0.2> } #end }
  #end
#end
// a fan of thin wires: moire where they crowd together
#for (I, 0, 24)
  cylinder { <-0.6, 0.02, 3.5>, <-2.6 + I*0.22, 2.2, 3.0>, 0.006
    pigment { rgb <1, 0.85, 0.3> } finish { ambient 0.5 } }
#end
// slats thinner than a pixel
#for (I, 0, 15)
  box { <0.6 + I*0.11, 0, 1.2>, <0.6 + I*0.11 + 0.004 + I*0.001, 1.4, 1.25>
    rotate y*-20 pigment { rgb <0.2, 1, 0.4> } }
#end
// hard edges and shadows
sphere { <-1.0, 0.45, 0.2>, 0.45 pigment { rgb 1 } finish { phong 0.9 phong_size 150 } }
box { <-0.25, 0, -0.25>, <0.25, 0.7, 0.25> rotate y*31 translate <0.9, 0, -0.3>
  pigment { rgb <0.9, 0.05, 0.05> } }
EOF

# Median wall time of a command over $runs runs, in seconds.
median_time() {
  for _ in $(seq "$runs"); do
    start=$(date +%s.%N)
    "$@" > "$tmp/run.log" 2>&1 || { cat "$tmp/run.log" >&2; exit 1; }
    end=$(date +%s.%N)
    echo "$end - $start" | bc
  done | sort -n | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }'
}

# "MAE SHARE": mean absolute channel error (1/255) of $1 against the
# reference, and the percentage of pixels with a channel off by > 8/255.
error_of() {
  "$compare" --tolerance 8 --min-share 0 "$1" "$tmp/ref.png" | head -1 |
    sed -n 's/^within 8\/255: \([0-9.]*\)% of .* mean \([0-9.]*\) .*/\2 \1/p' |
    awk '{ printf "%.4f %.3f\n", $1, 100 - $2 }'
}

echo "scene: fine detail, ${w}x${h}, $threads threads, median of $runs runs"
echo "reference: scry --samples 1024"
# shellcheck disable=SC2086
"$scry" --quiet +W"$w" +H"$h" +WT"$threads" --samples 1024 +O"$tmp/ref.png" "$tmp/detail.pov"

have_pov=false
command -v povray >/dev/null && have_pov=true
$have_pov || echo "POV-Ray is not installed (apt-get install povray): scry only"

settings="startup none"
for m in 1 2; do
  for t in 0.3 0.1 0.03; do
    for r in 2 3 4; do settings="$settings m$m-t$t-r$r"; done
  done
done
settings="$settings s4 s16 s64"

# A setting's name -> scry's options (POV-Ray takes the same, but -A for
# none and nothing for --samples).
options_of() {
  case $1 in
  startup) echo "-A" ;;
  none) echo "-A" ;;
  s*) echo "--samples ${1#s}" ;;
  m*) echo "$1" | sed 's/^m\([12]\)-t\([0-9.]*\)-r\([0-9]\)$/+A\2 +AM\1 +R\3 -J/' ;;
  esac
}

table=$tmp/table.txt
{
  printf '%-14s %9s %9s %8s %9s %9s %8s %7s\n' setting "scry s" "MAE" ">8/255%" \
    "POV s" "MAE" ">8/255%" ratio
  for s in $settings; do
    opts=$(options_of "$s")
    size="+W$w +H$h"
    [ "$s" = startup ] && size="+W1 +H1"
    # shellcheck disable=SC2086
    ts=$(median_time "$scry" --quiet $size +WT"$threads" $opts +O"$tmp/s.png" "$tmp/detail.pov")
    err="- -"
    [ "$s" = startup ] || err=$(error_of "$tmp/s.png")
    line=$(printf '%-14s %9.3f %9s %8s' "$s" "$ts" "${err% *}" "${err#* }")
    case $s in s[0-9]*) pov=false ;; *) pov=$have_pov ;; esac
    if $pov; then
      # shellcheck disable=SC2086
      tp=$(median_time povray -D -V $size +WT"$threads" $opts +FN +O"$tmp/p.png" "$tmp/detail.pov")
      err="- -"
      [ "$s" = startup ] || err=$(error_of "$tmp/p.png")
      line=$(printf '%s %9.3f %9s %8s %7.2f' "$line" "$tp" "${err% *}" "${err#* }" \
        "$(echo "$tp / $ts" | bc -l)")
    fi
    echo "$line"
  done
} | tee "$table"
{
  echo "# bench/aa.sh: fine-detail scene ${w}x${h}, $threads threads, median of $runs runs"
  echo "# error against scry --samples 1024: mean absolute error per channel (1/255)"
  echo "# and % of pixels with a channel off by more than 8/255; ratio = POV-Ray s / scry s"
  cat "$table"
} > "$out/aa.txt"
echo "table: $out/aa.txt"

command -v gnuplot >/dev/null || {
  echo "gnuplot is not installed (apt-get install gnuplot-nox): no plot"
  exit 0
}
awk 'NR > 1 && $1 != "startup" { print $2, $3, $1 }' "$table" > "$tmp/scry.dat"
awk 'NR > 1 && $1 != "startup" && NF == 8 { print $5, $6, $1 }' "$table" > "$tmp/pov.dat"
# Time against error, both logarithmic, one labelled point per setting.
gnuplot <<EOF
set terminal pngcairo size 1200,800 font ",9"
set output "$out/aa.png"
set title "Anti-aliasing: time against error (${w}x${h}, $threads threads; error against scry --samples 1024)"
set xlabel "render time (s, median of $runs runs)"
set ylabel "mean absolute error per channel (1/255)"
set logscale xy
set grid
set key top right
plot "$tmp/scry.dat" using 1:2 with points pt 7 ps 1.2 title "scry", \
     "$tmp/scry.dat" using 1:2:3 with labels offset 0.8,0.5 left font ",8" notitle, \
     "$tmp/pov.dat" using 1:2 with points pt 5 ps 1.2 title "POV-Ray 3.7", \
     "$tmp/pov.dat" using 1:2:3 with labels offset 0.8,-0.6 left font ",8" tc rgb "#806000" notitle
EOF
echo "plot: $out/aa.png"
