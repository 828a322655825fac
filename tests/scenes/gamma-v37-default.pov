// scry-test: +W160 +H120
// Gamma case 3: #version 3.7 with no assumed_gamma.  Left: flat
// rgb 0.5 (ambient 1 diffuse 0); right: a lit sphere on a plane.
#version 3.7;
camera { location <0, 1, -6> look_at <0, 0.6, 0> right x*4/3 }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.25, 0.25, 0.25> }
sphere { <-1.3, 1, 0>, 1 pigment { rgb 0.5 } finish { ambient 1 diffuse 0 } }
sphere { <1.3, 1, 0>, 1 pigment { rgb <0.8, 0.5, 0.3> } finish { phong 0.5 } }
plane { y, 0 pigment { rgb 0.6 } }
