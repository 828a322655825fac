// scry-test: +W160 +H120
// Interior fade dims the light coming through a surface, not the surface's own light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> }
background { rgb <0.2,0.3,0.5> }
sphere { 0, 1 pigment { rgbt <1,1,1,0.5> } finish { ambient 1 diffuse 0 }
  interior { fade_distance 0.5 fade_power 2 } }
