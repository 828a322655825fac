// scry-test: +W320 +H240
// ripples and waves, as pigments and as normals: their wave centres and
// frequencies are POV-Ray's own (measured, src/texture/wave_centres.c), so
// unlike the noise patterns they match pixel for pixel.  Pigments with
// frequency, phase and wave forms; normals with bump size, frequency and
// phase, lit from the side; a normal_map and a pigment_map over ripples.
#version 3.7;
#include "tex-grid.inc"
light_source { <-6, 8, -10> rgb 1 }
#declare Map = color_map { [0 rgb <0, 0, 0.3>] [0.5 rgb <0.9, 0.2, 0.1>] [1 rgb <1, 1, 0.8>] }
#declare Lit = finish { ambient 0.1 diffuse 0.8 phong 0.4 phong_size 20 }
#declare P = pigment { rgb <0.9, 0.8, 0.6> }
object { Tile pigment { ripples color_map { Map } scale 0.3 } At(0, 0) }
object { Tile pigment { waves color_map { Map } scale 0.3 } At(1, 0) }
object { Tile pigment { ripples frequency 3 phase 0.25 color_map { Map } scale 0.5 } At(2, 0) }
object { Tile pigment { waves frequency 0.5 phase 0.6 triangle_wave color_map { Map } scale 0.2 } At(3, 0) }
object { Tile pigment { ripples scallop_wave color_map { Map } rotate 30*x scale 0.4 } At(0, 1) }
object { Tile pigment { waves poly_wave 2 color_map { Map } translate <0.3, -0.2, 0> scale 0.25 } At(1, 1) }
object { Tile pigment { P } normal { ripples 0.8 scale 0.15 } finish { Lit } At(2, 1) }
object { Tile pigment { P } normal { waves 0.8 scale 0.15 } finish { Lit } At(3, 1) }
object { Tile pigment { P } normal { ripples 1.2 frequency 2 phase 0.4 scale 0.3 } finish { Lit } At(0, 2) }
object { Tile pigment { P } normal { waves 0.6 frequency 3 scale 0.5 } finish { Lit } At(1, 2) }
object { Tile pigment { P } normal { ripples normal_map { [0 bumps 0] [0.5 ripples 0.5 scale 0.2] [1 waves 1 scale 0.1] } scale 0.4 } finish { Lit } At(2, 2) }
object { Tile pigment { ripples pigment_map { [0 rgb <0, 0.2, 0.4>] [1 waves color_map { Map } scale 0.3] } scale 0.6 } At(3, 2) }
