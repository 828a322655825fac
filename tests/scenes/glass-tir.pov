// scry-test: +W200 +H150
// Total internal reflection inside a rotated glass block (ior 1.45): POV-Ray adds
// the totally reflected light without the surface's filter colour.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 3.2, -9> look_at <2,0.8,1> right x*4/3 angle 30 }
light_source { <-6, 9, -6> color rgb 1 }
#declare K=0;
union {
#for (I, -3, 8) #for (J, -3, 8)
  box { <I, -0.1, J>, <I+1, 0, J+1> pigment { rgb (mod(I+J+20,2)=0 ? 0.1 : 0.9) } }
#end #end
}
box {
  <-0.6, 0, -0.6>, <0.6, 1.6, 0.6>
  rotate y * 30
  translate <2.8, 0, 1.4>
  pigment { rgbf <0.35, 0.55, 1, 0.85> }
  finish { ambient 0 diffuse 0.1 }
  interior { ior 1.45 }
}
