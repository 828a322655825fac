// scry-test: +W160 +H120 -A
// Per-triangle textures that let light through or reflect (as PyMOL's
// exporter writes them, transmit in a texture_list): the effects are
// called for by the triangles' textures, not only the object's own.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0.3, 0> }
light_source { <-5, 10, -8> rgb 1 }
background { rgb <0.1, 0.1, 0.2> }
plane { y, -1 pigment { checker rgb 1 rgb <0.2, 0.4, 0.8> } }
mesh2 {
  vertex_vectors { 6, <-2, -1, 0>, <0, -1, 0>, <-1, 1, 0>,
                      <0, -1, 0>, <2, -1, 0>, <1, 1, 0> }
  texture_list { 3,
    texture { pigment { rgb <1, 0, 0> transmit 0.5 } }
    texture { pigment { rgb <0, 1, 0> filter 0.7 } }
    texture { pigment { rgb 0.2 } finish { reflection 0.6 } } }
  face_indices { 2, <0, 1, 2>, 0, <3, 4, 5>, 1, 2, 2 }
}
#declare Yellow_Glass = texture { pigment { rgb <1, 1, 0> transmit 0.6 } }
mesh {
  triangle { <-1, 1.2, 1>, <1, 1.2, 1>, <0, 2.2, 1> texture { Yellow_Glass } }
}
