// scry-test: +W160 +H120
// Interior fade on a thick glass box: fade_distance 0.5, fade_power
// 2, fade_color blue; light is absorbed with the distance travelled
// inside, so the box gets darker and bluer where it is thicker.  The
// box floats above the plane (no coincident faces).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.8, 0> right x*4/3 }
light_source { <-3, 8, -5> color rgb 1 }
background { rgb <0.9, 0.9, 0.8> }
plane { y, 0 pigment { rgb 0.9 } }
box { <-1.5, 0.3, -1>, <1.5, 1.9, 1>
  pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }
  interior { ior 1.3 fade_distance 0.5 fade_power 2 fade_color rgb <0.1, 0.4, 1> }
  rotate y*30 }
