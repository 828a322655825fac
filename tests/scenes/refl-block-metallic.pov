// scry-test: +W160 +H120
// reflection { 1 metallic }: the reflection is tinted by the pigment.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 1, 0> }
background { rgb 1 }
sphere { <0,1,0>, 1 pigment { rgb <1,0.5,0> } finish { ambient 0 diffuse 0 reflection { 1 metallic } } }
