// scry-test: +W160 +H120 +A0.3 +R2 -J
// Method 1 with assumed_gamma 2.2: POV-Ray decodes the working colours
// to linear light before encoding them with the anti-aliasing gamma
// (2.5) to compare them, so dark detail is resampled as with gamma 1.
global_settings { assumed_gamma 2.2 }
camera { location <0.2, 0.9, -4> look_at <0.05, 0.4, 0> right x*4/3 }
light_source { <-3, 6, -5> color rgb 1 }
background { rgb <0.05, 0.05, 0.08> }
plane { y, 0 pigment { rgb 0.3 } }
#for (I, 0, 14)
  cylinder { <-2.2 + I*0.3, 0, 0.5>, <-2.0 + I*0.3, 1.6, 0.6>, 0.008
    pigment { rgb <0.1 + I*0.05, 0.12, 0.1> } finish { ambient 0.3 } }
#end
sphere { <0.9, 0.5, -0.6>, 0.5 pigment { rgb <0.15, 0.1, 0.3> } finish { phong 0.3 } }
