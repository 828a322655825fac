// scry-test: +W160 +H120
// rgb <r,g,b,f>: POV-Ray keeps the 4th component as filter (with a warning).
sphere { 0, 1 pigment { rgb <1,0,0,0.5> } }
camera{location -z*4 look_at 0}
light_source{<1,1,-1>*10 rgb 1}
