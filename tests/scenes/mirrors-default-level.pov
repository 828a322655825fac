// scry-test: +W160 +H120
// Two facing mirrors with the default max_trace_level (5):
// more copies than with max_trace_level 2.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.6, 1.2, -3> look_at <-0.3, 1, 1> right x*4/3 }
light_source { <0, 4, -1> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
box { <-2.1, -1, -10>, <-2, 4, 10>
  pigment { rgb 0.1 } finish { ambient 0 diffuse 0.2 reflection 0.9 } }
box { <2, -1, -10>, <2.1, 4, 10>
  pigment { rgb 0.1 } finish { ambient 0 diffuse 0.2 reflection 0.9 } }
plane { y, 0 pigment { rgb <0.8, 0.7, 0.5> } }
sphere { <0, 1, 1>, 0.5 pigment { rgb <1, 0.3, 0.2> } }
