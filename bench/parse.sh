#!/bin/sh
# Benchmark: parse and evaluation speed, scry against POV-Ray 3.7, on three
# generated scenes:
#   mesh2  a mesh2 of TRIS triangles (default 1,000,000) on a height grid
#   loop   a #while loop that declares and places LOOP spheres (1,000,000)
#   tree   a recursive macro that builds a binary tree of 2^(DEPTH+1)-1
#          spheres in 2^DEPTH-1 unions (DEPTH 16: 131,071 spheres)
# scry runs with --parse-only (read, evaluate, build the scene, no render);
# POV-Ray renders one pixel and its own "Parse Time" is taken, which leaves
# out its start-up and bounding.  Two ratios are printed (above 1: scry is
# faster): POV-Ray's parse time over scry's own (its --stats "Parse time":
# reading, lexing, parsing, evaluating and building the scene, like for
# like), and over scry's whole run (with the start and end of the process
# and of this script's timing around it, some 5-10 ms).  Peak memory is
# that of the whole process (GNU time), and for mesh2 it is also given per
# triangle.
#
#   bench/parse.sh [SCRY]          default SCRY: src/scry
#   RUNS=3 TRIS=1000000 LOOP=1000000 DEPTH=16 ONLY="loop tree" bench/parse.sh
#
# Absolute times on a shared machine are noise; the ratio, measured side by
# side, is the result.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
scry=${1:-$top/src/scry}
runs=${RUNS:-3}
tris=${TRIS:-1000000}
loop=${LOOP:-1000000}
depth=${DEPTH:-16}
only=${ONLY:-mesh2 loop tree}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
gnutime=
[ -x /usr/bin/time ] && gnutime=/usr/bin/time

# mesh2: an n x n grid of vertices with a rippled height, two triangles
# per cell, with per-vertex normals; n is chosen for about $tris triangles.
gen_mesh2() {
  awk -v tris="$tris" 'BEGIN {
    n = int(sqrt(tris / 2)) + 1
    print "#version 3.7;"
    print "camera { location <0.5, 2, -1> look_at <0.5, 0, 0.5> }"
    print "light_source { <1, 3, -2> color rgb 1 }"
    print "mesh2 {"
    printf "  vertex_vectors { %d,\n", n * n
    for (j = 0; j < n; j++) for (i = 0; i < n; i++)
      printf "    <%.5f, %.5f, %.5f>,\n", i / (n - 1), 0.05 * sin(i * 0.3) * cos(j * 0.2), j / (n - 1)
    print "  }"
    printf "  normal_vectors { %d,\n", n * n
    for (j = 0; j < n; j++) for (i = 0; i < n; i++)
      printf "    <%.4f, 1, %.4f>,\n", -0.015 * cos(i * 0.3) * cos(j * 0.2), 0.01 * sin(i * 0.3) * sin(j * 0.2)
    print "  }"
    cells = (n - 1) * (n - 1)
    printf "  face_indices { %d,\n", 2 * cells
    for (j = 0; j < n - 1; j++) for (i = 0; i < n - 1; i++) {
      a = j * n + i
      printf "    <%d, %d, %d>, <%d, %d, %d>,\n", a, a + 1, a + n, a + 1, a + n + 1, a + n
    }
    print "  }"
    print "  pigment { rgb <0.7, 0.7, 0.6> }"
    print "}"
    print 2 * cells > "/dev/stderr"
  }' > "$tmp/mesh2.pov" 2> "$tmp/mesh2.count"
}

gen_loop() {
  cat > "$tmp/loop.pov" <<EOF
#version 3.7;
camera { location <50, 50, -150> look_at <50, 50, 50> }
light_source { <0, 200, -200> color rgb 1 }
#declare R = seed(42);
#declare I = 0;
#while (I < $loop)
  #declare P = <rand(R), rand(R), rand(R)> * 100;
  sphere { P, 0.1 pigment { rgb <1, 0.5, 0.2> } }
  #declare I = I + 1;
#end
EOF
}

gen_tree() {
  cat > "$tmp/tree.pov" <<EOF
#version 3.7;
camera { location <8, 8, -30> look_at <8, 8, 0> }
light_source { <0, 50, -50> color rgb 1 }
#macro Tree(Depth, P)
  #if (Depth > 0)
    union {
      sphere { P, 0.1 }
      Tree(Depth - 1, P + <1, 0, 0>)
      Tree(Depth - 1, P + <0, 1, 0>)
    }
  #else
    sphere { P, 0.05 }
  #end
#end
object { Tree($depth, <0, 0, 0>) pigment { rgb 1 } }
EOF
}

# Runs scry $runs times; prints "seconds peak-KB own-seconds" of the
# median run by the whole run's time, and the median of its own parse
# times (--stats) as a fourth field.
measure() {
  for i in $(seq "$runs"); do
    start=$(date +%s.%N)
    if [ -n "$gnutime" ]; then
      $gnutime -f '%M' -o "$tmp/mem" "$@" > "$tmp/out.log" 2>&1 || return 1
    else
      "$@" > "$tmp/out.log" 2>&1 || return 1
      echo 0 > "$tmp/mem"
    fi
    end=$(date +%s.%N)
    own=$(sed -n 's/^Parse time *\([0-9.]*\) s.*/\1/p' "$tmp/out.log")
    echo "$(echo "$end - $start" | bc) $(tail -1 "$tmp/mem") ${own:-0}"
  done > "$tmp/runs"
  own=$(awk '{ print $3 }' "$tmp/runs" | sort -n |
    awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }')
  sort -n "$tmp/runs" |
    awk -v own="$own" '{ t[NR] = $1 " " $2 } END { print t[int((NR + 1) / 2)], own }'
}

# POV-Ray's own parse time over $runs runs (median), from its statistics.
pov_parse_time() {
  for i in $(seq "$runs"); do
    povray -D +W1 +H1 +O"$tmp/pov.png" "$1" > "$tmp/pov.log" 2>&1 || return 1
    sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$tmp/pov.log"
  done | sort -n | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }'
}

have_pov=false
command -v povray >/dev/null && have_pov=true
$have_pov || echo "POV-Ray is not installed (apt-get install povray): scry times only"
echo "median of $runs runs; memory is peak resident size"
for b in $only; do
  "gen_$b"
  file="$tmp/$b.pov"
  label=$b
  [ "$b" = mesh2 ] && label="mesh2 ($(cat "$tmp/mesh2.count") triangles)"
  [ "$b" = loop ] && label="loop ($loop spheres)"
  [ "$b" = tree ] && label="tree (depth $depth, $((2 * (1 << depth) - 1)) spheres)"
  echo "== $label"
  if r=$(measure "$scry" --parse-only --quiet --stats "$file"); then
    set -- $r
    t_scry=$1 kb=$2 t_own=$3
    printf '  scry     %8.3f s  its own parse time; whole run %.3f s  %d KB' \
      "$t_own" "$t_scry" "$kb"
    [ "$b" = mesh2 ] && [ "$kb" -gt 0 ] &&
      printf '  (%d bytes per triangle)' "$((kb * 1024 / $(cat "$tmp/mesh2.count")))"
    echo
  else
    t_scry=
    echo "  scry     failed:"
    sed 's/^/    /' "$tmp/out.log" | head -5
  fi
  if $have_pov; then
    if t_pov=$(pov_parse_time "$file"); then
      printf '  POV-Ray  %8.3f s  (its parse time)\n' "$t_pov"
      [ -n "$t_scry" ] &&
        printf '  ratio    %8.2f  (POV-Ray parse time / scry parse time); %.2f by scry'"'"'s whole run\n' \
          "$(echo "$t_pov / $t_own" | bc -l)" "$(echo "$t_pov / $t_scry" | bc -l)"
    else
      echo "  POV-Ray  failed:"
      sed 's/^/    /' "$tmp/pov.log" | tail -5
    fi
  fi
done
