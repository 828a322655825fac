// scry-test: +W160 +H120
// look_at straight down along the sky vector: the supplied right vector is kept.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 10, 0> look_at <0, 0, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
box { <1.5,0,0>,<2.5,1,1> pigment { rgb <0.2,0.4,0.9> } }
