// scry-test: +W160 +H120 +A0.0 +R1 -J
// Method 1, threshold 0, depth 1: every pixel is resampled with one
// sample at its centre, so the image is the one-sample image (and POV-Ray
// traces twice as many rays).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 1.5, -4> look_at <0.1, 0.4, 0> right x*4/3 }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, 0 pigment { rgb 0.6 } }
sphere { <-0.9, 0.6, 0.2>, 0.6 pigment { rgb <1, 0.3, 0.1> } finish { phong 0.7 } }
cylinder { <0.4, 0, 0.3>, <0.9, 1.4, 0.5>, 0.12 pigment { rgb <0.2, 0.4, 1> } }
cone { <1.4, 0, -0.4>, 0.4, <1.35, 0.9, -0.3>, 0 pigment { rgb <0.9, 0.9, 0.1> } }
