// textures.inc: scry's library of ready-made pigments, textures,
// finishes and materials.
//
// Provides the names of POV-Ray 3.7's textures.inc, so that scenes find
// the textures they expect.  Includes finish.inc.
//
// scry's own work.  The plain values (glass colours and finishes, metal
// colours and finishes, iors) are the facts POV-Ray documents.  The
// patterned names (stones, skies, woods, Brass_Valley, Rust, Rusty_Iron,
// Cork, Lightning, Starfield, the stripes, gradients and Water) are our
// own definitions, the same in character as POV-Ray's of the same name:
// the same pattern family and a palette measured from POV-Ray's render
// of its definition (mean and spread of each colour, the share let
// through), with our own colour maps, turbulence, scale and layers.
// tests/library-gen.py writes most of them from tests/library-palette.txt
// (tests/library-calibrate remakes the palette); the few after the
// generated block are written by hand.  tests/library.tap compares their
// image statistics with POV-Ray's.
//   stones     Jade, Red_Marble, White_Marble, Blood_Marble, Blue_Agate,
//              Sapphire_Agate, Brown_Agate, Pink_Granite (pigments, each
//              with its NAME_Map colour map where it has one), and
//              PinkAlabaster (a layered texture)
//   skies      Blue_Sky (and Blue_Sky_Map), Bright_Blue_Sky, Blue_Sky2,
//              Blue_Sky3, Blood_Sky, Apocalypse, Clouds, FBM_Clouds
//              (pigments) and Shadow_Clouds (layered texture)
//   woods      Cherry_Wood, Pine_Wood, Dark_Wood, Tan_Wood, White_Wood,
//              Tom_Wood, DMFWood1 ... DMFWood5, DMFLightOak, DMFDarkOak
//              (pigments: the grain runs along z, rings about it) and
//              DMFWood6, EMBWood1, Yellow_Pine, Rosewood, Sandalwood
//              (layered textures)
//   glass      Glass_Finish, Glass_Interior; textures Glass, Glass2,
//              Glass3, Green_Glass, NBglass, NBoldglass, NBwinebottle,
//              NBbeerbottle, Ruby_Glass, Dark_Green_Glass, Yellow_Glass,
//              Orange_Glass, Vicks_Bottle_Glass, each with an M_ material
//              that adds Glass_Interior (M_Glass ... M_Vicks_Bottle_Glass)
//   metals     finishes Metal, SilverFinish, Metallic_Finish; textures
//              Chrome_Texture, Brass_Texture, Gold_Texture,
//              Bronze_Texture, Copper_Texture, Silver_Texture (and the
//              same as NAME_Metal), Polished_Chrome, Polished_Brass,
//              New_Brass, Spun_Brass, Brushed_Aluminum, Silver1 ... 3
//              (colours Silver1_Colour ... 3), Brass_Valley, Rust,
//              Rusty_Iron, Soft_Silver, New_Penny, Tinny_Brass,
//              Gold_Nugget, Aluminum, Bright_Bronze
//   others     Candy_Cane, Peel, Y_Gradient, X_Gradient (pigments);
//              Water, Water_Int, M_Water; Cork; Lightning1, Lightning2
//              (with Lightning_CMap1, 2); Starfield
//   pattern macros  Irregular_Bricks_Ptrn(Mortar, XScale, Variation,
//              Roundness) (a function), Hex_Tiles_Ptrn(), Tiles_Ptrn(),
//              Star_Ptrn(Radius, Points, Skip) (pattern items)

#ifndef (Textures_Inc_Temp)
#declare Textures_Inc_Temp = version;
#version 3.5;

#include "finish.inc"
#ifdef (View_POV_Include_Stack)
  #debug "including textures.inc\n"
#end

// ======================================================================
// Glass.  The textures colour the glass by filter; the M_ materials add
// the interior (ior 1.5) that makes them refract.  For more realistic
// glass see glass.inc (clear pigment, fade_color in the interior).
// ======================================================================

#declare Glass_Finish = finish { ambient 0 diffuse 0 specular 1 roughness 0.001
  reflection 0.1 }
#declare Glass_Interior = interior { ior 1.5 }

#declare Glass = texture { pigment { rgbf <1, 1, 1, 0.7> } finish { Glass_Finish } }
#declare M_Glass = material { texture { Glass } interior { Glass_Interior } }

#declare Glass2 = texture { pigment { rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 reflection 0.5 phong 0.3 phong_size 60 } }
#declare M_Glass2 = material { texture { Glass2 } interior { Glass_Interior } }

#declare Glass3 = texture { pigment { rgbf <0.98, 0.98, 0.98, 0.9> }
  finish { ambient 0.1 diffuse 0.1 reflection 0.1 specular 0.8 roughness 0.0003
           phong 1 phong_size 400 } }
#declare M_Glass3 = material { texture { Glass3 } interior { Glass_Interior } }

#declare Green_Glass = texture { Glass3 pigment { rgbf <0.8, 1, 0.95, 0.9> } }
#declare M_Green_Glass = material { texture { Green_Glass } interior { Glass_Interior } }

// Norm Bowler's glass and the tinted glasses made from it.
#declare NBglass = texture { pigment { rgbf <0.98, 1, 0.99, 0.75> }
  finish { ambient 0.1 diffuse 0.1 reflection 0.25 specular 1 roughness 0.001 } }
#declare M_NB_Glass = material { texture { NBglass } interior { Glass_Interior } }

#declare NBoldglass = texture { NBglass pigment { rgbf <0.8, 0.9, 0.85, 0.85> } }
#declare M_NB_Old_Glass = material { texture { NBoldglass } interior { Glass_Interior } }

#declare NBwinebottle = texture { NBglass pigment { rgbf <0.4, 0.72, 0.4, 0.6> } }
#declare M_NB_Winebottle_Glass = material { texture { NBwinebottle } interior { Glass_Interior } }

#declare NBbeerbottle = texture { NBglass pigment { rgbf <0.7, 0.5, 0.1, 0.6> } }
#declare M_NB_Beerbottle_Glass = material { texture { NBbeerbottle } interior { Glass_Interior } }

#declare Ruby_Glass = texture { NBglass pigment { rgbf <0.9, 0.1, 0.2, 0.8> } }
#declare M_Ruby_Glass = material { texture { Ruby_Glass } interior { Glass_Interior } }

#declare Dark_Green_Glass = texture { NBglass pigment { rgbf <0.1, 0.7, 0.8, 0.8> } }
#declare M_Dark_Green_Glass = material { texture { Dark_Green_Glass } interior { Glass_Interior } }

#declare Yellow_Glass = texture { NBglass pigment { rgbf <0.8, 0.8, 0.2, 0.8> } }
#declare M_Yellow_Glass = material { texture { Yellow_Glass } interior { Glass_Interior } }

#declare Orange_Glass = texture { NBglass pigment { rgbf <1, 0.5, 0, 0.8> } }
#declare M_Orange_Glass = material { texture { Orange_Glass } interior { Glass_Interior } }

#declare Vicks_Bottle_Glass = texture { NBglass pigment { rgbf <0.1, 0.15, 0.5, 0.9> } }
#declare M_Vicks_Bottle_Glass = material { texture { Vicks_Bottle_Glass } interior { Glass_Interior } }

// ======================================================================
// Metals
// ======================================================================

#declare Metal = finish { metallic ambient 0.2 diffuse 0.7 brilliance 6
  reflection 0.25 phong 0.75 phong_size 80 }

#declare Chrome_Texture = texture { pigment { rgb 0.658824 }
  finish { ambient 0.3 diffuse 0.7 reflection 0.15 brilliance 8 specular 0.8
           roughness 0.1 } }
// The colours of colors.inc's Brass, BrightGold, Bronze, Copper, Silver.
#declare Brass_Texture  = texture { pigment { rgb <0.71, 0.65, 0.26> } finish { Metal } }
#declare Gold_Texture   = texture { pigment { rgb <0.85, 0.85, 0.1> } finish { Metal } }
#declare Bronze_Texture = texture { pigment { rgb <0.55, 0.47, 0.14> } finish { Metal } }
#declare Copper_Texture = texture { pigment { rgb <0.72, 0.45, 0.2> } finish { Metal } }
#declare Silver_Texture = texture { pigment { rgb <0.9, 0.91, 0.98> } finish { Metal } }

#declare Chrome_Metal = texture { Chrome_Texture }
#declare Brass_Metal  = texture { Brass_Texture }
#declare Bronze_Metal = texture { Bronze_Texture }
#declare Gold_Metal   = texture { Gold_Texture }
#declare Silver_Metal = texture { Silver_Texture }
#declare Copper_Metal = texture { Copper_Texture }

// Dark, strongly reflecting chrome and brass.
#declare Polished_Chrome = texture { pigment { rgb 0.2 }
  finish { ambient 0.1 diffuse 0.7 brilliance 6 reflection 0.6 phong 0.8
           phong_size 120 } }
#declare Polished_Brass = texture { pigment { rgb <0.578, 0.422, 0.195> }
  finish { metallic ambient 0.1 diffuse 0.8 brilliance 6 reflection 0.4
           phong 0.8 phong_size 120 } }

#declare New_Brass = texture { pigment { rgb <0.7, 0.56, 0.37> }
  finish { ambient 0.35 diffuse 1 brilliance 15 phong 0.41 phong_size 5 } }

#declare SilverFinish = finish { metallic ambient 0.25 diffuse 0.65
  reflection 0.45 brilliance 6 phong 1 phong_size 100 }
#declare Silver1_Colour = rgb <0.94, 0.93, 0.83>;
#declare Silver2_Colour = rgb <0.94, 0.93, 0.86>;
#declare Silver3_Colour = rgb <0.94, 0.93, 0.9>;
#declare Silver1 = texture { pigment { Silver1_Colour } finish { SilverFinish } }
#declare Silver2 = texture { pigment { Silver2_Colour } finish { SilverFinish } }
#declare Silver3 = texture { pigment { Silver3_Colour } finish { SilverFinish } }

// Dan Farmer's metals: one metallic finish in several colours.
#declare Soft_Silver = texture { pigment { Silver1_Colour }
  finish { metallic ambient 0.2 diffuse 0.35 specular 0.85 roughness 0.01
           reflection 0.45 brilliance 1.5 } }
#declare Metallic_Finish = finish { metallic ambient 0.1 diffuse 0.65
  specular 0.85 roughness 0.01 reflection 0.45 brilliance 1.5 }
#declare New_Penny     = texture { pigment { rgb <0.6, 0.45, 0.4> } finish { Metallic_Finish } }
#declare Tinny_Brass   = texture { pigment { rgb <0.7, 0.56, 0.37> } finish { Metallic_Finish } }
#declare Gold_Nugget   = texture { pigment { rgb <0.5, 0.35, 0.25> } finish { Metallic_Finish } }
#declare Aluminum      = texture { pigment { rgb <0.55, 0.5, 0.45> } finish { Metallic_Finish } }
#declare Bright_Bronze = texture { pigment { rgb <0.36, 0.28, 0.2> } finish { Metallic_Finish } }

// ======================================================================
// Others
// ======================================================================

#declare Water_Int = interior { ior 1.33 }

// ======================================================================
// The patterned names: scry's own definitions, written by
// tests/library-gen.py from tests/library-palette.txt (see the top of
// this file); do not edit them here, edit the generator and run it.
// ======================================================================
// ---- generated by tests/library-gen.py
#declare Jade_Map = color_map { [0.000 rgb <0.097, 0.634, 0.097>] [0.300 rgb <0.000, 0.251, 0.000>] [0.550 rgb <0.097, 0.634, 0.097>] [0.800 rgb <0.006, 0.251, 0.006>] [1.000 rgb <0.097, 0.634, 0.097>] }
#declare Jade = pigment { marble turbulence 0.71 octaves 5 scale 0.74 rotate z * -26 color_map { [0.000 rgb <0.104, 0.647, 0.104>] [0.300 rgb <0.000, 0.262, 0.000>] [0.550 rgb <0.104, 0.647, 0.104>] [0.800 rgb <0.007, 0.262, 0.007>] [1.000 rgb <0.104, 0.647, 0.104>] } }
#declare Red_Marble_Map = color_map { [0.000 rgb <0.797, 0.831, 0.639>] [0.300 rgb <0.797, 0.250, 0.281>] [0.550 rgb <0.797, 0.831, 0.639>] [0.800 rgb <0.797, 0.250, 0.281>] [1.000 rgb <0.797, 0.831, 0.639>] }
#declare Red_Marble = pigment { marble turbulence 0.92 octaves 5 scale 0.58 rotate z * 26 color_map { [0.000 rgb <0.797, 0.891, 0.669>] [0.300 rgb <0.797, 0.272, 0.293>] [0.550 rgb <0.797, 0.891, 0.669>] [0.800 rgb <0.797, 0.272, 0.293>] [1.000 rgb <0.797, 0.891, 0.669>] } }
#declare White_Marble_Map = color_map { [0.000 rgb <0.960, 0.960, 0.960>] [0.300 rgb <0.300, 0.300, 0.300>] [0.550 rgb <0.960, 0.960, 0.960>] [0.800 rgb <0.300, 0.300, 0.300>] [1.000 rgb <0.960, 0.960, 0.960>] }
#declare White_Marble = pigment { marble turbulence 1.08 octaves 5 scale 0.79 rotate z * 20 color_map { [0.000 rgb <1.000, 1.000, 1.000>] [0.300 rgb <0.440, 0.440, 0.440>] [0.550 rgb <1.000, 1.000, 1.000>] [0.800 rgb <0.189, 0.189, 0.189>] [1.000 rgb <1.000, 1.000, 1.000>] } }
#declare Blood_Marble_Map = color_map { [0.000 rgb <0.000, 0.361, 0.361>] [0.742 rgb <0.000, 0.361, 0.361>] [0.756 rgb <0.070, 0.361, 0.361>] [0.792 rgb <0.247, 0.103, 0.103>] [0.806 rgb <0.247, 0.000, 0.000>] [1.000 rgb <0.247, 0.000, 0.000>] }
#declare Blood_Marble = pigment { marble turbulence 0.76 octaves 5 scale 0.82 rotate z * -16 color_map { [0.000 rgb <0.000, 0.339, 0.339>] [0.675 rgb <0.000, 0.339, 0.339>] [0.725 rgb <0.000, 0.000, 0.000>] [0.830 rgb <0.000, 0.000, 0.000>] [0.880 rgb <0.427, 0.000, 0.000>] [1.000 rgb <0.427, 0.000, 0.000>] } }
#declare Blue_Agate_Map = color_map { [0.000 rgb <0.124, 0.124, 0.214>] [0.250 rgb <0.245, 0.245, 0.410>] [0.500 rgb <0.366, 0.366, 0.607>] [0.750 rgb <0.245, 0.245, 0.410>] [1.000 rgb <0.124, 0.124, 0.214>] }
#declare Blue_Agate = pigment { agate agate_turb 0.77 scale 0.86 color_map { [0.000 rgb <0.128, 0.128, 0.232>] [0.250 rgb <0.261, 0.261, 0.439>] [0.500 rgb <0.395, 0.395, 0.647>] [0.750 rgb <0.261, 0.261, 0.439>] [1.000 rgb <0.128, 0.128, 0.232>] } }
#declare Sapphire_Agate_Map = color_map { [0.000 rgb <0.000, 0.000, 0.413>] [0.250 rgb <0.000, 0.000, 0.676>] [0.500 rgb <0.000, 0.000, 0.939>] [0.750 rgb <0.000, 0.000, 0.676>] [1.000 rgb <0.000, 0.000, 0.413>] }
#declare Sapphire_Agate = pigment { agate agate_turb 0.47 scale 0.84 color_map { [0.000 rgb <0.000, 0.000, 0.384>] [0.250 rgb <0.000, 0.000, 0.653>] [0.500 rgb <0.000, 0.000, 0.921>] [0.750 rgb <0.000, 0.000, 0.653>] [1.000 rgb <0.000, 0.000, 0.384>] } }
#declare Brown_Agate_Map = color_map { [0.000 rgb <0.094, 0.071, 0.049>] [0.250 rgb <0.700, 0.440, 0.296>] [0.500 rgb <1.000, 0.933, 0.662>] [0.750 rgb <0.700, 0.440, 0.296>] [1.000 rgb <0.094, 0.071, 0.049>] }
#declare Brown_Agate = pigment { agate agate_turb 0.66 scale 0.72 color_map { [0.000 rgb <0.259, 0.179, 0.090>] [0.250 rgb <0.938, 0.564, 0.376>] [0.500 rgb <1.000, 0.949, 0.662>] [0.750 rgb <0.938, 0.564, 0.376>] [1.000 rgb <0.259, 0.179, 0.090>] } }
#declare Pink_Granite_Map = color_map { [0.000 rgb <0.809, 0.604, 0.627>] [0.456 rgb <0.809, 0.604, 0.627>] [0.506 rgb <0.809, 0.604, 0.000>] [0.563 rgb <0.809, 0.604, 0.000>] [0.576 rgb <0.809, 0.442, 0.000>] [0.613 rgb <0.217, 0.000, 0.000>] [0.626 rgb <0.000, 0.000, 0.000>] [1.000 rgb <0.000, 0.000, 0.000>] }
#declare Pink_Granite = pigment { granite turbulence 0.20 scale 0.93 color_map { [0.000 rgb <0.820, 0.721, 0.764>] [0.327 rgb <0.820, 0.721, 0.764>] [0.341 rgb <0.820, 0.721, 0.550>] [0.347 rgb <0.820, 0.635, 0.459>] [0.377 rgb <0.328, 0.202, 0.000>] [0.391 rgb <0.098, 0.000, 0.000>] [0.397 rgb <0.000, 0.000, 0.000>] [1.000 rgb <0.000, 0.000, 0.000>] } }
#declare PinkAlabaster = texture { pigment { marble turbulence 1.05 octaves 5 scale 0.66 rotate z * 3 color_map { [0.000 rgb <0.908, 0.807, 0.807>] [0.300 rgb <0.691, 0.608, 0.608>] [0.550 rgb <0.908, 0.807, 0.807>] [0.800 rgb <0.691, 0.608, 0.608>] [1.000 rgb <0.908, 0.807, 0.807>] } } finish { ambient 0.100 diffuse 0.6 phong 0.5 phong_size 80 } }
#declare Blue_Sky_Map = color_map { [0.000 rgb <0.528, 0.528, 0.595>] [0.350 rgb <0.528, 0.528, 0.595>] [0.650 rgb <0.214, 0.214, 0.425>] [1.000 rgb <0.214, 0.214, 0.425>] }
#declare Blue_Sky = pigment { bozo turbulence 0.73 scale <0.34, 0.20, 0.32> color_map { [0.000 rgb <0.383, 0.383, 0.560>] [0.350 rgb <0.383, 0.383, 0.560>] [0.650 rgb <0.168, 0.168, 0.465>] [1.000 rgb <0.168, 0.168, 0.465>] } }
#declare Bright_Blue_Sky = pigment { bozo turbulence 0.88 scale <0.40, 0.21, 0.32> color_map { [0.000 rgb <0.758, 0.758, 1.000>] [0.350 rgb <0.758, 0.758, 1.000>] [0.650 rgb <0.361, 0.361, 0.999>] [1.000 rgb <0.361, 0.361, 0.999>] } }
#declare Blue_Sky2 = pigment { bozo turbulence 0.85 scale <0.31, 0.27, 0.35> color_map { [0.000 rgb <0.736, 0.736, 1.000>] [0.492 rgb <0.736, 0.736, 1.000>] [0.542 rgb <0.000, 0.000, 1.000>] [1.000 rgb <0.000, 0.000, 1.000>] } }
#declare Blue_Sky3 = pigment { bozo turbulence 0.82 scale <0.18, 0.14, 0.17> color_map { [0.000 rgb <0.000, 0.000, 1.000>] [0.505 rgb <0.000, 0.000, 1.000>] [0.555 rgb <0.350, 0.350, 1.000>] [1.000 rgb <0.350, 0.350, 1.000>] } }
#declare Blood_Sky = pigment { bozo turbulence 0.89 scale <0.39, 0.27, 0.35> color_map { [0.000 rgb <0.725, 0.479, 0.000>] [0.350 rgb <0.725, 0.479, 0.000>] [0.650 rgb <0.265, 0.119, 0.000>] [1.000 rgb <0.265, 0.119, 0.000>] } }
#declare Apocalypse = pigment { bozo turbulence 0.87 scale <0.39, 0.27, 0.38> color_map { [0.000 rgb <0.555, 0.000, 0.394>] [0.350 rgb <0.555, 0.000, 0.394>] [0.650 rgb <0.157, 0.000, 0.228>] [1.000 rgb <0.157, 0.000, 0.228>] } }
#declare Clouds = pigment { bozo turbulence 0.65 scale <0.34, 0.27, 0.36> color_map { [0.000 rgbt <0.858, 0.858, 0.858, 0.463>] [0.350 rgbt <0.858, 0.858, 0.858, 0.463>] [0.650 rgbt <0.858, 0.858, 0.858, 1.000>] [1.000 rgbt <0.858, 0.858, 0.858, 1.000>] } }
#declare FBM_Clouds = pigment { bozo turbulence 0.89 scale <0.31, 0.23, 0.35> color_map { [0.000 rgbt <0.868, 0.868, 0.868, 0.465>] [0.356 rgbt <0.868, 0.868, 0.868, 0.465>] [0.656 rgbt <0.868, 0.868, 0.868, 1.000>] [1.000 rgbt <0.868, 0.868, 0.868, 1.000>] } }
#declare Shadow_Clouds = texture { pigment { bozo turbulence 0.82 scale <0.35, 0.28, 0.33> color_map { [0.000 rgb <0.579, 0.647, 0.706>] [0.350 rgb <0.579, 0.647, 0.706>] [0.650 rgb <0.201, 0.427, 0.508>] [1.000 rgb <0.201, 0.427, 0.508>] } } finish { ambient 1 diffuse 0 } }
#declare Cherry_Wood = pigment { wood turbulence <0.021, 0.026, 0.251> octaves 4 scale <0.119, 0.143, 1> rotate <2.8, -1.7, 0> color_map { [0.000 rgb <0.595, 0.269, 0.170>] [0.220 rgb <0.887, 0.441, 0.294>] [0.500 rgb <0.595, 0.269, 0.170>] [0.780 rgb <0.303, 0.097, 0.045>] [1.000 rgb <0.595, 0.269, 0.170>] } }
#declare Pine_Wood = pigment { wood turbulence <0.022, 0.031, 0.225> octaves 4 scale <0.146, 0.119, 1> rotate <2.6, 1.6, 0> color_map { [0.000 rgb <1.000, 0.662, 0.181>] [0.220 rgb <1.000, 0.952, 0.421>] [0.500 rgb <1.000, 0.662, 0.181>] [0.780 rgb <0.432, 0.372, 0.031>] [1.000 rgb <1.000, 0.662, 0.181>] } }
#declare Dark_Wood = pigment { wood turbulence <0.046, 0.048, 0.119> octaves 3 scale <0.107, 0.127, 1> rotate <3.2, 0.7, 0> color_map { [0.000 rgb <0.403, 0.224, 0.049>] [0.220 rgb <0.538, 0.330, 0.059>] [0.500 rgb <0.403, 0.224, 0.049>] [0.780 rgb <0.268, 0.118, 0.038>] [1.000 rgb <0.403, 0.224, 0.049>] } }
#declare Tan_Wood = pigment { wood turbulence <0.030, 0.041, 0.126> octaves 3 scale <0.076, 0.084, 1> rotate <3.6, 0.6, 0> color_map { [0.000 rgb <0.862, 0.550, 0.278>] [0.220 rgb <1.000, 0.753, 0.357>] [0.500 rgb <0.862, 0.550, 0.278>] [0.780 rgb <0.491, 0.347, 0.199>] [1.000 rgb <0.862, 0.550, 0.278>] } }
#declare White_Wood = pigment { wood turbulence <0.042, 0.035, 0.153> octaves 4 scale <0.081, 0.095, 1> rotate <1.6, 0.1, 0> color_map { [0.000 rgb <0.963, 0.704, 0.509>] [0.220 rgb <1.000, 0.937, 0.746>] [0.500 rgb <0.963, 0.704, 0.509>] [0.780 rgb <0.667, 0.470, 0.273>] [1.000 rgb <0.963, 0.704, 0.509>] } }
#declare Tom_Wood = pigment { wood turbulence <0.053, 0.055, 0.117> octaves 5 scale <0.157, 0.187, 1> rotate <3.3, 2.6, 0> color_map { [0.000 rgb <0.653, 0.270, 0.000>] [0.220 rgb <0.838, 0.380, 0.000>] [0.500 rgb <0.653, 0.270, 0.000>] [0.780 rgb <0.469, 0.160, 0.000>] [1.000 rgb <0.653, 0.270, 0.000>] } }
#declare DMFWood1 = pigment { wood turbulence <0.037, 0.035, 0.206> octaves 5 scale <0.074, 0.079, 1> rotate <3.1, 0.2, 0> color_map { [0.000 rgb <0.451, 0.225, 0.135>] [0.220 rgb <0.622, 0.310, 0.187>] [0.500 rgb <0.451, 0.225, 0.135>] [0.780 rgb <0.280, 0.140, 0.084>] [1.000 rgb <0.451, 0.225, 0.135>] } }
#declare DMFWood2 = pigment { wood turbulence <0.054, 0.029, 0.293> octaves 5 scale <0.151, 0.149, 1> rotate <1.7, -2.8, 0> color_map { [0.000 rgb <0.471, 0.316, 0.206>] [0.220 rgb <0.531, 0.381, 0.270>] [0.500 rgb <0.471, 0.316, 0.206>] [0.780 rgb <0.411, 0.251, 0.142>] [1.000 rgb <0.471, 0.316, 0.206>] } }
#declare DMFWood3 = pigment { wood turbulence <0.039, 0.049, 0.142> octaves 3 scale <0.141, 0.115, 1> rotate <2.3, 2.8, 0> color_map { [0.000 rgb <0.298, 0.099, 0.049>] [0.220 rgb <0.418, 0.140, 0.069>] [0.500 rgb <0.298, 0.099, 0.049>] [0.780 rgb <0.178, 0.058, 0.030>] [1.000 rgb <0.298, 0.099, 0.049>] } }
#declare DMFWood4 = pigment { wood turbulence <0.049, 0.036, 0.205> octaves 3 scale <0.070, 0.075, 1> rotate <2.2, -0.7, 0> color_map { [0.000 rgb <0.748, 0.503, 0.251>] [0.220 rgb <0.915, 0.618, 0.309>] [0.500 rgb <0.748, 0.503, 0.251>] [0.780 rgb <0.582, 0.388, 0.194>] [1.000 rgb <0.748, 0.503, 0.251>] } }
#declare DMFWood5 = pigment { wood turbulence <0.041, 0.054, 0.156> octaves 4 scale <0.130, 0.114, 1> rotate <2.8, 1.5, 0> color_map { [0.000 rgb <0.274, 0.085, 0.044>] [0.220 rgb <0.302, 0.102, 0.051>] [0.500 rgb <0.274, 0.085, 0.044>] [0.780 rgb <0.245, 0.067, 0.037>] [1.000 rgb <0.274, 0.085, 0.044>] } }
#declare DMFWood6 = texture { pigment { wood turbulence <0.044, 0.058, 0.362> octaves 4 scale <0.130, 0.148, 1> rotate <1.1, -1.7, 0> color_map { [0.000 rgb <0.814, 0.562, 0.400>] [0.220 rgb <1.000, 0.710, 0.506>] [0.500 rgb <0.814, 0.562, 0.400>] [0.780 rgb <0.579, 0.414, 0.295>] [1.000 rgb <0.814, 0.562, 0.400>] } } finish { ambient 0.174 diffuse 0.6 phong 0.3 phong_size 30 } normal { wood 0.04 scale <0.08, 0.08, 1> } }
#declare DMFLightOak = pigment { wood turbulence <0.028, 0.033, 0.357> octaves 3 scale <0.096, 0.099, 1> rotate <1.6, 0.2, 0> color_map { [0.000 rgb <0.470, 0.316, 0.205>] [0.220 rgb <0.531, 0.382, 0.271>] [0.500 rgb <0.470, 0.316, 0.205>] [0.780 rgb <0.410, 0.250, 0.140>] [1.000 rgb <0.470, 0.316, 0.205>] } }
#declare DMFDarkOak = pigment { wood turbulence <0.057, 0.039, 0.111> octaves 3 scale <0.152, 0.175, 1> rotate <1.1, -2.6, 0> color_map { [0.000 rgb <0.448, 0.223, 0.134>] [0.220 rgb <0.625, 0.311, 0.188>] [0.500 rgb <0.448, 0.223, 0.134>] [0.780 rgb <0.271, 0.135, 0.081>] [1.000 rgb <0.448, 0.223, 0.134>] } }
#declare EMBWood1 = texture { pigment { wood turbulence <0.037, 0.022, 0.313> octaves 3 scale <0.127, 0.146, 1> rotate <3.3, 0.7, 0> color_map { [0.000 rgb <0.791, 0.566, 0.342>] [0.220 rgb <1.000, 0.791, 0.490>] [0.500 rgb <0.791, 0.566, 0.342>] [0.780 rgb <0.496, 0.341, 0.194>] [1.000 rgb <0.791, 0.566, 0.342>] } } finish { ambient 0.102 diffuse 0.6 phong 0.3 phong_size 30 } normal { wood 0.04 scale <0.08, 0.08, 1> } }
#declare Yellow_Pine = texture { pigment { wood turbulence <0.021, 0.025, 0.211> octaves 4 scale <0.099, 0.114, 1> rotate <2.5, -2.1, 0> color_map { [0.000 rgb <0.756, 0.596, 0.233>] [0.220 rgb <0.883, 0.773, 0.348>] [0.500 rgb <0.756, 0.596, 0.233>] [0.780 rgb <0.630, 0.419, 0.117>] [1.000 rgb <0.756, 0.596, 0.233>] } } finish { ambient 0.100 diffuse 0.6 phong 0.3 phong_size 30 } normal { wood 0.04 scale <0.08, 0.08, 1> } }
#declare Rosewood = texture { pigment { wood turbulence <0.054, 0.027, 0.291> octaves 5 scale <0.098, 0.098, 1> rotate <1.9, 0.5, 0> color_map { [0.000 rgb <0.427, 0.240, 0.170>] [0.220 rgb <0.738, 0.412, 0.292>] [0.500 rgb <0.427, 0.240, 0.170>] [0.780 rgb <0.115, 0.067, 0.047>] [1.000 rgb <0.427, 0.240, 0.170>] } } finish { ambient 0.100 diffuse 0.6 phong 0.3 phong_size 30 } normal { wood 0.04 scale <0.08, 0.08, 1> } }
#declare Sandalwood = texture { pigment { wood turbulence <0.054, 0.059, 0.145> octaves 4 scale <0.134, 0.131, 1> rotate <2.8, -0.7, 0> color_map { [0.000 rgb <0.705, 0.626, 0.468>] [0.220 rgb <0.768, 0.702, 0.566>] [0.500 rgb <0.705, 0.626, 0.468>] [0.780 rgb <0.642, 0.550, 0.370>] [1.000 rgb <0.705, 0.626, 0.468>] } } finish { ambient 0.100 diffuse 0.6 phong 0.3 phong_size 30 } normal { wood 0.04 scale <0.08, 0.08, 1> } }
#declare Brass_Valley = texture { pigment { granite turbulence 0.30 scale 0.81 color_map { [0.000 rgb <0.546, 0.418, 0.412>] [0.150 rgb <0.036, 0.029, 0.028>] [0.300 rgb <0.135, 0.123, 0.118>] [0.500 rgb <0.135, 0.123, 0.118>] [0.700 rgb <0.546, 0.418, 0.412>] [1.000 rgb <0.036, 0.029, 0.028>] } } finish { ambient 0.100 diffuse 0.6 } }
#declare Rust = texture { pigment { granite turbulence 0.30 scale 0.80 color_map { [0.000 rgb <0.634, 0.272, 0.170>] [0.498 rgb <0.634, 0.272, 0.170>] [0.548 rgb <0.634, 0.272, 0.000>] [0.724 rgb <0.634, 0.272, 0.000>] [0.774 rgb <0.634, 0.000, 0.000>] [0.910 rgb <0.634, 0.000, 0.000>] [0.960 rgb <0.000, 0.000, 0.000>] [1.000 rgb <0.000, 0.000, 0.000>] } } finish { ambient 0.100 diffuse 0.6 } }
#declare Rusty_Iron = texture { pigment { granite turbulence 0.46 scale 0.98 color_map { [0.000 rgb <0.909, 0.845, 0.371>] [0.150 rgb <0.351, 0.166, 0.026>] [0.300 rgb <0.611, 0.483, 0.117>] [0.500 rgb <0.611, 0.483, 0.117>] [0.700 rgb <0.909, 0.845, 0.371>] [1.000 rgb <0.351, 0.166, 0.026>] } } finish { ambient 0.100 diffuse 0.6 } }
#declare Cork = texture { pigment { granite turbulence 0.30 scale 0.86 color_map { [0.000 rgb <1.000, 0.979, 0.767>] [0.150 rgb <0.591, 0.452, 0.362>] [0.300 rgb <0.892, 0.698, 0.551>] [0.500 rgb <0.892, 0.698, 0.551>] [0.700 rgb <1.000, 0.979, 0.767>] [1.000 rgb <0.591, 0.452, 0.362>] } } finish { ambient 0.234 diffuse 0.6 } }
#declare Lightning_CMap1 = color_map { [0.000 rgbt <0.183, 0.073, 0.226, 0.564>] [0.550 rgbt <0.183, 0.073, 0.226, 0.564>] [0.700 rgbt <1.000, 1.000, 1.000, 0.564>] [0.850 rgbt <0.183, 0.073, 0.226, 0.564>] [1.000 rgbt <0.183, 0.073, 0.226, 0.564>] }
#declare Lightning1 = texture { pigment { marble turbulence 0.52 octaves 6 scale 1.08 color_map { [0.000 rgbt <0.239, 0.095, 0.295, 0.522>] [0.550 rgbt <0.239, 0.095, 0.295, 0.522>] [0.700 rgbt <1.000, 1.000, 1.000, 0.522>] [0.850 rgbt <0.239, 0.095, 0.295, 0.522>] [1.000 rgbt <0.239, 0.095, 0.295, 0.522>] } } finish { ambient 1 diffuse 0 } }
#declare Lightning_CMap2 = color_map { [0.000 rgbt <0.219, 0.100, 0.262, 0.594>] [0.550 rgbt <0.219, 0.100, 0.262, 0.594>] [0.700 rgbt <1.000, 1.000, 1.000, 0.594>] [0.850 rgbt <0.219, 0.100, 0.262, 0.594>] [1.000 rgbt <0.219, 0.100, 0.262, 0.594>] }
#declare Lightning2 = texture { pigment { marble turbulence 0.45 octaves 6 scale 1.13 color_map { [0.000 rgbt <0.453, 0.254, 0.531, 0.624>] [0.550 rgbt <0.453, 0.254, 0.531, 0.624>] [0.700 rgbt <1.000, 1.000, 1.000, 0.624>] [0.850 rgbt <0.453, 0.254, 0.531, 0.624>] [1.000 rgbt <0.453, 0.254, 0.531, 0.624>] } } finish { ambient 1 diffuse 0 } }
#declare Starfield = texture { pigment { granite scale 0.391 color_map { [0 rgb 0] [0.509 rgb 0] [0.544 rgb <0.574, 0.574, 0.574>] [0.579 rgb 0] [1 rgb 0] } } finish { ambient 1 diffuse 0 } }
// ---- end of generated definitions

// Written by hand, same in character as POV-Ray's of these names.
// Diagonal stripes, red and white, a unit apart across x + y; Peel is
// the same stripes in orange with clear between them.
#declare Candy_Cane = pigment { gradient <1, 1, 0>
  color_map { [0 rgb 1] [0.5 rgb 1] [0.5 rgb <1, 0, 0>] [1 rgb <1, 0, 0>] } translate 0.25 * x }
#declare Peel = pigment { gradient <1, 1, 0>
  color_map { [0 rgbf 1] [0.5 rgbf 1] [0.5 rgb <1, 0.5, 0>] [1 rgb <1, 0.5, 0>] } translate 0.25 * x }
// Rainbow-like test gradients: Y_Gradient runs red, blue, green and back
// to red up y; X_Gradient red, blue, white along x.
#declare Y_Gradient = pigment { gradient y
  color_map { [0 rgb <1, 0, 0>] [1/3 rgb <0, 0, 1>] [2/3 rgb <0, 1, 0>] [1 rgb <1, 0, 0>] } }
#declare X_Gradient = pigment { gradient x
  color_map { [0 rgb <1, 0, 0>] [1/3 rgb <0, 0, 1>] [2/3 rgb 1] [1 rgb 1] } }
// Water: a clear, faintly blue surface with small ripples that reflects
// more at grazing angles; M_Water adds the interior (ior 1.33).
#declare Water = texture {
  pigment { rgbf <0, 0, 1, 0.88> }
  normal { ripples 0.6 frequency 8 scale 1.2 }
  finish { reflection { 0.2, 1 fresnel } conserve_energy }
}
#declare M_Water = material { texture { Water } interior { Water_Int } }
// Spun_Brass: New_Brass turned on a lathe, fine rings about the y axis;
// Brushed_Aluminum: bright aluminium with fine streaks along x.
#declare Spun_Brass = texture { New_Brass normal { onion 0.3 scale 0.012 } }
#declare Brushed_Aluminum = texture { pigment { rgb 0.8 }
  normal { bumps 0.5 scale <1.5, 0.004, 0.004> }
  finish { ambient 0.35 diffuse 0.6 specular 0.6 roughness 0.02 reflection 0.15 metallic } }

// ======================================================================
// Pattern macros
// ======================================================================

// Irregular_Bricks_Ptrn(Mortar, XScale, Variation, Roundness): a
// function of x, y, z for a wall of bricks in the x-y plane whose
// lengths vary.  Mortar is the joint thickness (0..1), XScale stretches
// the bricks (not the joints) along x, Variation (0..1) how much the
// lengths vary, Roundness from 0.01 (square) to 1 (round).  0 in the
// joints, up to 1 in the middle of a brick.  It expands to a function
// pattern, so it stands where a pattern name does:
//   pigment { Irregular_Bricks_Ptrn(0.1, 1, 0.5, 0.5)
//             color_map { [0.01 rgb 0.9] [0.01 rgb 0.6] } }
// Each row's joints are a triangle-wave gradient along x, bent by
// turbulence and shifted row by row; the rows a triangle wave in y.
// (scry needs the comma in "planar z, 0", which POV-Ray does not.)
#macro Irregular_Bricks_Ptrn(T, S, V, R)
  #local Tex_Along_ = function {
    pattern { gradient x triangle_wave
      warp { turbulence V * x octaves 1 }
      warp { planar z, 0 }
      warp { repeat z offset <0.5, 5, 0> }
      rotate -90 * x }
  }
  #local Tex_Across_ = function { pattern { gradient y triangle_wave translate 0.5 * y } }
  function {
    pow(1 - min(1, pow(Tex_Along_(x / S, y, z) * (1 + T / S), 2 / R)
                 + pow(Tex_Across_(x / S, y, z) * (1 + T), 2 / R)), R / 2)
  }
#end

// Hex_Tiles_Ptrn(): a pattern of hexagonal tiles in the x-z plane, 0 at
// the joints, 1 at the tile centres, for use as a pattern:
//   pigment { Hex_Tiles_Ptrn() color_map { ... } }
// Six gradients turned about y make each tile, three tiles side by side
// are repeated over the plane.
#macro Hex_Tiles_Ptrn()
  #local Tex_Ramp_ = pigment { gradient x color_map { [0 rgb 1] [1 rgb 0] }
                               scale sqrt(3) / 2 + 0.001 }
  #local Tex_Tile_ = pigment { radial
    pigment_map {
      #for (Side, 0, 5)
        [Side / 6 Tex_Ramp_ rotate (30 + 60 * Side) * y]
        [(Side + 1) / 6 Tex_Ramp_ rotate (30 + 60 * Side) * y]
      #end
    }
  }
  #local H = sqrt(3) / 2;
  pigment_pattern { radial
    pigment_map {
      [0 Tex_Tile_ translate <0.5, 0, -H>] [1/3 Tex_Tile_ translate <0.5, 0, -H>]
      [1/3 Tex_Tile_ translate <-1, 0, 0>] [2/3 Tex_Tile_ translate <-1, 0, 0>]
      [2/3 Tex_Tile_ translate <0.5, 0, H>] [1 Tex_Tile_ translate <0.5, 0, H>]
    }
    translate x
    warp { repeat 1.5 * x flip x }
    warp { repeat 0.5 * sqrt(3) * z flip z }
  }
#end

// Tiles_Ptrn(): square unit tiles in the x-y plane, 0 at the joints, 1
// in the middle (boxed, repeated).
#macro Tiles_Ptrn()
  boxed scale 0.5 translate <0.5, 0.5, 0>
  warp { repeat x } warp { repeat y } warp { planar z, 0 }
#end

// Star_Ptrn(Radius, Points, Skip): a star in the x-z plane, centred on
// the origin, 1 inside and 0 outside: the polygon through Points points
// on a circle of the given radius, each joined to the one Skip places
// on (5 and 2 make the star of the US flag; Skip 1 a regular polygon;
// 0 < Skip < Points / 2).
//   pigment { Star_Ptrn(1, 5, 2) color_map { [0 rgb 1] [1 blue 0.5] } }
#macro Star_Ptrn(SR, NP, SP)
  #local Half_Width = (0.5 - SP / NP) / 2;
  #local Tex_Wedge_ = pigment { radial
    pigment_map { [0.5 - Half_Width rgb 0] [0.5 - Half_Width rgb 1]
                  [0.5 + Half_Width rgb 1] [0.5 + Half_Width rgb 0] }
    translate SR * x
  }
  pigment_pattern { radial
    pigment_map {
      #local Point = 0;
      #while (Point < NP)
        [(Point + 0.5) / NP Tex_Wedge_ rotate Point * 360 / NP * y]
        [(Point + 0.5) / NP Tex_Wedge_ rotate (Point + 1) * 360 / NP * y]
        #local Point = Point + 1;
      #end
    }
    rotate -90 * x + 90 * z
  }
#end

#version Textures_Inc_Temp;
#end
