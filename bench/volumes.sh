#!/bin/sh
# Benchmark: the objects' own bounding volumes (src/accel/bound.c), on
# scenes where the world box of each object is loose: rotated boxes,
# cylinders at every angle (rotated ones and ones between two points),
# ellipsoids (spheres scaled and rotated), and a molecule of spheres and
# bonds.  Each scene is rendered by scry with its volumes (the default),
# by scry with --aabb-only (every object bounded by its box alone, as
# before) and, when it is installed, by POV-Ray 3.7 (+WT2), in the same
# run: median wall times of RUNS runs, the ratios, whether scry's two
# images are identical (they must be), and scry's count of volume tests
# and of the exact tests they spared.  Writes bench/results/volumes.txt.
#
#   bench/volumes.sh [SCRY]        default SCRY: src/scry
#   RUNS=5 N=4000 W=960 H=720 bench/volumes.sh
#
# Absolute times on a shared machine are noise; the ratios, measured
# side by side, are the result.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
scry=${1:-$top/src/scry}
runs=${RUNS:-5}
n=${N:-4000}
w=${W:-960}
h=${H:-720}
out=$top/bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
[ -x /usr/bin/time ] || { echo "volumes.sh: needs GNU time (/usr/bin/time)" >&2; exit 2; }

# One scene of kind $1 with n objects, scattered by a fixed linear
# congruential generator (the same file on every run and machine).
gen() {
  awk -v n="$n" -v kind="$1" '
  function u() { s = (s * 1103515245 + 12345) % 2147483648; return s / 2147483648 }
  function pos() { return sprintf("<%.4f, %.4f, %.4f>", (u() - 0.5) * side, (u() - 0.5) * side, (u() - 0.5) * side) }
  function col() { c = u(); return sprintf("pigment { rgb <%.3f, %.3f, 0.6> } finish { phong 0.4 }", 0.3 + 0.7 * c, 1 - 0.7 * c) }
  function rot() { return sprintf("rotate <%.1f, %.1f, %.1f>", 360 * u(), 360 * u(), 360 * u()) }
  BEGIN {
    s = 12345
    side = 3.2 * exp(log(n) / 3)
    print "#version 3.7;"
    print "global_settings { assumed_gamma 1.0 }"
    printf "camera { location <0, %.3f, %.3f> look_at <0, 0, 0> right x*4/3 angle 50 }\n", 0.5 * side, -1.5 * side
    printf "light_source { <%.3f, %.3f, %.3f> color rgb 1 }\n", -side, 2 * side, -1.5 * side
    printf "plane { y, %.3f pigment { rgb 0.7 } }\n", -side / 2 - 1
    if (kind == "molecule") {
      # a random walk of atoms one bond apart, bonded to the one before
      x = 0; y = 0; z = 0
      for (i = 0; i < n / 2; i++) {
        do { dx = 2 * u() - 1; dy = 2 * u() - 1; dz = 2 * u() - 1; l = dx * dx + dy * dy + dz * dz } while (l > 1 || l < 0.1)
        l = 1.1 / sqrt(l); nx = x + dx * l; ny = y + dy * l; nz = z + dz * l
        if (nx * nx + ny * ny + nz * nz > side * side / 4) { nx = x - dx * l; ny = y - dy * l; nz = z - dz * l }
        printf "sphere { <%.4f, %.4f, %.4f>, %.3f %s }\n", nx, ny, nz, 0.25 + 0.15 * u(), col()
        if (i) printf "cylinder { <%.4f, %.4f, %.4f>, <%.4f, %.4f, %.4f>, 0.08 pigment { rgb 0.8 } }\n", x, y, z, nx, ny, nz
        x = nx; y = ny; z = nz
      }
      exit
    }
    for (i = 0; i < n; i++) {
      r = 0.3 + 0.4 * u()
      if (kind == "boxes")
        printf "box { <%.3f, %.3f, %.3f>, <%.3f, %.3f, %.3f> %s %s translate %s }\n", -r, -r / 3, -r / 5, r, r / 3, r / 5, col(), rot(), pos()
      else if (kind == "cylinders" && i % 2 == 0)
        printf "cylinder { <0, %.3f, 0>, <0, %.3f, 0>, %.3f %s %s translate %s }\n", -2 * r, 2 * r, r / 6, col(), rot(), pos()
      else if (kind == "cylinders")
        printf "cylinder { %s, %s, %.3f %s }\n", p = pos(), sprintf("%s + <%.3f, %.3f, %.3f>", p, (u() - 0.5) * 6 * r, (u() - 0.5) * 6 * r, (u() - 0.5) * 6 * r), r / 6, col()
      else
        printf "sphere { 0, 1 scale <%.3f, %.3f, %.3f> %s %s translate %s }\n", r, r / 2.5, r / 4, col(), rot(), pos()
    }
  }' > "$tmp/$1.pov"
}

# Appends the wall time of a command and the processor time of all its
# threads, in seconds, to the files $1 and $1.cpu.  The processor time
# is the steadier measure on a machine shared with others.
time_to() {
  file=$1
  shift
  /usr/bin/time -f '%e %U %S' -o "$tmp/time" "$@" > "$tmp/out.log" 2>&1 ||
    { cat "$tmp/out.log" >&2; exit 1; }
  awk '{ print $1 }' "$tmp/time" >> "$file"
  awk '{ print $2 + $3 }' "$tmp/time" >> "$file.cpu"
}

median() {
  sort -n "$1" | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }'
}

{
  echo "scenes of $n objects (molecule: $((n / 2)) atoms and their bonds), ${w}x${h}, 2 threads, no anti-aliasing, median of $runs runs"
  echo "wall-clock seconds (volumes: scry as it is, aabb-only: scry --aabb-only), then scry's processor seconds"
  printf '%-10s %8s %9s %8s %8s %8s | %8s %9s %8s  %s\n' scene volumes aabb-only POV-Ray aabb/vol pov/vol \
    "cpu vol" "cpu aabb" aabb/vol "volume tests, exact tests spared"
  for kind in boxes cylinders ellipsoids molecule; do
    gen "$kind"
    f="$tmp/$kind.pov"
    # the three interleaved, so that a busy spell of the machine falls
    # on all of them alike
    rm -f "$tmp"/t_*
    for i in $(seq "$runs"); do
      time_to "$tmp/t_vol" "$scry" --quiet +W"$w" +H"$h" +WT2 +O"$tmp/vol.png" "$f"
      time_to "$tmp/t_box" "$scry" --quiet --aabb-only +W"$w" +H"$h" +WT2 +O"$tmp/box.png" "$f"
      if command -v povray > /dev/null; then
        time_to "$tmp/t_pov" povray -D -V +W"$w" +H"$h" +WT2 +FN +O"$tmp/pov.png" "$f"
      fi
    done
    t_vol=$(median "$tmp/t_vol")
    t_box=$(median "$tmp/t_box")
    c_vol=$(median "$tmp/t_vol.cpu")
    c_box=$(median "$tmp/t_box.cpu")
    if [ -f "$tmp/t_pov" ]; then
      t_pov=$(median "$tmp/t_pov")
      r_pov=$(echo "$t_pov / $t_vol" | bc -l)
    else
      t_pov=0 r_pov=0
    fi
    "$scry" --quiet --stats +W"$w" +H"$h" +WT2 +O"$tmp/vol.png" "$f" > "$tmp/stats" 2>&1
    vt=$(awk '/^  Object bound/ { print $3 ", " $4 }' "$tmp/stats")
    printf '%-10s %8.2f %9.2f %8.2f %8.2f %8.2f | %8.2f %9.2f %8.2f  %s\n' "$kind" "$t_vol" "$t_box" "$t_pov" \
      "$(echo "$t_box / $t_vol" | bc -l)" "$r_pov" "$c_vol" "$c_box" \
      "$(echo "$c_box / $c_vol" | bc -l)" "${vt:-none}"
    if [ -x "$top/tests/tools/scry-compare" ]; then
      "$top/tests/tools/scry-compare" --tolerance 0 --min-share 1 "$tmp/vol.png" "$tmp/box.png" > /dev/null 2>&1 ||
        echo "           ($kind: the images with and without volumes differ)"
    else
      cmp -s "$tmp/vol.png" "$tmp/box.png" || echo "           ($kind: the images with and without volumes differ)"
    fi
  done
  echo "aabb/vol above 1: the volumes make scry faster; pov/vol above 1: scry is faster than POV-Ray"
} | tee "$out/volumes.txt"
