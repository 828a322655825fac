// scry-test: +W240 +H120
// Negative filter and transmit (POV-Ray's transmitfx.pov shows transmit -1):
// the surface's own share is 1 - filter - transmit, above 1, and what
// comes through is subtracted, so a surface shows the negative of what
// lies behind (the sphere on the left crosses two such surfaces and shows
// the checker again); the ray through it is traced, and shadows are
// filtered the same way.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <0,0,-10> look_at 0 right x*8 up y*4 }
light_source { <-5,5,-10> rgb 1 }
plane { z, 2 pigment { checker rgb <0.1,0.4,0.9> rgb <0.2,0.8,0.3> scale 0.5 } finish { ambient 0.5 diffuse 0.5 } }
sphere { <-3,0,0>, 0.9 pigment { rgb 0.5 transmit -1 } finish { ambient 1 diffuse 0 } }
sphere { <-1,0,0>, 0.9 pigment { rgb 0.5 transmit -0.5 } }
sphere { <1,0,0>, 0.9 pigment { rgb <0.9,0.5,0.2> filter -1 } finish { ambient 1 diffuse 0 } }
sphere { <3,0,0>, 0.9 pigment { rgb 0.3 filter -0.5 transmit 0.2 } finish { phong 1 } }
sphere { <0,1.5,-1>, 0.4 pigment { rgb 0.5 transmit -1 } }
