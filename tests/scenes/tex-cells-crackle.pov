// scry-test: +W320 +H240
// The patterns of one random point or value per unit cell: crackle (and
// its form, metric, offset and solid), cells, and facets and crackle as
// normals, compared pixel for pixel: the cells' random numbers are
// POV-Ray's (its hash and its sequence, the Mersenne Twister).
#version 3.7;
#include "tex-grid.inc"
#default { finish { ambient 0.1 diffuse 0.8 phong 0.4 phong_size 20 } }
light_source { <-6, 8, -10> rgb 1 }
#declare P = pigment { rgb <0.9, 0.8, 0.6> }
object { Tile pigment { crackle color_map { [0 rgb 0] [0.05 rgb 0] [0.2 rgb <1, 0.4, 0.2>] [1 rgb 1] } scale 0.12 } finish { ambient 1 diffuse 0 phong 0 } At(0, 0) }
object { Tile pigment { crackle form <1, 0, 0> metric 1 offset 0.2 solid scale 0.12 } finish { ambient 1 diffuse 0 phong 0 } At(1, 0) }
object { Tile pigment { cells scale 0.1 } finish { ambient 1 diffuse 0 phong 0 } At(2, 0) }
object { Tile pigment { crackle form <-1, 1, 0> metric 3 scale 0.15 color_map { [0 rgb <0.1, 0.2, 0.4>] [0.3 rgb 1] } } finish { ambient 1 diffuse 0 phong 0 } At(3, 0) }
object { Tile pigment { P } normal { facets scale 0.1 } At(0, 1) }
object { Tile pigment { P } normal { facets coords 0.5 size 0.3 scale 0.2 } At(1, 1) }
object { Tile pigment { P } normal { crackle 1 scale 0.12 } At(2, 1) }
object { Tile pigment { P } normal { crackle 0.8 turbulence 0.3 scale 0.2 } At(3, 1) }
