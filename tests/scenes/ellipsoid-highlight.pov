// scry-test: +W160 +H120
// Non-uniform scale of a sphere into an ellipsoid: shading normals
// must use the inverse transpose, seen in the diffuse terminator and
// the phong/specular highlight positions.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -7> look_at <0, 0.5, 0> right x*4/3 }
light_source { <-5, 6, -6> color rgb 1 }
background { rgb 0.1 }
sphere { 0, 1 scale <2.2, 0.6, 1> rotate z*20 translate <-0.5, 1.5, 0>
  pigment { rgb <0.3, 0.5, 1> } finish { phong 0.8 phong_size 40 } }
sphere { 0, 1 scale <0.5, 1.2, 0.8> translate <2, 0.5, -1>
  pigment { rgb <1, 0.5, 0.2> } finish { specular 0.7 roughness 0.02 } }
plane { y, -0.7 pigment { rgb 0.5 } }
