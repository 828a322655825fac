// scry-test: +W160 +H120 +A0.3 +AM2 +R1 -J
// Method 2 at depth 1: no subdivision at all, each pixel is the mean of
// its four corner samples (a half-pixel box blur of the corner image).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 1.5, -4> look_at <0.1, 0.4, 0> right x*4/3 }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, 0 pigment { rgb 0.6 } }
sphere { <-0.9, 0.6, 0.2>, 0.6 pigment { rgb <1, 0.3, 0.1> } finish { phong 0.7 } }
cylinder { <0.4, 0, 0.3>, <0.9, 1.4, 0.5>, 0.03 pigment { rgb <0.2, 0.4, 1> } }
cone { <1.4, 0, -0.4>, 0.4, <1.35, 0.9, -0.3>, 0 pigment { rgb <0.9, 0.9, 0.1> } }
