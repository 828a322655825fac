// scry-test: +W160 +H120
// adc_bailout 0.2 with two facing half-mirrors (reflection 0.5):
// rays whose weight falls below 0.2 stop early although
// max_trace_level would allow more bounces.
#version 3.7;
global_settings { assumed_gamma 1.0 adc_bailout 0.2 max_trace_level 20 }
camera { location <0.6, 1.2, -3> look_at <-0.3, 1, 1> right x*4/3 }
light_source { <0, 4, -1> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
box { <-2.1, -1, -10>, <-2, 4, 10>
  pigment { rgb <0.2, 0.2, 0.6> } finish { reflection 0.5 } }
box { <2, -1, -10>, <2.1, 4, 10>
  pigment { rgb <0.2, 0.6, 0.2> } finish { reflection 0.5 } }
plane { y, 0 pigment { rgb <0.8, 0.7, 0.5> } }
sphere { <0, 1, 1>, 0.5 pigment { rgb <1, 0.3, 0.2> } }
