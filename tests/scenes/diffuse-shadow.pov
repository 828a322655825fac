// scry-test: +W160 +H120
// Plain diffuse sphere on a plane lit by one point light: Lambert
// shading, default ambient 0.1, and a hard shadow on the plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> right x*4/3 }
light_source { <-4, 8, -5> color rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } }
plane { y, 0 pigment { rgb 0.8 } }
