// scry-test: +W100 +H70 +A0.3 -J
// Method 1 across POV-Ray's 32x32 blocks: an orthographic view of slanted
// thin lines and small squares crossing the block borders at x = 32, 64,
// 96 and y = 32, 64 (the image is not a whole number of blocks).  A
// neighbour in another block is compared by its centre sample only, so
// resampling does not cascade over a border.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right x*100/70*7 up y*7 }
background { rgb 0 }
#declare E = finish { ambient 1 diffuse 0 }
#for (I, 0, 13)
  box { <-6 + I*0.9, -5, 0>, <-6 + I*0.9 + 0.015 + I*0.004, 5, 0.1> rotate z*(7 + I*2)
    pigment { rgb <1, 0.6 + I*0.02, 0.2> } finish { E } }
#end
#for (I, 0, 8)
  #for (J, 0, 5)
    box { <-4.7 + I*1.13, -3.2 + J*1.21, 1>, <-4.5 + I*1.13 + I*0.01, -3.05 + J*1.21, 1.1>
      pigment { rgb <0.3, 0.5 + J*0.08, 1> } finish { E } }
  #end
#end
