// scry-test: +W160 +H120
// Total internal reflection replaces the surface's own reflection (reflection 0.5).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 }
background { rgb <0.2,0.3,0.5> }
box { -1, 1 rotate y*45 pigment { rgbf <1,1,1,1> } finish { ambient 0 diffuse 0 reflection 0.5 } interior { ior 1.5 } }
