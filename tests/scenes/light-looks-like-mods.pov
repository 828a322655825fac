// scry-test: +W160 +H120
// Modifiers after a looks_like object, and on a copy of a declared light,
// inside a union that is moved afterwards: their textures outlive the
// statement (they once stayed in the parser's per-statement memory).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -6> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> rgb 0.6 }
plane { y, -0.5 pigment { checker rgb 0.3 rgb 0.7 } }
#declare L1 = light_source { <0, 0, 0> rgb 0.4 looks_like { sphere { 0, 0.3 } } }
union {
  light_source {
    <0, 0, 0> rgb 0.5
    looks_like { sphere { 0, 0.4 } pigment { rgb <1, 0.3, 0.2> } finish { ambient 0.8 } }
  }
  sphere { <1, 0, 0>, 0.3 pigment { rgb <0.2, 0.9, 0.9> } }
  translate <-1, 0.8, 0>
}
union {
  light_source { L1 pigment { rgb <0.3, 0.4, 1> } finish { ambient 1 } }
  box { <-0.2, -0.2, -0.2>, <0.2, 0.2, 0.2> pigment { rgb <1, 1, 0.3> } translate <0, -0.5, 0> }
  rotate 20*y
  translate <1.2, 0.6, 0>
}
