// scry-test: +W160 +H120
// A light with a negative colour darkens what it lights, shadows included.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0, 0> }
light_source { <0, 5, -5> color rgb 1 }
light_source { <2, 2, -2> color rgb -0.5 }
plane { y, 0 pigment { rgb 0.7 } }
