// scry-test: +W160 +H120
// A shadowless light lights the objects but casts no shadow; a
// second, normal light casts the only shadow in the picture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.7, 0> right x*4/3 }
light_source { <5, 6, -4> color rgb <0.8, 0.8, 0.6> shadowless }
light_source { <-5, 7, -3> color rgb <0.5, 0.5, 0.7> }
sphere { <-1, 1, 0>, 1 pigment { rgb <0.2, 0.7, 0.3> } }
box { <0.6, 0, -0.5>, <1.8, 1.4, 0.7> pigment { rgb <0.7, 0.6, 0.2> } }
plane { y, 0 pigment { rgb 0.8 } }
