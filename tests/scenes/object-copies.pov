// scry-test: +W160 +H120
// object { Identifier modifiers }: a declared textured object copied
// with translate/scale/rotate, one copy re-textured, and a declared
// untextured object given different textures.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> right x*4/3 }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
#declare Thing = union {
  box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> }
  sphere { <0, 1.3, 0>, 0.35 }
  texture { pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.5 } }
}
#declare Bare = sphere { <0, 0.5, 0>, 0.5 };
#declare T = transform { rotate y*30 translate <-2.5, 0, 0> };
object { Thing transform { T } }
object { Thing scale 1.3 translate <0, 0, 1> }
object { Thing rotate z*-25 translate <2.5, 0.1, 0>
  texture { pigment { rgb <0.3, 0.6, 1> } } }
object { Bare translate <-1.2, 0, -2> pigment { rgb <1, 0.2, 0.2> } }
object { Bare scale 0.6 translate <1.2, 0, -2> pigment { rgb <0.2, 1, 0.2> } finish { ambient 0.5 } }
