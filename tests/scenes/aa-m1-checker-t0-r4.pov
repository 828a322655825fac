// scry-test: +W120 +H90 +A0.0 +R4 -J
// Method 1, threshold 0 (every pixel resampled), depth 4 (4x4 samples and
// the centre): the checkerboard of small boxes with two spheres on it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <-0.43, 1.1, -2.7> look_at <0.13, 0.2, 1.5> right x*4/3 }
light_source { <3, 7, -4> color rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -0.2 pigment { rgb <0.02, 0.02, 0.02> } }
#for (I, -8, 7)
  #for (J, -2, 16)
    box { <I*0.3 + 0.01, -0.05, J*0.3 + 0.01>, <I*0.3 + 0.29, 0, J*0.3 + 0.29>
      #if (mod(I + J + 100, 2) = 0) pigment { rgb <1, 0.9, 0.7> } #else pigment { rgb <0.6, 0.05, 0.05> } #end }
  #end
#end
sphere { <-0.4, 0.35, 0.9>, 0.35 pigment { rgb <0.1, 0.6, 0.2> } finish { phong 0.6 } }
sphere { <0.55, 0.2, 0.3>, 0.2 pigment { rgb 1 } finish { phong 0.9 phong_size 120 } }
