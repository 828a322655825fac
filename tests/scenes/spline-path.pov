// scry-test: +W160 +H120
// Spheres placed along splines of each kind (the reference's example,
// 3.3.1.11), coloured by a spline of colours, and a pattern made from a
// function spline, as POV-Ray's splinefunction.pov does.
#version 3.7;
camera { location <0, 3, -3.2> look_at <0, 0, 0.2> }
light_source { <-5, 30, -10> rgb 1 }
#declare Path = spline {
  cubic_spline
  -.25, <0, 0, -1>
  0.00, <1, 0, 0>
  0.25, <0, 0, 1>
  0.50, <-1, 0, 0>
  0.75, <0, 0, -1>
  1.00, <1, 0, 0>
  1.25, <0, 0, 1>
}
#declare Hue = spline { natural_spline 0, <1, 0.2, 0.1> 0.5, <0.2, 1, 0.3> 1, <0.1, 0.3, 1> }
#declare C = 0;
#while (C < 1)
  sphere { Path(C), 0.12 pigment { rgb Hue(C) } }
  sphere { Path(C, linear_spline) * 0.5 + y * 0.4, 0.06 pigment { rgb Hue(1 - C, quadratic_spline) } }
  #declare C = C + 0.04;
#end
#declare Ramp = function { spline { cubic_spline -0.001, <0, 0> 0.25, <0.25, 0.5> 0.5, <0.5, 0.1> 0.75, <0.75, 0.9> 1.001, <1, 0> } }
plane { y, -0.2 pigment { function { Ramp(abs(x / 2 - floor(x / 2))).y } color_map { [0 rgb 0.1] [1 rgb <0.9, 0.85, 0.7>] } } }
