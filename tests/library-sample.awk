# Writes a sample scene for tests/library-palette.txt's names (scry's own
# test tooling; see tests/library-gen.py and tests/library.tap).
#   awk -v pass=black|white [-v only=NAME] -f tests/library-sample.awk tests/library-palette.txt
# Without only: a grid, COLS names a row, each on a unit square facing
# the camera (the pattern's x-z plane, as on a table top), lit at 45
# degrees so that highlights stay out of the picture; pass=white puts a
# glowing white plane behind the squares (what shows through a texture
# is its transmitted part), pass=black has only the black background.
# With only=NAME (a sky_sphere or object): that one, seen from the origin
# looking 45 degrees up.  Render the grid at +W(COLS*T) +H(rows*T).
BEGIN { COLS = 16; n = 0 }
/^#/ || NF < 3 { next }
{ file[$1] = 1; name[n] = $2; kind[n] = $3; sub(/:.*/, "", kind[n]); n++ }
END {
  print "#version 3.7;"
  print "#include \"colors.inc\""
  for (f in file) printf "#include \"%s.inc\"\n", f
  print "global_settings { assumed_gamma 1.0 max_trace_level 5 }"
  print "background { rgb 0 }"
  if (only != "") {
    print "camera { location 0 look_at <0, 1, 1> angle 90 }"
    print "light_source { <1000, 1000, -1000> rgb 1 }"
    for (i = 0; i < n; i++) if (name[i] == only) {
      if (kind[i] == "sky_sphere") printf "sky_sphere { %s }\n", only
      else printf "object { %s }\n", only
    }
    exit
  }
  rows = 0; m = 0
  for (i = 0; i < n; i++) if (kind[i] != "sky_sphere" && kind[i] != "object") { rows = int(m / COLS) + 1; m++ }
  printf "camera { orthographic location <%g, %g, -10> look_at <%g, %g, 0> right %d * x up %d * y }\n", COLS / 2, -rows / 2, COLS / 2, -rows / 2, COLS, rows
  print "light_source { <0, 100000, -100000> rgb 1 }"
  if (pass == "white") print "plane { z, 0.5 pigment { rgb 1 } finish { ambient 1 diffuse 0 } no_shadow }"
  m = 0
  for (i = 0; i < n; i++) {
    k = kind[i]
    if (k == "sky_sphere" || k == "object") continue
    if (k == "texture") t = "texture { " name[i] " }"
    else if (k == "pigment") t = "pigment { " name[i] " }"
    else if (k == "color_map") t = "pigment { gradient x color_map { " name[i] " } }"
    else continue
    # The square lies in the x-z plane at the origin, textured there, and
    # is turned to face the camera (-z) and moved to its place.
    printf "polygon { 5, <0, 0, 0>, <1, 0, 0>, <1, 0, 1>, <0, 0, 1>, <0, 0, 0> %s rotate -90 * x translate <%d, %d, 0> } // %s\n", t, m % COLS, -int(m / COLS) - 1, name[i]
    m++
  }
}
