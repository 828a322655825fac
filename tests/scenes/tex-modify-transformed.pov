// scry-test: +W320 +H240 +L/usr/share/povray-3.7/include
// A texture identifier with transformations of its own, then changed: a
// pigment or normal block's transformations come after the texture's
// (POV-Ray transforms a texture's pigment and normal when the texture is
// transformed), a pigment or normal identifier given afterwards (a
// block's first item, or a bare identifier after the texture's, which
// POV-Ray takes before the blocks) is not under them, and a layered
// texture's block changes its top layer.  The
// floor is the case of POV-Ray's interior/ballbox1.pov: a layered stone
// texture from stones.inc turned by a pigment block.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "stones.inc"
camera { location <0, 3.2, -6.5> look_at <0, 0.6, 0> right x*4/3 angle 48 }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 3, -4> color rgb 0.35 }
plane { y, -0.5 texture { T_Stone1 pigment { octaves 3 rotate 90*z } } }

#declare T = texture {
  pigment { gradient x color_map { [0 rgb <0.9, 0.2, 0.1>] [0.5 rgb <1, 0.9, 0.2>]
                                   [1 rgb <0.1, 0.2, 0.9>] } }
  normal { bumps 0.6 scale 0.15 }
  finish { phong 0.4 }
  scale 0.6 translate 0.2*x rotate 20*z
}
#declare P = pigment { gradient y color_map { [0 rgb <0.1, 0.7, 0.2>] [1 rgb <0.8, 0.2, 0.8>] }
                       scale 0.5 }
#declare N = normal { wrinkles 0.8 scale 0.2 }

box { -0.5, 0.5 texture { T pigment { translate 0.3*x } } translate <-2.4, 0, 0> }
box { -0.5, 0.5 texture { T pigment { warp { turbulence 0.4 } scale 1.5 } }
      translate <-0.8, 0, 0> }
box { -0.5, 0.5 texture { T normal { N translate 0.4*y } } translate <0.8, 0, 0> }
box { -0.5, 0.5 texture { T pigment { P } normal { N } } translate <2.4, 0.07, 0> }
sphere { <0, 1.6, 0.6>, 0.6 texture { T_Stone1 pigment { scale 0.5 } } }
// identifiers after a texture identifier: not under its transformations
sphere { <-1.6, 1.5, 0.8>, 0.5 texture { T P N } }
