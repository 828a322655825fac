// scry-test: +W160 +H120 +A0.3 +AM2 +R3 -J
// Method 2 (corner samples, subdivided twice where corners differ) on the
// high-contrast edges of aa-m1-edges.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.7, 1.9, -5.2> look_at <0.15, 0.55, 0> right x*4/3 }
light_source { <-4, 7, -5> color rgb 1 }
background { rgb <0.02, 0.02, 0.05> }
plane { y, -0.01 pigment { rgb 0.25 } }
box { <-2.1, 0, -0.3>, <-0.9, 1.4, 0.4> rotate y*27 pigment { rgb 1 } }
box { <-0.4, 0, 0.8>, <0.5, 2.2, 1.3> rotate y*-33 pigment { rgb <0.9, 0.1, 0.05> } }
sphere { <1.45, 0.75, -0.2>, 0.75 pigment { rgb <0.05, 0.3, 1> } finish { phong 0.8 phong_size 60 } }
sphere { <0.35, 0.3, -1.4>, 0.3 pigment { rgb 0.02 } finish { phong 1 phong_size 200 } }
box { <-0.2, 0, -0.2>, <0.2, 0.4, 0.2> rotate <0, 12, 38> translate <-0.6, 0.25, -1.6> pigment { rgb <1, 0.9, 0.1> } }
