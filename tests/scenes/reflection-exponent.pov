// scry-test: +W160 +H120
// reflection_exponent: the reflected colour is raised to 1/exponent.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 1, 0> }
background { rgb <0.3,0.5,0.8> }
sphere { <0,1,0>,1 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 0.5 reflection_exponent 2 } }
