// scry-test: +W160 +H120 +A0.1 +AM2 +R3 -J
// Method 2, threshold 0.1, depth 3, on reflection and refraction: a glass
// sphere, a mirror sphere and thin posts over a checkerboard of boxes.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0.45, 2.2, -4.4> look_at <0.15, 0.5, 0.2> right x*4/3 }
light_source { <-3, 9, -6> color rgb 1 }
background { rgb <0.3, 0.35, 0.5> }
plane { y, -0.2 pigment { rgb 0.15 } }
#for (I, -8, 7)
  #for (J, -6, 9)
    box { <I*0.35 + 0.01, -0.05, J*0.35 + 0.01>, <I*0.35 + 0.34, 0, J*0.35 + 0.34>
      #if (mod(I + J + 100, 2) = 0) pigment { rgb 0.9 } #else pigment { rgb <0.1, 0.3, 0.1> } #end }
  #end
#end
#for (I, 0, 7)
  cylinder { <-2.5 + I*0.7, 0, 2.4>, <-2.5 + I*0.7, 1.6, 2.4>, 0.025 pigment { rgb <1, 0.4, 0.2> } }
#end
sphere { <-0.8, 0.7, 0.2>, 0.7 pigment { rgbf <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.8 } interior { ior 1.5 } }
sphere { <1.0, 0.6, 0.6>, 0.6 pigment { rgb 0.05 } finish { reflection 0.85 } }
