#!/bin/sh
# Measures POV-Ray's wave centres for the ripples and waves patterns and
# writes them as C (src/texture/wave_centres.c).
#
# POV-Ray places centre i at the unit vector of its vector noise at <i, 0, 0>.
# vturbulence of one octave is that vector noise, so POV-Ray's own #debug
# output gives the centres (checked: ripples' value at a point computed from
# these centres equals POV-Ray's pattern function to 12 digits).  The values
# are printed to 17 digits and written back in their shortest exact form.
#
# usage: tests/tools/wave-centres.sh > src/texture/wave_centres.c
set -e
n=256
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/w.pov" <<POV
#version 3.7;
#for (I, 0, $n - 1)
  #declare V = vturbulence(2, 0.5, 1, <I, 0, 0>);
  #debug concat(vstr(3, V, " ", 0, 17), "\n")
#end
POV
(cd "$dir" && povray -D +W1 +H1 -GR -GS -GW +GDw.txt -F +Iw.pov >/dev/null 2>&1)
version=$(povray --version 2>&1 | sed -n 's/^POV-Ray \([0-9][0-9.]*[0-9]\).*/\1/p' | head -1)
cat <<C
/* POV-Ray's wave centres for ripples and waves, before normalising: its
 * vector noise at <i, 0, 0> for i = 0..$((n - 1)), measured with POV-Ray $version
 * by tests/tools/wave-centres.sh (do not edit; run it again). */
#include "texture/noise.h"

const double noise_pov_wave_centres[NOISE_WAVES_MAX][3] = {
C
awk '
# the shortest decimal that reads back as the same double
function shortest(v,   p, s) {
  for (p = 1; p < 17; p++) {
    s = sprintf("%.*g", p, v)
    if (sprintf("%.17g", s + 0) == sprintf("%.17g", v + 0)) return s
  }
  return sprintf("%.17g", v)
}
{ printf "    {%s, %s, %s},\n", shortest($1), shortest($2), shortest($3) }
' "$dir/w.txt"
echo "};"
