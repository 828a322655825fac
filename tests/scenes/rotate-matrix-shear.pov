// scry-test: +W160 +H120
// rotate and matrix: a box rotated about several axes, a box
// sheared with matrix <...12 values>, and a sheared sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> right x*4/3 }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
box { -0.7, 0.7 rotate <30, 40, 0> translate <-2.3, 1.2, 0>
  pigment { rgb <1, 0.4, 0.3> } }
box { <-0.6, 0, -0.6>, <0.6, 1.6, 0.6>
  matrix < 1, 0, 0,
           0.6, 1, 0,
           0, 0, 1,
           0, 0, 0 >
  pigment { rgb <0.3, 0.8, 0.4> } finish { phong 0.5 } }
sphere { 0, 0.8
  matrix < 1, 0.4, 0,  0, 1, 0,  0.3, 0, 1,  2.3, 0.9, 0 >
  pigment { rgb <0.3, 0.5, 1> } finish { phong 0.8 phong_size 30 } }
