// scry-test: +W160 +H120
// Coloured filtering glass (rgbf) casts coloured shadows: a red
// filter sphere and a blue filter box (ior 1, so the shadow is the
// filtered light without caustics) on a white plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.7, 0> right x*4/3 }
light_source { <1, 8, -2> color rgb 1 }
background { rgb 0.2 }
plane { y, 0 pigment { rgb 1 } }
sphere { <-1.2, 1.2, 0>, 0.8 pigment { rgbf <1, 0.2, 0.2, 0.8> }
  finish { ambient 0 diffuse 0.2 } }
box { <0.5, 0.5, -0.5>, <1.7, 1.5, 0.5> pigment { rgbf <0.3, 0.5, 1, 0.7> }
  finish { ambient 0 diffuse 0.3 } }
