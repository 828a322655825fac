// scry-test: +W160 +H120 +A0.1 +R2 -J
// Method 1, threshold 0.1, depth 2 (2x2 samples): a checkerboard of 600
// small boxes with gaps receding to the horizon, finer than the pixels
// far away.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.37, 1.3, -3.1> look_at <0.21, 0.1, 2> right x*4/3 }
light_source { <-2, 8, -4> color rgb 1 }
background { rgb <0.5, 0.6, 0.8> }
plane { y, -0.2 pigment { rgb <0.1, 0.05, 0.02> } }
#for (I, -10, 9)
  #for (J, -3, 26)
    box { <I*0.25 + 0.005, -0.05, J*0.25 + 0.005>, <I*0.25 + 0.245, 0, J*0.25 + 0.245>
      #if (mod(I + J + 100, 2) = 0) pigment { rgb 0.95 } #else pigment { rgb <0.05, 0.05, 0.3> } #end }
  #end
#end
