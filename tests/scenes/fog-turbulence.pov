// scry-test: +W240 +H180
// Fog turbulence (a constant and a ground fog): the fogged width thinned
// by the turbulence at the middle of each path, as POV-Ray does, compared
// pixel for pixel: scry's noise is POV-Ray's.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.5, 10> }
light_source { <3, 10, -4> color rgb 1 }
background { rgb <0.3, 0.4, 0.8> }
plane { y, 0 pigment { rgb <0.4, 0.35, 0.3> } }
#for (I, 0, 8) sphere { <-6 + I * 1.5, 1, 4 + I * 3>, 1 pigment { rgb <1, 0.4, 0.2> } } #end
fog { distance 40 color rgb <0.8, 0.8, 0.85> turbulence 0.3 turb_depth 0.6 octaves 5 }
fog { fog_type 2 distance 12 color rgb 0.9 fog_offset 0.2 fog_alt 0.5 turbulence <0.5, 0.2, 0.5> }
