// scry-test: +W160 +H120
// scry-compare: --tolerance 8 --min-share 0.99
// Focal blur, sharp on the red ball: POV-Ray's lens and focal plane, with
// 200 samples. POV-Ray places its samples at random (and may stop early on
// its confidence test), scry on a fixed spiral: the two agree in the mean,
// so the comparison allows 1% of pixels (edges out of focus) up to 8/255.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0, 0> right x*4/3 angle 50 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-1.5, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.6 } }
box { <0.8, 0, -0.8>, <2.4, 1.6, 0.8> pigment { rgb <0.3, 0.6, 1> } finish { specular 0.5 } }
cylinder { <0, 0, 2>, <0, 2.5, 2>, 0.3 pigment { rgb <0.4, 1, 0.4> } }
light_source { <3, 8, -6>, rgb 1 }
camera { location <0, 4, -9> look_at <0, 1, 0> right x*4/3 angle 50 aperture 0.6 blur_samples 200 focal_point <-1.5, 1, 0> }
