// scry-test: +W160 +H120
// ambient as a float and as a colour, and emission, on lit spheres
// in an otherwise dark scene; the plane shows their shading too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -7> look_at <0, 0.5, 0> right x*4/3 }
light_source { <3, 6, -5> color rgb 0.7 }
sphere { <-2.2, 1, 0>, 1 pigment { rgb <0.5, 0.5, 1> } finish { ambient 0.6 } }
sphere { <0, 1, 0>, 1 pigment { rgb 1 } finish { ambient rgb <0.5, 0.1, 0> diffuse 0.5 } }
sphere { <2.2, 1, 0>, 1 pigment { rgb <0.3, 0.9, 0.3> }
  finish { ambient 0 emission rgb <0.1, 0.2, 0.6> } }
plane { y, 0 pigment { rgb 0.6 } finish { ambient 0 } }
