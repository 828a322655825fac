#!/bin/sh
# Measures POV-Ray's table of noise numbers and writes it as C
# (src/texture/noise_table.c).
#
# POV-Ray's vector noise (vturbulence of one octave) at a lattice point is
# half of three table entries: those the point's hash starts at, plus 4
# and plus 8.  scry's hash is POV-Ray's, so for each of the 256 starting
# entries this picks a lattice point that starts there (noise_lattice_entry,
# from the built tree) and reads POV-Ray's vector noise at it: that gives
# entries 0..263.  Entries 264..266 are read only as gradients (of the
# last start's third component), so they are solved for from the noise
# half-way to a neighbouring lattice point along x, y and z; the table's
# entries all have six significant digits, which the solved ones are
# rounded to (the solution is checked to be that close).  POV-Ray prints
# each value to 17 digits, which reads back as the same double.
#
# usage: tests/tools/noise-table.sh > src/texture/noise_table.c
# (needs the tree built (make) and povray)
set -e
top=$(cd "$(dirname "$0")/../.." && pwd)
[ -f "$top/libscry.a" ] || { echo "noise-table.sh: build the tree first (make)" >&2; exit 2; }
command -v povray >/dev/null || { echo "noise-table.sh: needs povray" >&2; exit 2; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/t.c" <<'C'
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "texture/noise.h"

/* the lattice point <x, 0, 0> (0 <= x < 4096) that starts at entry e */
static int start_of(int e) {
  for (int x = 0; x < 4096; x++)
    if (noise_lattice_entry(x, 0, 0) == e) return x;
  return -1;
}

/* along axis a from <x0, 0, 0>: a neighbour whose entry is at most max */
static int neighbour_at(int a, int max, int *x0) {
  for (int x = 0; x < 4096; x++) {
    if (noise_lattice_entry(x, 0, 0) != 255) continue;
    int p[3] = {x, 0, 0};
    p[a]++;
    if (noise_lattice_entry(p[0], p[1], p[2]) <= max) {
      *x0 = x;
      return noise_lattice_entry(p[0], p[1], p[2]);
    }
  }
  return -1;
}

int main(int argc, char **argv) {
  if (argc > 1 && strcmp(argv[1], "scene") == 0) {
    printf("#version 3.7;\n");
    for (int e = 0; e < 256; e++)
      printf("#debug concat(\"L %d \", vstr(3, vturbulence(2, 0.5, 1, <%d, 0, 0>),"
             " \" \", 0, 17), \"\\n\")\n", e, start_of(e));
    for (int a = 0; a < 3; a++) {
      int x0;
      int e1 = neighbour_at(a, 252, &x0);
      if (e1 < 0) return 1;
      printf("#debug concat(\"H %d %d \", vstr(3, vturbulence(2, 0.5, 1, <%g, %g, %g>),"
             " \" \", 0, 17), \"\\n\")\n", a, e1, x0 + (a == 0 ? 0.5 : 0),
             a == 1 ? 0.5 : 0.0, a == 2 ? 0.5 : 0.0);
    }
    return 0;
  }
  /* the table from POV-Ray's output */
  double r[NOISE_TABLE_SIZE];
  int have[NOISE_TABLE_SIZE] = {0};
  char line[512];
  double half[3][4];
  int e1s[3];
  while (fgets(line, sizeof line, stdin)) {
    int e, a, e1;
    double v[3];
    if (sscanf(line, "L %d %lf %lf %lf", &e, &v[0], &v[1], &v[2]) == 4) {
      for (int k = 0; k < 3; k++) r[e + 4 * k] = 2 * v[k], have[e + 4 * k] = 1;
    } else if (sscanf(line, "H %d %d %lf %lf %lf", &a, &e1, &v[0], &v[1], &v[2]) == 5) {
      e1s[a] = e1;
      half[a][0] = v[2];
    }
  }
  for (int i = 0; i < 264; i++)
    if (!have[i]) { fprintf(stderr, "noise-table: entry %d not measured\n", i); return 1; }
  /* the third component half-way along axis a: weights 1/2 each, the
     start (entry 255) at offset +1/2, the neighbour at -1/2 */
  for (int a = 0; a < 3; a++) {
    int e1 = e1s[a];
    double known = 0.5 * (r[263] * 0.5) + 0.5 * (r[e1 + 8] * 0.5 - 0.5 * r[e1 + 9 + a]);
    double x = (half[a][0] - known) / 0.25;
    char buf[64];
    snprintf(buf, sizeof buf, "%.6g", x);
    double rounded = atof(buf);
    if (fabs(rounded - x) > 1e-9) { fprintf(stderr, "noise-table: entry %d solved as %.17g\n", 264 + a, x); return 1; }
    r[264 + a] = rounded;
  }
  for (int i = 0; i < NOISE_TABLE_SIZE; i++) {
    /* the shortest decimal that reads back as the same double */
    char buf[64];
    for (int p = 1; p <= 17; p++) {
      snprintf(buf, sizeof buf, "%.*g", p, r[i]);
      if (atof(buf) == r[i]) break;
    }
    printf("%s%s%s", i % 6 ? " " : "    ", buf, i + 1 < NOISE_TABLE_SIZE ? "," : "");
    if (i % 6 == 5 || i + 1 == NOISE_TABLE_SIZE) printf("\n");
  }
  return 0;
}
C
${CC:-gcc} -std=c11 -O2 -D_GNU_SOURCE -I"$top/src" -I"$top" -o "$dir/t" "$dir/t.c" "$top/libscry.a" -lm -lpthread
"$dir/t" scene > "$dir/n.pov"
(cd "$dir" && povray -D +W1 +H1 -GR -GS -GW +GDn.txt -F +In.pov >/dev/null 2>&1)
version=$(povray --version 2>&1 | sed -n 's/^POV-Ray \([0-9][0-9.]*[0-9]\).*/\1/p' | head -1)
cat <<EOF
/* POV-Ray's table of noise numbers, measured with POV-Ray $version by
 * tests/tools/noise-table.sh (do not edit; run it again). */
#include "texture/noise.h"

// clang-format off
const double noise_pov_table[NOISE_TABLE_SIZE] = {
EOF
"$dir/t" table < "$dir/n.txt"
echo "};"
echo "// clang-format on"
