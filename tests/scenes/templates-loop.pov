// scry-test: +W160 +H120
// Object statements read again in loops and macros: each is kept as a
// template after its first reading (stcache.h); the picture must be the
// one POV-Ray makes, and the same with --no-templates.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -14> look_at <0, 1, 0> angle 50 }
light_source { <-10, 20, -20> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } }

#declare T = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.5 } }
#declare Ball = sphere { 0, 0.3 }
#declare R = seed(7);

// a row of spheres: the centre changes kind from float to vector
#declare I = 0;
#while (I < 8)
  #if (I < 2)
    #declare C = I * 0.1;
  #else
    #declare C = <-5 + I * 1.2, 0.4, -3>;
  #end
  sphere { C, 0.35 texture { T } }
  // the texture named T is another one from the fifth sphere on
  #if (I = 4)
    #declare T = texture { pigment { rgb <0.1, 0.3, 0.9> } }
  #end
  #declare I = I + 1;
#end

// a union built in a loop, with random places decided outside the statement
union {
  #declare J = 0;
  #while (J < 12)
    #declare P = <rand(R) * 8 - 4, 0.25, rand(R) * 3>;
    object { Ball translate P pigment { rgb <J / 12, 1 - J / 12, 0.5> } }
    cylinder { P, P + <0, 0.8 + 0.1 * J, 0>, 0.08 pigment { rgb 1 } }
    #declare J = J + 1;
  #end
  translate <0, 0, 1>
}

// a macro called at the top level, inside a union and in a #declare
#macro Post(X, H)
  box { <X - 0.2, 0, 4>, <X + 0.2, H, 4.4> pigment { color rgb <0.3, 0.6, 0.3> } }
#end
#for (K, 0, 3)
  Post(-4 + K, 1 + K * 0.5)
#end
union {
  #for (K, 4, 7)
    Post(-4 + K, 3 - (K - 4) * 0.5)
  #end
  rotate <0, 5, 0>
}
#declare Last = Post(4.5, 2)
object { Last }

// clipped shapes and a cone, with a division in the hole
#for (K, 1, 4)
  sphere { <-4.5 + 2.2 * K, 2.5, 2>, 0.6
    clipped_by { box { <-5, 2.5, 1>, <5, 4, 3> } }
    pigment { rgb <1, 1 / K, 0> } }
  cone { <-4.5 + 2.2 * K, 3.3, 2>, 0.3, <-4.5 + 2.2 * K, 3.3 + 0.4 * K, 2>, 0
    pigment { rgb <0.6, 0.4, 1 / K> } }
#end
