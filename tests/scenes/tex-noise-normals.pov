// scry-test: +W320 +H240
// Noise normals: bumps, dents, wrinkles, ripples, waves (with their own
// normal formulas), granite, bozo and marble with turbulence as normals,
// and bump_size, compared pixel for pixel: scry's noise is POV-Ray's.
// facets and crackle are in tex-cells-crackle.pov.
#version 3.7;
#include "tex-grid.inc"
#default { finish { ambient 0.1 diffuse 0.8 phong 0.4 phong_size 20 } }
light_source { <-6, 8, -10> rgb 1 }
#declare P = pigment { rgb <0.9, 0.8, 0.6> }
object { Tile pigment { P } normal { bumps 0.8 scale 0.1 } At(0, 0) }
object { Tile pigment { P } normal { dents 1 scale 0.1 } At(1, 0) }
object { Tile pigment { P } normal { wrinkles 0.8 scale 0.1 } At(2, 0) }
object { Tile pigment { P } normal { ripples 0.8 scale 0.15 } At(3, 0) }
object { Tile pigment { P } normal { waves 0.8 scale 0.15 } At(0, 1) }
object { Tile pigment { P } normal { granite 0.6 scale 0.8 } At(3, 1) }
object { Tile pigment { P } normal { bozo 1 scale 0.1 } At(0, 2) }
object { Tile pigment { P } normal { marble 1 turbulence 0.5 scale 0.15 } At(2, 2) }
object { Tile pigment { P } normal { bumps bump_size 2 scale 0.06 } At(3, 2) }
