// scry-test: +W320 +H240
// cylinder, cone (with an apex and open), disc with a hole, quadric, a transformed cylinder.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.5, 0> right x*4/3 angle 45 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { rgb 0.7 } }
cylinder { <-3, -1, 0>, <-3, 1.5, 0.5>, 0.6 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.6 } }
cylinder { <-1.5, -1, 1>, <-1.5, 1, 1>, 0.5 open pigment { rgb <0.2, 1, 0.3> } }
cone { <0, -1, 0>, 0.8, <0, 1.2, 0>, 0.1 pigment { rgb <0.3, 0.4, 1> } finish { specular 0.6 } }
cone { <1.8, -1, 0>, 0.0, <1.8, 1, 0>, 0.7 open pigment { rgb <1, 1, 0.3> } }
disc { <3.2, 0.3, 0>, <-1, 1, -1>, 0.8, 0.3 pigment { rgb <1, 0.5, 1> } }
quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -0.36 translate <0.9, 1.9, -1> pigment { rgb <0.5, 1, 1> } }
cylinder { 0, x, 0.2 scale <1, 2, 1> rotate z*30 translate <-0.5, 2.2, -1> pigment { rgb 1 } }
