// scry-test: +W160 +H120
// background colour fills every pixel where no object is hit; the
// colour is also what a mirror reflects when its ray escapes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0.5, 0> right x*4/3 }
light_source { <-4, 8, -5> color rgb 1 }
background { color rgb <0.85, 0.45, 0.2> }
sphere { <-1, 0.5, 0>, 0.9 pigment { rgb <0.2, 0.4, 0.9> } }
sphere { <1.1, 0.5, 0>, 0.9 pigment { rgb 0.1 } finish { reflection 0.8 } }
