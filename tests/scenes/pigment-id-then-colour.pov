// scry-test: +W160 +H120
// pigment { P filter 0.8 }: colour components after a pigment identifier replace it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 }
background { rgb <0.2,0.3,0.5> }
#declare P = pigment { rgb <1,0.5,0.2> }
sphere { <-1.1,0,0>, 1 pigment { P filter 0.8 } finish { ambient 1 diffuse 0 } }
sphere { <1.1,0,0>, 1 pigment { P } finish { ambient 1 diffuse 0 } }
