// scry-test: +W160 +H120
// A declared light used again as the base of light_source { }, moved by
// the object modifiers after it (POV-Ray's cornell.pov places a grid of
// copies of one area spotlight this way); and scene values (image_width,
// clock) inside a user function.
#version 3.7;
camera { location <0, 4, -8> look_at <0, 0.5, 0> }
#declare Spot = light_source {
  <0, 6, 0> color rgb <0.6, 0.55, 0.5>
  spotlight radius 12 falloff 20 point_at <0, 0, 0>
}
light_source { Spot translate <-2.5, 0, 0> }
light_source { Spot rotate 30 * z translate <2.5, 0, 0> }
light_source { Spot translate <0, 0, 3> scale <1, 1.2, 1> }
#declare F = function { abs(mod(x * image_width / 40 + clock, 2) - 1) }
plane { y, 0 pigment { function { F(x, y, z) } color_map { [0 rgb 0.2] [1 rgb 0.9] } } }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.6, 0.3> } finish { phong 0.6 } }
box { <-3, 0, 1>, <-2, 0.8, 2> pigment { rgb 0.8 } }
