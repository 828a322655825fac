// scry-test: +W160 +H120 +A0.1 +AG1.0 -J
// Method 1, threshold 0.1, Antialias_Gamma 1 (+AG1.0): colours are
// compared in linear light, so differences in dark areas count for less
// and bright areas are resampled more than with the default 2.5.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -4.5> look_at <0.1, 0.5, 0> right x*4/3 }
light_source { <-3, 6, -5> color rgb 1 }
background { rgb 0.02 }
plane { y, 0 pigment { rgb 0.08 } }
#for (I, 0, 9)
  box { <-2.3 + I*0.5, 0, 0.2>, <-2.3 + I*0.5 + 0.03, 1.8, 0.25> rotate y*(I*4)
    pigment { rgb 0.05 + I*0.1 } }
#end
sphere { <0.4, 0.5, -0.8>, 0.5 pigment { rgb <0.95, 0.9, 0.8> } finish { phong 0.8 } }
sphere { <-1.2, 0.3, -1.2>, 0.3 pigment { rgb 0.03 } }
