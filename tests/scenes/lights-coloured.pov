// scry-test: +W160 +H120
// Three point lights of different colours (red, green, blue) from
// different sides: additive diffuse light and three coloured shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> right x*4/3 }
light_source { <-6, 6, -3> color rgb <1, 0, 0> }
light_source { <0, 8, -6> color rgb <0, 0.9, 0> }
light_source { <6, 5, -2> colour red 0.1 green 0.2 blue 1 }
sphere { <0, 1, 0>, 1 pigment { rgb 1 } }
plane { y, 0 pigment { color rgb 0.9 } }
