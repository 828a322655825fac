// scry-test: +W160 +H120
// A transform identifier inside a texture moves the texture.
#declare T = transform { scale 2 }
sphere { 0, 0.5 texture { pigment { rgb 1 } transform T } }
