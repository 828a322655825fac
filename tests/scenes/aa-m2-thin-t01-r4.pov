// scry-test: +W160 +H120 +A0.1 +AM2 +R4 -J
// Method 2, threshold 0.1, depth 4 (three subdivisions): wires and slats
// thinner than a pixel, found only where corner samples differ.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 0.4, -6> look_at <0.1, 0.2, 0> right x*4/3 }
light_source { <3, 6, -8> color rgb 1 }
background { rgb <0.05, 0.08, 0.12> }
#for (I, 0, 11)
  cylinder { <-3, -1.6 + I*0.3, 0>, <3, -1.35 + I*0.31, 0.4>, 0.004 + I*0.004
    pigment { rgb <1, 0.95, 0.8> } finish { ambient 0.6 diffuse 0.4 } }
#end
#for (I, 0, 9)
  box { <-2.4 + I*0.5, -2, 0.6>, <-2.4 + I*0.5 + 0.006 + I*0.003, 2, 0.7>
    rotate z*(4 + I) pigment { rgb <0.2, 1, 0.3> } finish { ambient 0.5 } }
#end
