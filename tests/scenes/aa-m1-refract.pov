// scry-test: +W160 +H120 +A0.1 -J
// Method 1, threshold 0.1, on refraction: a glass sphere and a glass box
// (ior 1.5) over the checkerboard of small boxes, which they shrink and
// invert into detail finer than the pixels.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0.33, 3.1, -4.6> look_at <0.1, 0.4, 0.2> right x*4/3 }
light_source { <-3, 10, -5> color rgb 1 }
background { rgb <0.3, 0.3, 0.4> }
plane { y, -0.2 pigment { rgb 0.2 } }
#for (I, -9, 8)
  #for (J, -6, 9)
    box { <I*0.3 + 0.01, -0.1, J*0.3 + 0.01>, <I*0.3 + 0.29, 0, J*0.3 + 0.29>
      #if (mod(I + J + 100, 2) = 0) pigment { rgb 0.9 } #else pigment { rgb <0.1, 0.1, 0.35> } #end }
  #end
#end
sphere { <0.35, 0.9, 0.1>, 0.9 pigment { rgbf <1, 1, 1, 0.92> }
  finish { ambient 0 diffuse 0.05 phong 0.8 phong_size 80 } interior { ior 1.5 } }
box { <-0.4, 0.01, -0.4>, <0.4, 0.6, 0.4> rotate y*33 translate <-1.6, 0, -0.3>
  pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { ambient 0 diffuse 0.05 } interior { ior 1.5 } }
