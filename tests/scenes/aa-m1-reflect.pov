// scry-test: +W160 +H120 +A0.3 +R3 -J
// Method 1 on reflections: a mirror sphere and a mirror box reflect a
// checkerboard of small boxes and thin posts; the reflected detail is
// finer than the pixels.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0.6, 1.6, -4.3> look_at <0.2, 0.6, 0> right x*4/3 }
light_source { <-3, 8, -6> color rgb 1 }
background { rgb <0.3, 0.4, 0.6> }
plane { y, -0.2 pigment { rgb 0.1 } }
#for (I, -8, 7)
  #for (J, -6, 9)
    box { <I*0.35 + 0.01, -0.05, J*0.35 + 0.01>, <I*0.35 + 0.34, 0, J*0.35 + 0.34>
      #if (mod(I + J + 100, 2) = 0) pigment { rgb 0.9 } #else pigment { rgb <0.7, 0.1, 0.1> } #end }
  #end
#end
#for (I, 0, 7)
  cylinder { <-2.5 + I*0.7, 0, 2.7>, <-2.5 + I*0.7, 1.8, 2.7>, 0.02 pigment { rgb <1, 1, 0.2> } }
#end
sphere { <0.5, 0.8, 0.5>, 0.8 pigment { rgb 0.05 } finish { reflection 0.9 phong 0.5 } }
box { <-2.1, 0, -0.1>, <-0.9, 1.1, 0.05> rotate y*-25 pigment { rgb 0.1 } finish { reflection 0.8 } }
