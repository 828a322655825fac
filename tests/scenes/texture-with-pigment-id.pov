// scry-test: +W160 +H120
// texture { PigmentId }: the pigment identifier as the texture's pigment.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0,-4> look_at 0 }
light_source { <5,5,-5> color rgb 1 }
#declare P = pigment { rgb <1,0.5,0.2> }
sphere { 0, 1 texture { P } }
