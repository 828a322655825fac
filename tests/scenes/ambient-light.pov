// scry-test: +W160 +H120
// global_settings ambient_light scales every ambient term (here a
// coloured ambient_light and large ambient values); emission is not
// scaled by it.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.4, 0.8, 1.6> }
camera { location <0, 1.5, -7> look_at <0, 0.5, 0> right x*4/3 }
light_source { <3, 6, -5> color rgb 0.6 }
sphere { <-2.2, 1, 0>, 1 pigment { rgb 0.8 } finish { ambient 0.5 } }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.8, 0.6> } finish { ambient rgb <0.3, 0.2, 0.1> } }
sphere { <2.2, 1, 0>, 1 pigment { rgb 0.5 } finish { ambient 0 emission 0.4 } }
plane { y, 0 pigment { rgb 0.5 } }
