// scry-test: +W160 +H120
// Leaving a glass that is not the innermost one bends nothing (two overlapping spheres).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> right x*4/3 }
background { rgb <0.2,0.3,0.5> }
box { <-4,0,3>,<-1.3,3,3.5> pigment { rgb <0.9,0.2,0.2> } finish { ambient 1 } }
box { <-1.3,0,3>,<1.3,3,3.5> pigment { rgb <0.9,0.9,0.2> } finish { ambient 1 } }
sphere { <-0.6,1.2,0>, 1 pigment { rgbf <1,1,1,1> } interior { ior 1.5 } }
sphere { <0.6,1.2,0>, 1 pigment { rgbf <1,1,1,1> } interior { ior 1.2 } }
