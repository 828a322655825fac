// scry-test: +W320 +H240
// The shape of a molecular viewer's export: a #default finish, drawing
// macros called once per item (atoms as spheres, bonds as cylinders, a
// surface as smooth triangles whose three corner colours are blended by
// an average of three gradients mapped onto each triangle by two
// matrices), clipping flags in an array, an orthographic camera and a
// shadowless fill light.  Written for scry's tests in that style.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#default { texture { finish { ambient 0.05 diffuse 0.65 phong 0.1
                              phong_size 40 specular 0.3 } } }
background { color rgb <0.1, 0.1, 0.15> }
camera { orthographic location <0, 0, -10> look_at <0, 0, 0>
         right 4*x*4/3 up 4*y }
light_source { <-0.1, 0.1, -1> * 100 color rgb 1 }
light_source { <1, 2, -2> * 100 color rgb 0.3 shadowless }

#declare MOL_clip = array[2] {0, 0};
#macro MOL_atom(P, R, C)
  sphere { P, R texture { pigment { C } } }
#end
#macro MOL_bond(P1, P2, R, C)
  #if (vlength(P2 - P1) > 1e-6)
    cylinder { P1, P2, R open texture { pigment { C } } }
  #end
#end
/* a triangle with a colour at each corner: the average of gradients
   along the triangle's own axes, mapped from the unit triangle */
#macro MOL_tricolor(P1, P2, P3, N1, N2, N3, C1, C2, C3)
  #local NX = P2 - P1;
  #local NY = P3 - P1;
  #local NZ = vcross(NX, NY);
  #local T = texture { pigment {
    average pigment_map {
      [1 gradient x color_map { [0 rgb 0] [1 C2 * 3] }]
      [1 gradient y color_map { [0 rgb 0] [1 C3 * 3] }]
      [1 gradient z color_map { [0 rgb 0] [1 C1 * 3] }]
    }
    matrix <1.01, 0, 1, 0, 1.01, 1, 0, 0, 1, -0.002, -0.002, -1>
    matrix <NX.x, NX.y, NX.z, NY.x, NY.y, NY.z, NZ.x, NZ.y, NZ.z,
            P1.x, P1.y, P1.z>
  } }
  smooth_triangle { P1, N1, P2, N2, P3, N3 texture { T } }
#end

// a ring of six atoms with bonds, and one more bonded to each
#declare Carbon = rgb <0.35, 0.35, 0.35>;
#declare Oxygen = rgb <0.9, 0.15, 0.1>;
#declare Hydro = rgb <0.9, 0.9, 0.9>;
union {
  #declare I = 0;
  #while (I < 6)
    #declare A = radians(60 * I);
    #declare B = radians(60 * (I + 1));
    #declare P = <cos(A), sin(A), 0> * 0.8;
    #declare Q = <cos(B), sin(B), 0> * 0.8;
    #declare H = <cos(A), sin(A), 0> * 1.45;
    MOL_atom(P, 0.22, Carbon)
    MOL_bond(P, Q, 0.07, Carbon)
    #if (mod(I, 2) = 0)
      MOL_atom(H, 0.2, Oxygen)
      MOL_bond(P, H, 0.07, Oxygen)
    #else
      MOL_atom(H, 0.14, Hydro)
      MOL_bond(P, H, 0.07, Hydro)
    #end
    #declare I = I + 1;
  #end
  rotate <-30, 20, 0>
  translate <-1.1, 0.2, 0>
}

// a surface patch: a bumpy sheet of smooth triangles coloured by height
#macro Height(U, V) (0.25 * sin(3 * U) * cos(2 * V)) #end
#macro Surf(U, V) <U, V, Height(U, V)> #end
#macro SurfN(U, V)
  vnormalize(<-0.75 * cos(3 * U) * cos(2 * V), 0.5 * sin(3 * U) * sin(2 * V), 1>)
#end
#macro Colour(U, V)
  #local H = Height(U, V) / 0.25 * 0.5 + 0.5;
  rgb <H, 0.3, 1 - H>
#end
#if (MOL_clip[0] = 0)
union {
  #declare N = 8;
  #declare J = 0;
  #while (J < N)
    #declare I = 0;
    #while (I < N)
      #declare U0 = I / N * 1.6; #declare U1 = (I + 1) / N * 1.6;
      #declare V0 = J / N * 1.6; #declare V1 = (J + 1) / N * 1.6;
      MOL_tricolor(Surf(U0, V0), Surf(U1, V0), Surf(U1, V1),
                   SurfN(U0, V0), SurfN(U1, V0), SurfN(U1, V1),
                   Colour(U0, V0), Colour(U1, V0), Colour(U1, V1))
      MOL_tricolor(Surf(U0, V0), Surf(U1, V1), Surf(U0, V1),
                   SurfN(U0, V0), SurfN(U1, V1), SurfN(U0, V1),
                   Colour(U0, V0), Colour(U1, V1), Colour(U0, V1))
      #declare I = I + 1;
    #end
    #declare J = J + 1;
  #end
  rotate <-50, 0, 20>
  translate <0.9, -0.9, 0>
}
#end
