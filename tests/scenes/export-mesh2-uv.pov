// scry-test: +W320 +H240
// The shape of a modelling program's export: materials declared first,
// each object a declared mesh2 with its own vertex, normal and uv lists,
// a texture_list of uv-mapped textures chosen per face, normal_indices
// and uv_indices, then placed by a 12-number matrix.  Written for scry's
// tests in that style.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Default_texture = texture { pigment { rgb 0.8 } };
camera { location <0, 2.5, -6> look_at <0, 0.4, 0> right x*4/3 angle 50 }
light_source { <4, 6, -5> color rgb <1, 0.98, 0.95> }
light_source { <-6, 3, -2> color rgb 0.25 }
plane { y, -1 texture { pigment { checker rgb 0.8 rgb 0.6 scale 0.5 } } }

#declare MAT_Tiles = texture {
  uv_mapping pigment { checker rgb <0.9, 0.4, 0.1> rgb <0.2, 0.2, 0.6>
                       scale 0.25 }
  finish { phong 0.4 phong_size 30 diffuse 0.7 }
}
#declare MAT_Stripes = texture {
  uv_mapping pigment { gradient u color_map { [0 rgb <0.1, 0.7, 0.3>]
                                              [0.5 rgb <0.95, 0.95, 0.8>]
                                              [1 rgb <0.1, 0.7, 0.3>] }
                       frequency 3 }
  finish { specular 0.3 roughness 0.05 }
}

// a cube, each face its own four uv corners, two materials
#declare OB_Cube = mesh2 {
  vertex_vectors { 8,
    <-1, -1, -1>, <1, -1, -1>, <1, 1, -1>, <-1, 1, -1>,
    <-1, -1, 1>, <1, -1, 1>, <1, 1, 1>, <-1, 1, 1> }
  normal_vectors { 6,
    <0, 0, -1>, <0, 0, 1>, <-1, 0, 0>, <1, 0, 0>, <0, -1, 0>, <0, 1, 0> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }
  texture_list { 2, texture { MAT_Tiles } texture { MAT_Stripes } }
  face_indices { 12,
    <0, 1, 2>, 0, <0, 2, 3>, 0,
    <5, 4, 7>, 0, <5, 7, 6>, 0,
    <4, 0, 3>, 1, <4, 3, 7>, 1,
    <1, 5, 6>, 1, <1, 6, 2>, 1,
    <4, 5, 1>, 0, <4, 1, 0>, 0,
    <3, 2, 6>, 1, <3, 6, 7>, 1 }
  normal_indices { 12,
    <0, 0, 0>, <0, 0, 0>, <1, 1, 1>, <1, 1, 1>, <2, 2, 2>, <2, 2, 2>,
    <3, 3, 3>, <3, 3, 3>, <4, 4, 4>, <4, 4, 4>, <5, 5, 5>, <5, 5, 5> }
  uv_indices { 12,
    <0, 1, 2>, <0, 2, 3>, <0, 1, 2>, <0, 2, 3>, <0, 1, 2>, <0, 2, 3>,
    <0, 1, 2>, <0, 2, 3>, <0, 1, 2>, <0, 2, 3>, <0, 1, 2>, <0, 2, 3> }
  inside_vector <0, 0, 1>
}
object { OB_Cube
  matrix <0.70711, 0, -0.70711, 0, 1, 0, 0.70711, 0, 0.70711, -1.4, 0, 0.5>
  scale 0.8 }

// a smooth dome from a latitude-longitude grid: per-vertex normals
// (normal_indices left out: they follow the faces) and uvs
#declare NU = 16; #declare NV = 6;
#declare OB_Dome = mesh2 {
  vertex_vectors { (NU + 1) * (NV + 1),
    #declare J = 0; #while (J <= NV) #declare I = 0; #while (I <= NU)
      #declare A = 2 * pi * I / NU; #declare B = pi / 2 * J / NV;
      <cos(B) * cos(A), sin(B), cos(B) * sin(A)>,
    #declare I = I + 1; #end #declare J = J + 1; #end }
  normal_vectors { (NU + 1) * (NV + 1),
    #declare J = 0; #while (J <= NV) #declare I = 0; #while (I <= NU)
      #declare A = 2 * pi * I / NU; #declare B = pi / 2 * J / NV;
      <cos(B) * cos(A), sin(B), cos(B) * sin(A)>,
    #declare I = I + 1; #end #declare J = J + 1; #end }
  uv_vectors { (NU + 1) * (NV + 1),
    #declare J = 0; #while (J <= NV) #declare I = 0; #while (I <= NU)
      <I / NU, J / NV>,
    #declare I = I + 1; #end #declare J = J + 1; #end }
  texture_list { 1, texture { MAT_Stripes } }
  face_indices { NU * NV * 2,
    #declare J = 0; #while (J < NV) #declare I = 0; #while (I < NU)
      #declare K = J * (NU + 1) + I;
      <K, K + 1, K + NU + 2>, 0, <K, K + NU + 2, K + NU + 1>, 0,
    #declare I = I + 1; #end #declare J = J + 1; #end }
  uv_indices { NU * NV * 2,
    #declare J = 0; #while (J < NV) #declare I = 0; #while (I < NU)
      #declare K = J * (NU + 1) + I;
      <K, K + 1, K + NU + 2>, <K, K + NU + 2, K + NU + 1>,
    #declare I = I + 1; #end #declare J = J + 1; #end }
}
object { OB_Dome
  matrix <1.2, 0, 0, 0, 1.2, 0, 0, 0, 1.2, 1.3, -1, 0.3> }
