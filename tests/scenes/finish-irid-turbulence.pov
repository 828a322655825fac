// scry-test: +W240 +H180
// irid turbulence varies the film thickness by the turbulence at the hit
// point (POV-Ray's 1 + (2u - 1) T with octaves 5, omega 0.5, lambda 2),
// compared pixel for pixel: scry's noise is POV-Ray's.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3.2> look_at 0 angle 50 }
light_source { <3, 5, -4> color rgb 1 }
light_source { <-4, 2, -3> color rgb 0.6 }
background { rgb 0.1 }
sphere { 0, 1.4 pigment { rgb 0.35 }
  finish { phong 0.5 diffuse 0.8 irid { 0.9 thickness 0.6 turbulence 1.0 } } }
