// scry-test: +W160 +H120 +L/usr/share/povray-3.7/include
// A mesh2 made by POV-Ray's meshmaker.inc SweepSpline1: a cross-section
// swept along a path, its width from a one-dimensional spline read as
// vlength(Waist(su).x).  POV-Ray reads a vector's member first in a
// vector expression as the whole vector with the member in its first
// place, so that width is |<w, w>|, not |<w, w, w>|: without that reading
// the tube is sqrt(3/2) times as wide and the checker falls elsewhere.  Its
// progress messages (#debug) go to the log.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -4> look_at <0, 0.2, 0> angle 45 }
light_source { <-4, 8, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
#declare Path = spline {
  natural_spline
  0.00, <-1.2, 0.2, 0>,
  0.30, <-0.4, 0.5, 0.5>,
  0.60, <0.4, 0.1, 0.3>,
  1.00, <1.2, 0.4, -0.4>
}
#declare Section = spline {
  natural_spline
  -0.25, <0, -1, 0>,
  0.00, <1, 0, 0>,
  0.25, <0, 1, 0>,
  0.50, <-1, 0, 0>,
  0.75, <0, -1, 0>,
  1.00, <1, 0, 0>,
  1.25, <0, 1, 0>
}
#declare Width = spline {
  cubic_spline
  -1.0, 0.10,
  0.0, 0.15,
  0.7, 0.30,
  1.0, 0.12,
  2.0, 0.20
}
#include "meshmaker.inc"
object {
  SweepSpline1(Path, Section, Width, 24, 30, "")
  texture { uv_mapping pigment { checker rgb <0.6, 0.1, 0.1> rgb 1 scale <0.05, 0.1, 1> } finish { specular 0.4 } }
}
