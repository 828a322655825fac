// scry-test: +W320 +H240
// scry-compare: --min-share 0 --stats 8 --stats-grid 4x3
// Noise patterns as pigments: bozo, spotted, granite, agate (and
// agate_turb), wrinkles, bumps, dents, crackle (form, metric, offset,
// solid), cells and ripples.  NOISE PATTERNS: scry's noise has
// POV-Ray's lattice, blend, range and octave sums but its own random
// numbers, so the pixels are not POV-Ray's; the test compares the
// character: each channel's mean and spread in each tile within 8/255 of POV-Ray's.
// The ripples tile is POV-Ray's pixel for pixel (tex-waves.pov).
// Measured: per pixel 25.9% within 4/255, mean channel difference 29.0,
// PSNR 14.2 dB; per tile, channel means within 4.5/255 and spreads
// within 1.0/255 (over 200x200-pixel areas of one pattern: within 2.7).
// Bozo has a smooth map here: its default map's sharp bands make a
// tile's mean depend on the few features in it (test_textures checks
// that map).
#version 3.7;
#include "tex-grid.inc"
object { Tile pigment { bozo color_map { [0 rgb <0.2, 0, 0.4>] [1 rgb <1, 0.9, 0.5>] } scale 0.08 } At(0, 0) }
object { Tile pigment { spotted color_map { [0 rgb 0] [1 rgb <1, 0.9, 0.5>] } scale 0.1 } At(1, 0) }
object { Tile pigment { granite scale 0.8 } At(2, 0) }
object { Tile pigment { agate scale 0.15 } At(3, 0) }
object { Tile pigment { agate agate_turb 0.3 scale 0.15 } At(0, 1) }
object { Tile pigment { wrinkles color_map { [0 rgb 0] [1 rgb <0.5, 0.8, 1>] } scale 0.12 } At(1, 1) }
object { Tile pigment { bumps color_map { [0 rgb <0.3, 0, 0>] [1 rgb <1, 1, 0>] } scale 0.1 } At(2, 1) }
object { Tile pigment { dents scale 0.1 } At(3, 1) }
object { Tile pigment { crackle color_map { [0 rgb 0] [0.05 rgb 0] [0.2 rgb <1, 0.4, 0.2>] [1 rgb 1] } scale 0.12 } At(0, 2) }
object { Tile pigment { crackle form <1, 0, 0> metric 1 offset 0.2 solid scale 0.12 } At(1, 2) }
object { Tile pigment { cells scale 0.1 } At(2, 2) }
object { Tile pigment { ripples color_map { [0 rgb 0] [1 rgb <0.4, 0.8, 1>] } scale 0.15 } At(3, 2) }
