// scry-test: +W160 +H120
// Nested unions with transforms: a texture on the outer union is
// applied to children without their own texture; a textured child
// keeps its texture; transforms compose inner to outer.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> right x*4/3 }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
union {
  sphere { <-1.5, 0, 0>, 0.6 }
  union {
    box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> rotate y*45 }
    sphere { <0, 0.9, 0>, 0.4 pigment { rgb <0.2, 0.9, 0.3> } }
    translate x*0.2
    rotate z*-20
  }
  sphere { <1.5, 0, 0>, 0.6 texture { pigment { rgb <0.3, 0.4, 1> } finish { phong 1 } } }
  texture { pigment { rgb <1, 0.5, 0.2> } finish { phong 0.6 phong_size 30 } }
  scale 1.2
  translate y*0.8
}
