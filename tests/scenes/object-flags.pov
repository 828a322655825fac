// scry-test: +W320 +H240
// no_image, no_reflection, no_shadow and double_illuminate.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> right x*4/3 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, -1 pigment { rgb 0.7 } finish { reflection 0.3 } }
sphere { <-1.5, 0, 0>, 0.8 pigment { rgb <1,0.3,0.2> } no_image }
sphere { <0, 0, 0>, 0.8 pigment { rgb <0.3,1,0.2> } no_reflection }
sphere { <1.5, 0, 0>, 0.8 pigment { rgb <0.3,0.3,1> } no_shadow }
box { <-3, -1, 2>, <3, 3, 2.1> pigment { rgb 1 } finish { reflection 0.5 } }
disc { <0, 2, 0>, <0, -1, 0.3>, 0.8 pigment { rgb <1, 1, 0> } double_illuminate }
