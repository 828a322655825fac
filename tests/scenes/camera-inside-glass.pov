// scry-test: +W160 +H120
// The camera starts inside a glass sphere (ior 1.5): camera rays begin in its interior.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 0.5, -1> look_at <0.5, 0.5, 2> }
background { rgb <0.2,0.3,0.5> }
box { <-1,-1,3>, <1,1,3.2> pigment { rgb <0.9,0.5,0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0,0,0>, 2 pigment { rgbf <1,1,1,1> } interior { ior 1.5 } }
