// scry-test: +W320 +H240
// Noise patterns as pigments: bozo, spotted, granite, agate (and
// agate_turb), wrinkles, bumps, dents and ripples, compared pixel for
// pixel: scry's noise is POV-Ray's (its lattice, hash, table, blend and
// sums).  Bozo has a smooth map here (test_textures checks its default
// map).  crackle and cells are in tex-cells-crackle.pov.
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
object { Tile pigment { ripples color_map { [0 rgb 0] [1 rgb <0.4, 0.8, 1>] } scale 0.15 } At(3, 2) }
