// scry-test: +W160 +H120
// transmit without ior (default ior 1): light passes straight
// through undeviated; transmit and filter on boxes in front of
// coloured stripes, plus a transmitted shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> right x*4/3 }
light_source { <-2, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.8 } }
box { <-4, 0, 2>, <-2, 3, 2.2> pigment { rgb <1, 0.2, 0.2> } }
box { <-2, 0, 2>, <0, 3, 2.2> pigment { rgb <0.2, 1, 0.2> } }
box { <0, 0, 2>, <2, 3, 2.2> pigment { rgb <0.2, 0.2, 1> } }
box { <2, 0, 2>, <4, 3, 2.2> pigment { rgb <1, 1, 0.2> } }
sphere { <-1.2, 1.2, 0>, 1 pigment { rgbt <1, 1, 1, 0.7> } }
sphere { <1.2, 1.2, 0>, 1 pigment { color rgb <1, 0.5, 0> transmit 0.4 filter 0.4 } }
