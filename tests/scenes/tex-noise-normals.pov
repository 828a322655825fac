// scry-test: +W320 +H240
// scry-compare: --min-share 0 --stats 8 --stats-grid 4x3
// Noise normals: bumps, dents, wrinkles, ripples, waves (with their own
// normal formulas), facets (and coords, size), granite, bozo, crackle
// and marble with turbulence as normals, and bump_size.  NOISE PATTERNS:
// scry's noise has POV-Ray's lattice, blend, range and octave sums but
// its own random numbers, so the pixels are not POV-Ray's; the test
// compares the character: each channel's mean and spread in each tile within
// 8/255 of POV-Ray's.
// The ripples and waves tiles are POV-Ray's pixel for pixel (their wave
// centres are POV-Ray's; tex-waves.pov tests them exactly).
// Measured: per pixel 44.2% within 4/255, mean channel difference 13.5,
// PSNR 20.0 dB; per tile, channel means within 5.3/255 and spreads
// within 1.9/255.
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
object { Tile pigment { P } normal { facets scale 0.1 } At(1, 1) }
object { Tile pigment { P } normal { facets coords 0.5 size 0.3 scale 0.2 } At(2, 1) }
object { Tile pigment { P } normal { granite 0.6 scale 0.8 } At(3, 1) }
object { Tile pigment { P } normal { bozo 1 scale 0.1 } At(0, 2) }
object { Tile pigment { P } normal { crackle 1 scale 0.12 } At(1, 2) }
object { Tile pigment { P } normal { marble 1 turbulence 0.5 scale 0.15 } At(2, 2) }
object { Tile pigment { P } normal { bumps bump_size 2 scale 0.06 } At(3, 2) }
