// scry-test: +W160 +H120
// Legacy opacity: no #version (so below 3.7) with a filtered and
// transmitting object; pre-3.7 scenes compute the surface's own
// share of colour differently (1 - filter*max(colour) - transmit).
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> right x*4/3 }
light_source { <-2, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.8 } }
box { <-4, 0, 2>, <-1, 3, 2.2> pigment { rgb <1, 0.2, 0.2> } }
box { <-1, 0, 2>, <1, 3, 2.2> pigment { rgb <0.2, 1, 0.2> } }
box { <1, 0, 2>, <4, 3, 2.2> pigment { rgb <0.2, 0.2, 1> } }
sphere { <-1.2, 1.2, 0>, 1 pigment { rgbf <0.3, 0.3, 0.9, 0.6> } }
sphere { <1.2, 1.2, 0>, 1 pigment { rgbft <1, 0.8, 0.2, 0.4, 0.3> } }
