// scry-test: +W160 +H120
// A ring of rotated boxes (rotate about y, x and z), including a
// transform { ... inverse }, casting shadows on each other.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -8> look_at <0, 0.5, 0> right x*4/3 }
light_source { <-5, 9, -4> color rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
#declare B = box { <-0.5, 0, -0.3>, <0.5, 1.5, 0.3> };
#for (K, 0, 5)
  object { B rotate y*(K*25) translate <2.5, 0, 0> rotate y*(K*60)
    pigment { rgb <0.2 + K*0.15, 0.5, 1 - K*0.15> } }
#end
box { -0.6, 0.6 rotate <45, 0, 35.26> translate y*1.2
  pigment { rgb 0.95 } finish { phong 0.6 } }
#declare Tr = transform { rotate <0, 0, 30> translate <0, -1, 0> };
box { <-0.4, 0, -0.4>, <0.4, 0.3, 0.4> translate <0, 1, 0>
  transform { Tr inverse } translate <0, 0.1, -2.5> pigment { rgb <1, 1, 0.2> } }
