// scry-test: +W160 +H120
// black_hole repeated, each hole moved by its turbulence (uncertainty):
// POV-Ray moves the hole of each repeat cell by the cell's three random
// numbers (its hash and its Mersenne Twister sequence, as for crackle)
// times the turbulence vector.  Compared pixel for pixel.
#version 3.7;
#include "tex-grid.inc"
#declare C = pigment { checker rgb 1, rgb <0.2, 0.3, 0.6> scale 0.1 }
object { Tile pigment { C warp { black_hole <0, 0, 0>, 0.5 falloff 3 strength 0.75 inverse repeat <0.8, 0.6, 0> turbulence <0.4, 0.2, 0> } } At(0, 0) }
object { Tile pigment { C warp { black_hole <0.15, 0.125, 0>, 0.4 falloff 7 strength 1 repeat <0.5, 0.5, 0> turbulence <0.25, 0.25, 0> inverse } } At(1, 0) }
object { Tile pigment { C warp { black_hole <0, 0, 0>, 0.3 strength 1.5 repeat <0.7, 0.7, 0.7> turbulence <0.3, 0.3, 0.3> } } At(2, 0) }
object { Tile pigment { C warp { black_hole <0.1, 0, 0>, 0.45 repeat <0.9, 0.9, 0> turbulence 0.5 } } At(3, 0) }
