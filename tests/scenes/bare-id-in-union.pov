// scry-test: +W160 +H120
// A bare object identifier inside a union is an object, as POV-Ray reads it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 1, 0> }
light_source { <-4, 8, -6> color rgb 1 }
#declare S = sphere { <0,1,0>, 1 pigment { rgb <0.9,0.3,0.2> } }
union { S translate x*0.5 }
