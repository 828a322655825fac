// scry-test: +W160 +H120 -A
// From #version 3.7 a background's transmit lets black through (an image
// without alpha), also where a reflection shows it; ASE's exporter writes
// background { color White transmit 1.0 }.  Its filter does nothing.
#version 3.7;
background { rgbft <1, 0.5, 0.25, 0.5, 0.4> }
camera { location <0, 1, -4> look_at <0, 0.2, 0> }
light_source { <-5, 8, -6> rgb 1 }
sphere { <-0.8, 0.2, 0>, 0.8 pigment { rgb 0.1 } finish { reflection 0.8 } }
sphere { <1, 0.2, 0.5>, 0.8 pigment { rgb <0.3, 0.8, 0.4> } }
