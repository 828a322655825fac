// scry-test: +W320 +H240
// Turbulence: marble and wood with turbulence (POV-Ray's classic,
// applied after the warps), octaves, omega and lambda, warp { turbulence }
// on a checker and a gradient, turbulence on a gradient, waves, and the
// three noise generators, compared pixel for pixel: scry's noise is
// POV-Ray's (all three generators).
#version 3.7;
#include "tex-grid.inc"
object { Tile pigment { marble turbulence 0.8 scale 0.15 } At(0, 0) }
object { Tile pigment { wood turbulence 0.1 scale 0.2 } At(1, 0) }
object { Tile pigment { marble turbulence 1 octaves 2 omega 0.7 lambda 3 scale 0.2 rotate 20*z } At(2, 0) }
object { Tile pigment { wood turbulence <0.3, 0.1, 0> octaves 8 scale 0.15 rotate 80*x } At(3, 0) }
object { Tile pigment { checker rgb 1, rgb <0.2, 0.3, 0.6> scale 0.25 scale 0.3 warp { turbulence 0.4 } scale 0.4 } At(0, 1) }
object { Tile pigment { checker rgb 1, rgb <0.2, 0.3, 0.6> scale 0.25 warp { turbulence 0.5 octaves 3 omega 0.3 lambda 4 } scale 0.4 } At(1, 1) }
object { Tile pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } turbulence 0.5 scale 0.15 } At(2, 1) }
object { Tile pigment { gradient y color_map { [0 rgb <1, 1, 0>] [1 rgb <0, 0.5, 0>] } warp { turbulence 0.3 } rotate 30*z warp { turbulence 0.2 } scale 0.2 } At(3, 1) }
object { Tile pigment { waves color_map { [0 rgb 0] [1 rgb <1, 0.7, 0.2>] } scale 0.15 } At(0, 2) }
object { Tile pigment { bozo noise_generator 1 color_map { [0 rgb 0] [1 rgb 1] } scale 0.1 } At(1, 2) }
object { Tile pigment { bozo noise_generator 2 color_map { [0 rgb 0] [1 rgb 1] } scale 0.1 } At(2, 2) }
object { Tile pigment { bozo noise_generator 3 color_map { [0 rgb 0] [1 rgb 1] } scale 0.1 } At(3, 2) }
