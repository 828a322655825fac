// scry-test: +W320 +H240
// intersection, difference, merge of glass, clipped_by, bounded_by, inverse, a clipped union.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.5, 0> right x*4/3 angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { rgb 0.7 } }
intersection { box { -1, 1 } sphere { 0, 1.35 } pigment { rgb <1,0.3,0.2> } translate <-3.5, 0, 0> }
difference { box { -1, 1 } sphere { 0, 1.3 pigment { rgb <0.2,1,0.2> } } cylinder { -2*x, 2*x, 0.5 } pigment { rgb <0.3,0.5,1> } translate <-1, 0, 0> rotate y*20 }
merge { sphere { <-0.5,0,0>, 0.8 } sphere { <0.5,0,0>, 0.8 } pigment { rgbf <1,1,1,0.9> } interior { ior 1.5 } translate <1.8, 0, -1> }
sphere { 0, 1 clipped_by { plane { y, 0.3 } } pigment { rgb <1,1,0.3> } translate <3.8,0,0> }
sphere { 0, 0.7 pigment { rgb <1,0.5,1> } bounded_by { box { -0.7, 0.7 } } translate <0, 2.4, 1> }
difference { plane { y, 0 } sphere { <0.5,0,0>, 0.6 } inverse pigment { rgb 1 } clipped_by { box { -1, 1 } } scale 0.6 translate <1.7, 2.2, 1> }
union { sphere { 0, 0.5 } sphere { x, 0.5 } clipped_by { plane { -x, -0.5 } } pigment { rgb <0.5,1,1> } translate <-2, 2.3, 1> }
