// scry-test: +W160 +H120
// A lit diffuse scene under assumed_gamma 2.2: lighting is computed
// on gamma-encoded colours; two lights, a shadow, and mid-grey and
// coloured pigments show the difference from linear light.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> right x*4/3 }
light_source { <-4, 8, -5> color rgb <1, 0.9, 0.8> }
light_source { <5, 3, -3> color rgb <0.3, 0.3, 0.5> }
background { rgb <0.2, 0.3, 0.5> }
sphere { <-1.1, 1, 0>, 1 pigment { rgb 0.5 } }
sphere { <1.2, 0.7, -0.5>, 0.7 pigment { rgb <0.9, 0.3, 0.2> } finish { diffuse 0.9 } }
plane { y, 0 pigment { rgb <0.4, 0.6, 0.4> } }
