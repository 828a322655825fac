// scry-test: +W160 +H120
// texture { uv_mapping TEXTURE_ID }: POV-Ray takes a texture identifier
// after uv_mapping (meshmaker.inc's examples write interior_texture {
// uv_mapping Tex1 }) and maps the identifier's texture by the surface's
// uv coordinates.  Left: the checker uv-mapped on a sphere; right: the
// same texture without uv_mapping.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 45 }
light_source { <-5, 8, -8> rgb 1 }
#declare T1 = texture {
  pigment { checker rgb <0.1, 0.2, 0.6> rgb <1, 0.9, 0.8> scale <0.1, 0.2, 1> }
  finish { specular 0.4 }
}
sphere { <-1.1, 0, 0>, 1 texture { uv_mapping T1 } rotate y * 20 }
sphere { <1.1, 0, 0>, 1 texture { T1 } }
