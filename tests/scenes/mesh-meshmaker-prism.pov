// scry-test: +W160 +H120 +L/usr/share/povray-3.7/include
// A mesh2 made by POV-Ray's own meshmaker.inc (povray-includes): Prism
// extrudes a closed spline.  Its loops step by 1/50 up to 1 with
// #while (J <= 1), which reach 1 only with POV-Ray's tolerance on <=
// (a rounding above 1 counts as 1); without it the last row of vertices
// is missing and the macro stops on an array element never given a value.
// Its progress messages (#debug) go to the log.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -4> look_at <0, 0.4, 0> angle 45 }
light_source { <-4, 8, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
#declare Outline = spline {
  cubic_spline
  -0.25, <-1, 0, -0.4>
  0.00, <1, 0, -0.6>
  0.30, <0.8, 0, 0.9>
  0.55, <-0.9, 0, 0.8>
  0.75, <-1, 0, -0.4>
  1.00, <1, 0, -0.6>
  1.25, <0.8, 0, 0.9>
}
#include "meshmaker.inc"
object {
  Prism(Outline, 50, 0.8, 20, "")
  texture { uv_mapping pigment { checker rgb <0.1, 0.2, 0.5> rgb 1 scale <0.04, 0.2, 1> } finish { specular 0.4 } }
  interior_texture { pigment { rgb <1, 0.6, 0.5> } }
}
