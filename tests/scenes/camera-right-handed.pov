// scry-test: +W160 +H120
// Right-handed camera: right -x*4/3 mirrors the image left to right
// (red sphere at +x appears on the left).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> right -x*4/3 }
light_source { <-4, 8, -5> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
sphere { <1.5, 1, 0>, 1 pigment { rgb <1, 0.2, 0.2> } }
box { <-2.5, 0, -0.5>, <-1, 1.5, 1> pigment { rgb <0.2, 0.4, 1> } }
