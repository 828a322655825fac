// scry-test: +W160 +H120 +L/usr/share/povray-3.7/include
// text objects in POV-Ray's fonts (found on the +L path): kerning pairs
// (AV, Ve, To), a space, descenders, composite glyphs, an offset in x and
// y between characters (its z is ignored), a font of 2048 units per em
// (crystal.ttf), one of an unsorted kern table (timrom.ttf), a name
// without .ttf and an internal font.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <1.7, 0.75, -4> look_at <1.7, 0.7, 0> angle 66 }
light_source { <-3, 5, -6> rgb 1 }
light_source { <4, 2, -3> rgb 0.4 }
background { rgb <0.15, 0.2, 0.3> }
text { ttf "timrom.ttf" "AVe To,g@" 0.25, 0
  pigment { rgb <1, 0.8, 0.3> } rotate y*15 translate <-0.4, 1.6, 0> }
text { ttf "cyrvetic" "Wave" 0.4, <0.05, -0.06, 0.5>
  pigment { rgb <0.4, 0.9, 0.5> } translate <-0.3, 0.7, 0> }
text { ttf "crystal.ttf", "Qy%", 0.1, 0
  pigment { rgb <0.9, 0.4, 0.4> } rotate -x*30 translate <2.0, 0.6, 0> }
text { internal 1 "j&k" 0.3, 0
  pigment { rgb <0.6, 0.6, 1> } scale 0.8 rotate <20, -30, 0> translate <0.6, -0.3, 0> }
