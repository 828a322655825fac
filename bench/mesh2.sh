#!/bin/sh
# Benchmark: large meshes, scry against POV-Ray 3.7 in the same run.
#
#   parse  a mesh2 of about TRIS triangles (default 1,000,000: a finely
#          tessellated sphere and torus with vertex normals) read and its
#          hierarchy built: scry's own parse time (--parse-only --stats),
#          and its whole run, against POV-Ray's own "Parse Time" (one
#          pixel rendered, -D), which includes its mesh hierarchy; and
#          scry's memory per triangle: the peak
#          resident size of that run less that of the same scene without
#          the mesh, over the number of triangles (the issue's target is
#          under 200 bytes a triangle);
#   render the same scene over a ground plane with one light, W x H
#          (default 480x270), 2 threads for both: total wall time (parse,
#          build and render) and the ratio;
#   threads scry's render time (its --stats) of the same scene at the
#          issue's size, TW x TH (default 1920x1080), on 1 and on 2
#          threads, TRUNS (default 3) runs of each taken in turn (1, 2,
#          1, 2, ...), and the speed-up of the medians (the issue's
#          target: at least 1.8), with the load average before (on a
#          shared machine other work takes the second core).  A render
#          of a tenth of a second (480x270) is too short to measure it:
#          starting the threads and the last tiles weigh in.
# One run each (RUNS=3 for a median).  Writes bench/results/mesh2.txt.
#
#   bench/mesh2.sh [SCRY]         default SCRY: src/scry
#   TRIS=1000000 W=480 H=270 RUNS=1 TW=1920 TH=1080 TRUNS=3 bench/mesh2.sh
#
# Absolute times on a shared machine are noise; the ratios, measured side
# by side, are the result.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
scry=${1:-$top/src/scry}
tris=${TRIS:-1000000}
runs=${RUNS:-1}
w=${W:-480}
h=${H:-270}
tw=${TW:-1920}
th=${TH:-1080}
truns=${TRUNS:-3}
out=$top/bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
[ -x /usr/bin/time ] || { echo "mesh2.sh: needs GNU time (/usr/bin/time)" >&2; exit 2; }

# The scene: a latitude-longitude sphere (stacks x 2 stacks) and a torus
# (the same counts) in one mesh2 with per-vertex normals, each about half
# of $tris triangles; WITH=0 leaves the mesh out (the memory baseline).
gen() {
  awk -v tris="$tris" -v with="$1" 'BEGIN {
    pi = 3.14159265358979
    # each shape: m x 2m quads, 4 m^2 triangles
    m = int(sqrt(tris / 8)); if (m < 2) m = 2
    nu = 2 * m; nv = m
    print "#version 3.7;"
    print "global_settings { assumed_gamma 1.0 }"
    print "camera { location <0, 3, -7> look_at <0, 0.3, 0> right x*16/9 angle 50 }"
    print "light_source { <-6, 9, -7> color rgb 1 }"
    print "plane { y, -1 pigment { rgb 0.7 } }"
    if (!with) exit
    nverts = 2 * nu * (nv + 1)
    print "mesh2 {"
    printf "vertex_vectors { %d,\n", nverts
    for (s = 0; s < 2; s++) for (i = 0; i < nu; i++) for (j = 0; j <= nv; j++) {
      u = 2 * pi * i / nu
      if (s == 0) { v = pi * j / nv
        printf "<%.6f,%.6f,%.6f>,\n", -1.2 + sin(v) * cos(u), cos(v), sin(v) * sin(u)
      } else { v = 2 * pi * j / nv
        printf "<%.6f,%.6f,%.6f>,\n", 1.3 + (0.8 + 0.3 * cos(v)) * cos(u), 0.3 * sin(v) - 0.6, (0.8 + 0.3 * cos(v)) * sin(u)
      }
    }
    print "}"
    printf "normal_vectors { %d,\n", nverts
    for (s = 0; s < 2; s++) for (i = 0; i < nu; i++) for (j = 0; j <= nv; j++) {
      u = 2 * pi * i / nu
      if (s == 0) { v = pi * j / nv
        printf "<%.5f,%.5f,%.5f>,\n", sin(v) * cos(u), cos(v), sin(v) * sin(u)
      } else { v = 2 * pi * j / nv
        printf "<%.5f,%.5f,%.5f>,\n", cos(v) * cos(u), sin(v), cos(v) * sin(u)
      }
    }
    print "}"
    printf "face_indices { %d,\n", 2 * 2 * nu * nv
    for (s = 0; s < 2; s++) for (i = 0; i < nu; i++) for (j = 0; j < nv; j++) {
      a = s * nu * (nv + 1) + i * (nv + 1) + j
      b = s * nu * (nv + 1) + ((i + 1) % nu) * (nv + 1) + j
      printf "<%d,%d,%d>,<%d,%d,%d>,\n", a, b, b + 1, a, b + 1, a + 1
    }
    print "}"
    print "pigment { rgb <1, 0.7, 0.5> } finish { phong 0.5 }"
    print "}"
    print 2 * 2 * nu * nv > "/dev/stderr"
  }'
}
gen 1 > "$tmp/mesh.pov" 2> "$tmp/count"
gen 0 > "$tmp/empty.pov" 2> /dev/null
count=$(cat "$tmp/count")

# "seconds peak-KB" of the median of $runs runs of a command; the median
# of scry's own parse times (when it prints one, --stats) in $tmp/own.
measure() {
  : > "$tmp/owns"
  for i in $(seq "$runs"); do
    start=$(date +%s.%N)
    /usr/bin/time -f '%M' -o "$tmp/mem" "$@" > "$tmp/out.log" 2>&1 ||
      { cat "$tmp/out.log" >&2; return 1; }
    end=$(date +%s.%N)
    sed -n 's/^Parse time *\([0-9.]*\) s.*/\1/p' "$tmp/out.log" >> "$tmp/owns"
    echo "$(echo "$end - $start" | bc) $(tail -1 "$tmp/mem")"
  done | sort -n | awk '{ t[NR] = $0 } END { print t[int((NR + 1) / 2)] }'
  sort -n "$tmp/owns" | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }' > "$tmp/own"
}

# POV-Ray's own parse time (median of $runs runs), from its statistics.
pov_parse() {
  for i in $(seq "$runs"); do
    povray -D +W1 +H1 +FN +O"$tmp/pov1.png" "$1" > "$tmp/pov.log" 2>&1 ||
      { tail -5 "$tmp/pov.log" >&2; return 1; }
    sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$tmp/pov.log"
  done | sort -n | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }'
}

have_pov=false
command -v povray > /dev/null && have_pov=true
{
  echo "mesh2 of $count triangles ($(wc -c < "$tmp/mesh.pov") bytes of text), median of $runs run(s)"
  echo "== parse and build"
  r=$(measure "$scry" --parse-only --quiet --stats "$tmp/mesh.pov")
  t_own=$(cat "$tmp/own")
  base=$(measure "$scry" --parse-only --quiet "$tmp/empty.pov")
  t_scry=${r% *}
  kb=${r#* }
  kb0=${base#* }
  printf '  scry     %8.3f s  its own parse time; whole run %.3f s\n' "$t_own" "$t_scry"
  printf '           peak %d KB, %d KB without the mesh: %d bytes per triangle\n' \
    "$kb" "$kb0" "$(((kb - kb0) * 1024 / count))"
  if $have_pov; then
    t_pov=$(pov_parse "$tmp/mesh.pov")
    printf '  POV-Ray  %8.3f s  (its Parse Time)\n' "$t_pov"
    printf '  ratio    %8.2f  (POV-Ray parse time / scry parse time; target >= 10); %.2f by scry'"'"'s whole run\n' \
      "$(echo "$t_pov / $t_own" | bc -l)" "$(echo "$t_pov / $t_scry" | bc -l)"
  fi
  echo "== render ${w}x${h}, 2 threads, total wall time"
  r=$(measure "$scry" --quiet +W"$w" +H"$h" +WT2 +O"$tmp/scry.png" "$tmp/mesh.pov")
  t_scry=${r% *}
  printf '  scry     %8.3f s  peak %d KB\n' "$t_scry" "${r#* }"
  if $have_pov; then
    r=$(measure povray -D -V +W"$w" +H"$h" +WT2 +FN +O"$tmp/pov.png" "$tmp/mesh.pov")
    t_pov=${r% *}
    printf '  POV-Ray  %8.3f s  peak %d KB\n' "$t_pov" "${r#* }"
    printf '  ratio    %8.2f  (POV-Ray time / scry time; target >= 3)\n' \
      "$(echo "$t_pov / $t_scry" | bc -l)"
    if [ -x "$top/tests/tools/scry-compare" ]; then
      printf '  images   %s\n' "$("$top/tests/tools/scry-compare" "$tmp/scry.png" "$tmp/pov.png" 2>&1 | head -1)"
    fi
  fi
  echo "== render ${tw}x${th}, scry on 1 and 2 threads, median of $truns runs each (load before: $(cut -d' ' -f1-3 /proc/loadavg))"
  for i in $(seq "$truns"); do
    for n in 1 2; do
      "$scry" --quiet --stats +W"$tw" +H"$th" +WT$n +O"$tmp/scry$n.png" "$tmp/mesh.pov" 2>&1 |
        sed -n 's/^Render time *\([0-9.]*\) s.*/\1/p' >> "$tmp/render$n"
    done
  done
  for n in 1 2; do
    sort -n "$tmp/render$n" | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }' > "$tmp/median$n"
    printf '  %d thread%s %7.3f s render  (runs: %s)\n' $n "$([ $n = 1 ] && echo ' ' || echo s)" \
      "$(cat "$tmp/median$n")" "$(tr '\n' ' ' < "$tmp/render$n" | sed 's/ $//')"
  done
  printf '  speed-up %7.2f  (1 thread / 2 threads; target >= 1.8)\n' \
    "$(echo "$(cat "$tmp/median1") / $(cat "$tmp/median2")" | bc -l)"
} | tee "$out/mesh2.txt"
