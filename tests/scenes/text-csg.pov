// scry-test: +W160 +H120 +L/usr/share/povray-3.7/include
// text in CSG (inside tests of the outlines and between the caps):
// letters cut by a cylinder, a sphere intersected with thick text, text
// merged with a box, and glass text refracting a checker (normals and
// inside on every wall and cap).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <1.5, 1.2, -4> look_at <1.5, 0.5, 0> angle 55 }
light_source { <-3, 6, -5> rgb 1 }
plane { z, 2 pigment { checker rgb 0.9 rgb <0.2, 0.3, 0.6> scale 0.3 } }
difference {
  text { ttf "timrom.ttf" "Cut" 0.5, 0 }
  cylinder { <0.7, 0.35, -1>, <0.7, 0.35, 1>, 0.22 }
  pigment { rgb <1, 0.6, 0.2> }
  rotate y*-25 translate <-0.6, 1.1, 0>
}
intersection {
  text { ttf "cyrvetic.ttf" "O8" 1.2, 0 }
  sphere { <0.55, 0.35, 0.3>, 0.65 }
  pigment { rgb <0.3, 0.9, 0.4> }
  rotate <30, 40, 0> translate <1.9, 0.9, 0>
}
merge {
  text { ttf "timrom.ttf" "gap" 0.3, 0 }
  box { <0.1, -0.05, 0.05>, <1.3, 0.1, 0.25> }
  pigment { rgb 1 filter 0.9 } interior { ior 1.5 }
  translate <0.2, -0.2, -0.5>
}
