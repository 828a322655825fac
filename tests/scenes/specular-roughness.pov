// scry-test: +W200 +H150
// Blinn specular highlights with specular 0.8 and roughness 0.1,
// 0.03, 0.01, 0.002 on four spheres.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -9> look_at <0, 0, 0> right x*4/3 }
light_source { <5, 6, -8> color rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare P = pigment { rgb <0.8, 0.3, 0.2> };
sphere { <-3, 0, 0>, 0.9 pigment { P } finish { specular 0.8 roughness 0.1 } }
sphere { <-1, 0, 0>, 0.9 pigment { P } finish { specular 0.8 roughness 0.03 } }
sphere { < 1, 0, 0>, 0.9 pigment { P } finish { specular 0.8 roughness 0.01 } }
sphere { < 3, 0, 0>, 0.9 pigment { P } finish { specular 0.8 roughness 0.002 } }
