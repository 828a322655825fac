/* The scene-language grammar.
 *
 * A pure, pull-mode bison parser.  Its yylex is the token source
 * (src/lang/source.c), not flex: flex filled each file's token array once,
 * the source hands the tokens on after resolving directives and macros.
 *
 * Several entry points share this grammar, each selected by a leading
 * pseudo-token (START_...): the whole scene, a #declare value, a directive
 * condition, a macro argument.  The source runs a nested parse through one
 * of them when it meets a directive; pure parsers are reentrant, so that
 * may happen while an outer parse waits for its next token.
 *
 * Timing matters.  A statement's action runs when bison reduces it, and
 * bison reduces without reading a lookahead token only in states with a
 * single possible action ("consistent" states).  Every statement and every
 * entry rule therefore ends on a token after which nothing else can
 * follow: `;` for float, vector, colour and string declarations (as
 * POV-Ray requires) and the closing `}` of a block.  So the source reaches
 * the next directive only after the statement before it has been
 * evaluated.  tests/lang pins this (declare-then-if).
 *
 * Expressions are evaluated as they are reduced (expr.c), the way POV-Ray
 * evaluates them while it reads them: a function call is reduced at its
 * `)`, before the next token is read, so rand() calls happen in the same
 * order as in POV-Ray even next to directives.
 *
 * Keywords: every keyword of POV-Ray 3.7 is declared below with its
 * spelling as the token's alias.  The lexer builds its keyword table from
 * these aliases (lex_keyword, at the end of this file), so this is the
 * only list of keywords.  Keywords that scry does not implement yet are
 * still reserved, as in POV-Ray, and produce "unexpected 'keyword'".
 */

%code top {
#include <config.h>
}

%code requires {
#include "util/arena.h"
#include "lang/ast.h"
#include "lang/diag.h"
#include "lang/fn.h"
#include "lang/value.h"
struct lang;
struct stc_tmpl;
}

%code provides {
/* Keyword and directive tokens are declared as two contiguous ranges, in
 * this file's order; new keywords go inside them. */
#define FIRST_KEYWORD_TOKEN K_AA_LEVEL
#define LAST_KEYWORD_TOKEN K_Z
#define FIRST_DIRECTIVE_TOKEN D_BREAK
#define LAST_DIRECTIVE_TOKEN D_WRITE

void parser_init(void);
int parser_run(struct lang *L);
}

%code {
#include <stdlib.h>
#include <string.h>

#include "lang/eval.h"
#include "lang/eval_mesh.h"
#include "lang/evaltex.h"
#include "lang/expr.h"
#include "lang/fnparse.h"
#include "lang/lang.h"
#include "lang/lex.h"
#include "lang/stcache.h"

/* texture { [uv_mapping] TEXTURE_ID ... }: an identifier anywhere else */
#define TEXTURE_ID_NOT_FIRST                                                  \
  "a texture identifier can come only first in texture { } (or after "      \
  "uv_mapping)"

/* A node's location is that of its first token; an empty rule takes the
 * location of the token before it. */
#define YYLLOC_DEFAULT(cur, rhs, n)                                           \
  do {                                                                        \
    (cur) = (n) ? YYRHSLOC(rhs, 1) : YYRHSLOC(rhs, 0);                        \
  } while (0)

/* The parser's stacks start small and grow on the heap: nested parses
 * run inside each other, and a large stack frame each would limit how
 * deeply macros can call each other. */
#define YYINITDEPTH 32
#define YYSTACK_USE_ALLOCA 0

static int yylex(YYSTYPE *lval, srcloc *loc, struct lang *L);

/* The components of a VECTOR_LIT as the items of a list (coefs). */
static ast_list vector_items(struct lang *L, value v, srcloc at) {
  ast_list l = ast_list_empty();
  for (int i = 0; i < v.dim; i++) {
    value c = value_float(v.u.v[i]);
    l = ast_list_add(l, ast_new(L, AST_VALUE, at, 1, &c, &at));
  }
  return l;
}
static void yyerror(const srcloc *loc, struct lang *L, const char *msg);

#define V1(a) ((value[]){(a)})
#define V2(a, b) ((value[]){(a), (b)})
#define L1(a) ((srcloc[]){(a)})
#define L2(a, b) ((srcloc[]){(a), (b)})
}

%define api.pure full
%define api.location.type {srcloc}
%define parse.error custom
%locations
%param {struct lang *L}

/* The optional commas of POV-Ray's syntax (`sphere { <0,0,0> 1 }` is
 * legal) would make every expression followed by another one ambiguous on
 * `+` and `-`; POV-Ray reads `<1,2,3> -4` as one expression, and so do
 * we: the empty optional comma and the rules that end an expression
 * (colour_head: expr, rgb EXPR...) have the lowest precedence, OPT_COMMA,
 * so bison shifts the operator instead.
 *
 * Thirteen conflicts are allowed, all from optional commas, all resolved
 * by shifting as POV-Ray reads them.  Between array initialiser items:
 * after a function or a spline identifier, '(' calls it (2); after a
 * colour, `red`, `green`, `blue`, `filter` or `transmit` goes on with that
 * colour rather than starting the next item (5 each for the two colour
 * forms).  Between a spline's items: after a spline identifier, '(' calls
 * it (1). */
%expect 13

%union {
  double num;
  value val;
  ast *node;
  ast_list list;
  uint32_t sym;
  int tok;
  fn_node *fnode;
  arena_mark mark;
  const struct stc_tmpl *tmpl;
}

%token END 0 "end of file"
%token <num> NUMBER "number"
%token <val> STRING "string literal"
%token <sym> IDENT "undeclared identifier"
%token <val> NUM_ID "float, vector or color identifier"
%token <val> STRING_ID "string identifier"
%token <val> OBJECT_ID "object identifier"
%token <val> TEXTURE_ID "texture identifier"
%token <val> PIGMENT_ID "pigment identifier"
%token <val> FINISH_ID "finish identifier"
%token <val> NORMAL_ID "normal identifier"
%token <val> COLOUR_MAP_ID "color_map identifier"
%token <val> PIGMENT_MAP_ID "pigment_map identifier"
%token <val> NORMAL_MAP_ID "normal_map identifier"
%token <val> TEXTURE_MAP_ID "texture_map identifier"
%token <val> SLOPE_MAP_ID "slope_map identifier"
%token <val> MATERIAL_ID "material identifier"
%token <val> INTERIOR_ID "interior identifier"
%token <val> TRANSFORM_ID "transform identifier"
%token <val> CAMERA_ID "camera identifier"
%token <val> SKY_SPHERE_ID "sky_sphere identifier"
%token <val> FOG_ID "fog identifier"
%token <val> MACRO_ID "macro identifier"
%token <val> ARRAY_ID "array identifier"
/* <1, 2, 3> after a comma, lexed as one token (lexer.l, vector_literal) */
%token <val> VECTOR_LIT "vector"
/* an object statement read again, as one token (stcache.h) */
%token <tmpl> OBJECT_AST "object statement"
%token UNDEFINED_ELEM "array element that is not defined"
/* Sent by the token source after the last ']' of an array declaration's
 * sizes when no initializer follows, so that the declaration ends without
 * reading (and so running) the next directive. */
%token ARRAY_END "end of the array's sizes"
%token <val> FUNCTION_ID "function identifier"
%token <val> SPLINE_ID "spline identifier"
%token <val> FNPARAM_ID "function parameter"
%token LE "<=" GE ">=" NE "!="

/* Entry points (never in a file). */
%token START_SCENE START_DECL START_COND START_ARG START_FLOAT
%token START_STRING START_FOR START_INDEX START_RANGE START_DEFAULT

/* Directives.  The token source consumes them; the parser never sees one
 * (a directive the source does not know reaches the parser and is
 * reported as unexpected). */
%token D_BREAK "#break" D_CASE "#case" D_DEBUG "#debug" D_DECLARE "#declare"
%token D_DEFAULT "#default" D_ELSE "#else" D_ELSEIF "#elseif" D_END "#end"
%token D_ERROR "#error" D_FCLOSE "#fclose" D_FOPEN "#fopen" D_FOR "#for"
%token D_IF "#if" D_IFDEF "#ifdef" D_IFNDEF "#ifndef" D_INCLUDE "#include"
%token D_LOCAL "#local" D_MACRO "#macro" D_RANGE "#range" D_READ "#read"
%token D_RENDER "#render" D_STATISTICS "#statistics" D_SWITCH "#switch"
%token D_UNDEF "#undef" D_VERSION "#version" D_WARNING "#warning"
%token D_WHILE "#while" D_WRITE "#write"

/* Keywords of POV-Ray 3.7 (reference 3.3.1.2). */
%token K_AA_LEVEL "aa_level" K_AA_THRESHOLD "aa_threshold" K_ABS "abs"
%token K_ABSORPTION "absorption" K_ACCURACY "accuracy" K_ACOS "acos"
%token K_ACOSH "acosh" K_ADAPTIVE "adaptive" K_ADC_BAILOUT "adc_bailout"
%token K_AGATE "agate" K_AGATE_TURB "agate_turb" K_ALBEDO "albedo" K_ALL "all"
%token K_ALL_INTERSECTIONS "all_intersections" K_ALPHA "alpha"
%token K_ALTITUDE "altitude" K_ALWAYS_SAMPLE "always_sample"
%token K_AMBIENT "ambient" K_AMBIENT_LIGHT "ambient_light" K_ANGLE "angle"
%token K_AOI "aoi" K_APERTURE "aperture" K_APPEND "append"
%token K_ARC_ANGLE "arc_angle" K_AREA_ILLUMINATION "area_illumination"
%token K_AREA_LIGHT "area_light" K_ARRAY "array" K_ASC "asc" K_ASCII "ascii"
%token K_ASIN "asin" K_ASINH "asinh" K_ASSUMED_GAMMA "assumed_gamma"
%token K_ATAN "atan" K_ATAN2 "atan2" K_ATANH "atanh" K_AUTOSTOP "autostop"
%token K_AVERAGE "average" K_B_SPLINE "b_spline" K_BACKGROUND "background"
%token K_BEZIER_SPLINE "bezier_spline" K_BICUBIC_PATCH "bicubic_patch"
%token K_BITWISE_AND "bitwise_and" K_BITWISE_OR "bitwise_or"
%token K_BITWISE_XOR "bitwise_xor" K_BLACK_HOLE "black_hole" K_BLOB "blob"
%token K_BLUE "blue" K_BLUR_SAMPLES "blur_samples" K_BOKEH "bokeh"
%token K_BOUNDED_BY "bounded_by" K_BOX "box" K_BOXED "boxed" K_BOZO "bozo"
%token K_BREAK "break" K_BRICK "brick" K_BRICK_SIZE "brick_size"
%token K_BRIGHTNESS "brightness" K_BRILLIANCE "brilliance"
%token K_BUMP_MAP "bump_map" K_BUMP_SIZE "bump_size" K_BUMPS "bumps"
%token K_CAMERA "camera" K_CASE "case" K_CAUSTICS "caustics" K_CEIL "ceil"
%token K_CELLS "cells" K_CHARSET "charset" K_CHECKER "checker" K_CHR "chr"
%token K_CIRCULAR "circular" K_CLIPPED_BY "clipped_by" K_CLOCK "clock"
%token K_CLOCK_DELTA "clock_delta" K_CLOCK_ON "clock_on" K_COLLECT "collect"
%token K_COLOR "color" K_COLOR_MAP "color_map" K_COMPONENT "component"
%token K_COMPOSITE "composite" K_CONCAT "concat" K_CONE "cone"
%token K_CONFIDENCE "confidence" K_CONIC_SWEEP "conic_sweep"
%token K_CONSERVE_ENERGY "conserve_energy" K_CONTAINED_BY "contained_by"
%token K_CONTROL0 "control0" K_CONTROL1 "control1" K_COORDS "coords"
%token K_COS "cos" K_COSH "cosh" K_COUNT "count" K_CRACKLE "crackle"
%token K_CRAND "crand" K_CUBE "cube" K_CUBIC "cubic"
%token K_CUBIC_SPLINE "cubic_spline" K_CUBIC_WAVE "cubic_wave"
%token K_CUTAWAY_TEXTURES "cutaway_textures" K_CYLINDER "cylinder"
%token K_CYLINDRICAL "cylindrical" K_DATETIME "datetime" K_DEBUG "debug"
%token K_DECLARE "declare" K_DEFAULT "default" K_DEFINED "defined"
%token K_DEGREES "degrees" K_DENSITY "density" K_DENSITY_FILE "density_file"
%token K_DENSITY_MAP "density_map" K_DENTS "dents" K_DEPRECATED "deprecated"
%token K_DF3 "df3" K_DIFFERENCE "difference" K_DIFFUSE "diffuse"
%token K_DIMENSION_SIZE "dimension_size" K_DIMENSIONS "dimensions"
%token K_DIRECTION "direction" K_DISC "disc" K_DISPERSION "dispersion"
%token K_DISPERSION_SAMPLES "dispersion_samples" K_DIST_EXP "dist_exp"
%token K_DISTANCE "distance" K_DIV "div"
%token K_DOUBLE_ILLUMINATE "double_illuminate" K_ECCENTRICITY "eccentricity"
%token K_ELSE "else" K_ELSEIF "elseif" K_EMISSION "emission" K_END "end"
%token K_ERROR "error" K_ERROR_BOUND "error_bound" K_EVALUATE "evaluate"
%token K_EXP "exp" K_EXPAND_THRESHOLDS "expand_thresholds"
%token K_EXPONENT "exponent" K_EXTERIOR "exterior" K_EXTINCTION "extinction"
%token K_FACE_INDICES "face_indices" K_FACETS "facets"
%token K_FADE_COLOR "fade_color" K_FADE_DISTANCE "fade_distance"
%token K_FADE_POWER "fade_power" K_FALLOFF "falloff"
%token K_FALLOFF_ANGLE "falloff_angle" K_FALSE "false" K_FCLOSE "fclose"
%token K_FILE_EXISTS "file_exists" K_FILTER "filter"
%token K_FINAL_CLOCK "final_clock" K_FINAL_FRAME "final_frame"
%token K_FINISH "finish" K_FISHEYE "fisheye" K_FLATNESS "flatness"
%token K_FLIP "flip" K_FLOOR "floor" K_FOCAL_POINT "focal_point" K_FOG "fog"
%token K_FOG_ALT "fog_alt" K_FOG_OFFSET "fog_offset" K_FOG_TYPE "fog_type"
%token K_FOPEN "fopen" K_FOR "for" K_FORM "form" K_FRAME_NUMBER "frame_number"
%token K_FREQUENCY "frequency" K_FRESNEL "fresnel" K_FUNCTION "function"
%token K_GAMMA "gamma" K_GATHER "gather" K_GIF "gif"
%token K_GLOBAL_LIGHTS "global_lights" K_GLOBAL_SETTINGS "global_settings"
%token K_GRADIENT "gradient" K_GRANITE "granite" K_GRAY "gray"
%token K_GRAY_THRESHOLD "gray_threshold" K_GREEN "green"
%token K_HEIGHT_FIELD "height_field" K_HEXAGON "hexagon"
%token K_HF_GRAY_16 "hf_gray_16" K_HIERARCHY "hierarchy" K_HOLLOW "hollow"
%token K_HYPERCOMPLEX "hypercomplex" K_IF "if" K_IFDEF "ifdef" K_IFF "iff"
%token K_IFNDEF "ifndef" K_IMAGE_HEIGHT "image_height" K_IMAGE_MAP "image_map"
%token K_IMAGE_PATTERN "image_pattern" K_IMAGE_WIDTH "image_width"
%token K_IMPORTANCE "importance" K_INCLUDE "include"
%token K_INITIAL_CLOCK "initial_clock" K_INITIAL_FRAME "initial_frame"
%token K_INPUT_FILE_NAME "input_file_name" K_INSIDE "inside"
%token K_INSIDE_VECTOR "inside_vector" K_INT "int" K_INTERIOR "interior"
%token K_INTERIOR_TEXTURE "interior_texture" K_INTERNAL "internal"
%token K_INTERPOLATE "interpolate" K_INTERSECTION "intersection"
%token K_INTERVALS "intervals" K_INVERSE "inverse" K_IOR "ior" K_IRID "irid"
%token K_IRID_WAVELENGTH "irid_wavelength" K_ISOSURFACE "isosurface"
%token K_JITTER "jitter" K_JPEG "jpeg" K_JULIA "julia"
%token K_JULIA_FRACTAL "julia_fractal" K_LAMBDA "lambda" K_LATHE "lathe"
%token K_LEOPARD "leopard" K_LIGHT_GROUP "light_group"
%token K_LIGHT_SOURCE "light_source" K_LINEAR_SPLINE "linear_spline"
%token K_LINEAR_SWEEP "linear_sweep" K_LN "ln" K_LOAD_FILE "load_file"
%token K_LOCAL "local" K_LOCATION "location" K_LOG "log" K_LOOK_AT "look_at"
%token K_LOOKS_LIKE "looks_like" K_LOW_ERROR_FACTOR "low_error_factor"
%token K_MACRO "macro" K_MAGNET "magnet" K_MAJOR_RADIUS "major_radius"
%token K_MANDEL "mandel" K_MAP_TYPE "map_type" K_MARBLE "marble"
%token K_MATERIAL "material" K_MATERIAL_MAP "material_map" K_MATRIX "matrix"
%token K_MAX "max" K_MAX_EXTENT "max_extent" K_MAX_GRADIENT "max_gradient"
%token K_MAX_INTERSECTIONS "max_intersections" K_MAX_ITERATION "max_iteration"
%token K_MAX_SAMPLE "max_sample" K_MAX_TRACE "max_trace"
%token K_MAX_TRACE_LEVEL "max_trace_level" K_MAXIMUM_REUSE "maximum_reuse"
%token K_MEDIA "media" K_MEDIA_ATTENUATION "media_attenuation"
%token K_MEDIA_INTERACTION "media_interaction" K_MERGE "merge" K_MESH "mesh"
%token K_MESH_CAMERA "mesh_camera" K_MESH2 "mesh2" K_METALLIC "metallic" K_METHOD "method"
%token K_METRIC "metric" K_MIN "min" K_MIN_EXTENT "min_extent"
%token K_MINIMUM_REUSE "minimum_reuse" K_MM_PER_UNIT "mm_per_unit" K_MOD "mod"
%token K_MORTAR "mortar" K_NATURAL_SPLINE "natural_spline"
%token K_NEAREST_COUNT "nearest_count" K_NO "no"
%token K_NO_BUMP_SCALE "no_bump_scale" K_NO_IMAGE "no_image"
%token K_NO_RADIOSITY "no_radiosity" K_NO_REFLECTION "no_reflection"
%token K_NO_SHADOW "no_shadow" K_NOISE_GENERATOR "noise_generator"
%token K_NORMAL "normal" K_NORMAL_INDICES "normal_indices"
%token K_NORMAL_MAP "normal_map" K_NORMAL_VECTORS "normal_vectors" K_NOW "now"
%token K_NUMBER_OF_WAVES "number_of_waves" K_OBJECT "object"
%token K_OCTAVES "octaves" K_OFF "off" K_OFFSET "offset" K_OMEGA "omega"
%token K_OMNIMAX "omnimax" K_ON "on" K_ONCE "once" K_ONION "onion"
%token K_OPEN "open" K_ORIENT "orient" K_ORIENTATION "orientation"
%token K_ORTHOGRAPHIC "orthographic" K_OVUS "ovus" K_PANORAMIC "panoramic"
%token K_PARALLEL "parallel" K_PARAMETRIC "parametric"
%token K_PASS_THROUGH "pass_through" K_PATTERN "pattern" K_PAVEMENT "pavement"
%token K_PERSPECTIVE "perspective" K_PGM "pgm" K_PHASE "phase" K_PHONG "phong"
%token K_PHONG_SIZE "phong_size" K_PHOTONS "photons" K_PI "pi"
%token K_PIGMENT "pigment" K_PIGMENT_MAP "pigment_map"
%token K_PIGMENT_PATTERN "pigment_pattern" K_PLANAR "planar" K_PLANE "plane"
%token K_PNG "png" K_POINT_AT "point_at" K_POLY "poly" K_POLY_WAVE "poly_wave"
%token K_POLYGON "polygon" K_POLYNOMIAL "polynomial" K_POT "pot" K_POW "pow"
%token K_PPM "ppm" K_PRECISION "precision" K_PRECOMPUTE "precompute"
%token K_PREMULTIPLIED "premultiplied" K_PRETRACE_END "pretrace_end"
%token K_PRETRACE_START "pretrace_start" K_PRISM "prism" K_PROD "prod"
%token K_PROJECTED_THROUGH "projected_through" K_PWR "pwr"
%token K_QUADRATIC_SPLINE "quadratic_spline" K_QUADRIC "quadric"
%token K_QUARTIC "quartic" K_QUATERNION "quaternion"
%token K_QUICK_COLOR "quick_color" K_QUILTED "quilted" K_RADIAL "radial"
%token K_RADIANS "radians" K_RADIOSITY "radiosity" K_RADIUS "radius"
%token K_RAINBOW "rainbow" K_RAMP_WAVE "ramp_wave" K_RAND "rand"
%token K_RANGE "range" K_RATIO "ratio" K_READ "read" K_RECIPROCAL "reciprocal"
%token K_RECURSION_LIMIT "recursion_limit" K_RED "red"
%token K_REFLECTION "reflection" K_REFLECTION_EXPONENT "reflection_exponent"
%token K_REFRACTION "refraction" K_RENDER "render" K_REPEAT "repeat"
%token K_RGB "rgb" K_RGBF "rgbf" K_RGBFT "rgbft" K_RGBT "rgbt" K_RIGHT "right"
%token K_RIPPLES "ripples" K_ROTATE "rotate" K_ROUGHNESS "roughness"
%token K_SAMPLES "samples" K_SAVE_FILE "save_file" K_SCALE "scale"
%token K_SCALLOP_WAVE "scallop_wave" K_SCATTERING "scattering" K_SEED "seed"
%token K_SELECT "select" K_SHADOWLESS "shadowless" K_SIN "sin"
%token K_SINE_WAVE "sine_wave" K_SINH "sinh" K_SINT16BE "sint16be"
%token K_SINT16LE "sint16le" K_SINT32BE "sint32be" K_SINT32LE "sint32le"
%token K_SINT8 "sint8" K_SIZE "size" K_SKY "sky" K_SKY_SPHERE "sky_sphere"
%token K_SLICE "slice" K_SLOPE "slope" K_SLOPE_MAP "slope_map"
%token K_SMOOTH "smooth" K_SMOOTH_TRIANGLE "smooth_triangle" K_SOLID "solid"
%token K_SOR "sor" K_SPACING "spacing" K_SPECULAR "specular" K_SPHERE "sphere"
%token K_SPHERE_SWEEP "sphere_sweep" K_SPHERICAL "spherical"
%token K_SPIRAL1 "spiral1" K_SPIRAL2 "spiral2" K_SPLINE "spline"
%token K_SPLIT_UNION "split_union" K_SPOTLIGHT "spotlight" K_SPOTTED "spotted"
%token K_SQR "sqr" K_SQRT "sqrt" K_SQUARE "square" K_SRGB "srgb"
%token K_SRGBF "srgbf" K_SRGBFT "srgbft" K_SRGBT "srgbt"
%token K_STATISTICS "statistics" K_STR "str" K_STRCMP "strcmp"
%token K_STRENGTH "strength" K_STRLEN "strlen" K_STRLWR "strlwr"
%token K_STRUPR "strupr" K_STURM "sturm" K_SUBSTR "substr"
%token K_SUBSURFACE "subsurface" K_SUM "sum" K_SUPERELLIPSOID "superellipsoid"
%token K_SWITCH "switch" K_SYS "sys" K_T "t" K_TAN "tan" K_TANH "tanh"
%token K_TARGET "target" K_TEXT "text" K_TEXTURE "texture"
%token K_TEXTURE_LIST "texture_list" K_TEXTURE_MAP "texture_map" K_TGA "tga"
%token K_THICKNESS "thickness" K_THRESHOLD "threshold" K_TIFF "tiff"
%token K_TIGHTNESS "tightness" K_TILE2 "tile2" K_TILES "tiles"
%token K_TILING "tiling" K_TOLERANCE "tolerance" K_TOROIDAL "toroidal"
%token K_TORUS "torus" K_TRACE "trace" K_TRANSFORM "transform"
%token K_TRANSLATE "translate" K_TRANSLUCENCY "translucency"
%token K_TRANSMIT "transmit" K_TRIANGLE "triangle"
%token K_TRIANGLE_WAVE "triangle_wave" K_TRIANGULAR "triangular" K_TRUE "true"
%token K_TTF "ttf" K_TURB_DEPTH "turb_depth" K_TURBULENCE "turbulence"
%token K_TYPE "type" K_U "u" K_U_STEPS "u_steps" K_UINT16BE "uint16be"
%token K_UINT16LE "uint16le" K_UINT8 "uint8"
%token K_ULTRA_WIDE_ANGLE "ultra_wide_angle" K_UNDEF "undef" K_UNION "union"
%token K_UP "up" K_USE_ALPHA "use_alpha" K_USE_COLOR "use_color"
%token K_USE_INDEX "use_index" K_UTF8 "utf8" K_UV_INDICES "uv_indices"
%token K_UV_MAPPING "uv_mapping" K_UV_VECTORS "uv_vectors" K_V "v"
%token K_V_STEPS "v_steps" K_VAL "val" K_VARIANCE "variance"
%token K_VAXIS_ROTATE "vaxis_rotate" K_VCROSS "vcross" K_VDOT "vdot"
%token K_VERSION "version" K_VERTEX_VECTORS "vertex_vectors"
%token K_VLENGTH "vlength" K_VNORMALIZE "vnormalize" K_VROTATE "vrotate"
%token K_VSTR "vstr" K_VTURBULENCE "vturbulence" K_WARNING "warning"
%token K_WARP "warp" K_WATER_LEVEL "water_level" K_WAVES "waves"
%token K_WHILE "while" K_WIDTH "width" K_WOOD "wood" K_WRINKLES "wrinkles"
%token K_WRITE "write" K_X "x" K_Y "y" K_YES "yes" K_Z "z"

%type <val> expr vector full spline_value
%type <node> spline_item
%type <list> spline_items
%type <val> colour colour_head colour2 rgb_form kw_colour string opt_num
%type <val> decl_value arg_value any_id array_value texture_part_id
%type <list> array_dims array_init init_list
%type <node> init_item
%type <num> defined_arg
%type <val> function_value
%type <fnode> fexpr f_and f_rel f_sum f_term f_unary f_prim f_args f_arg_list
%type <node> object shape csg object_ref light transformation texture
%type <node> pigment finish interior object_mod camera camera_item
%type <node> texture_item finish_item interior_item light_item gs_item
%type <node> refl_item transform_item colour_item
%type <list> object_mods csg_kids texture_items finish_items interior_items
%type <list> light_items camera_items gs_items refl_items transform_items
%type <list> fog_items sky_items irid_items fog_head sky_head
%type <node> fog sky_sphere
%type <node> fog_item sky_item irid_item
%type <list> colour_items texture_head pigment_head finish_head interior_head
%type <list> camera_head transform_head args arg_list
%type <node> normal material pattern_core pattern_mod map warp_item image_item
%type <node> material_item
%type <list> texture_body pigment_body normal_body normal_head pigment_pattern
%type <list> normal_pattern texture_pattern bump_amount slope_spec slope_point
%type <list> slope_range slope_alt_range pigment_list normal_list texture_list
%type <list> pattern_mods warp_body warp_items colour_entries pigment_entries
%type <list> normal_entries texture_entries slope_entries image_items
%type <list> material_head material_items
%type <tok> num_fn str_fn const_kw member rel_op
%type <node> arg transform_block

/* Lowest first.  OPT_COMMA only ranks the empty optional comma and the
 * end of an expression below every operator (see %expect above). */
%precedence OPT_COMMA
%right '?' ':'
%left '&' '|'
%left '<' LE '=' NE GE '>'
%left '+' '-'
%left '*' '/'
%precedence UNARY
%precedence '.'

%%

/* ---- Entry points ---------------------------------------------------- */

start:
  START_SCENE scene
| START_DECL decl_value       { L->result = $2; YYACCEPT; }
| START_COND '(' full ')'     { L->result = $3; YYACCEPT; }
| START_ARG arg_value ','     { L->result = $2; L->result_term = ','; YYACCEPT; }
| START_ARG arg_value ')'     { L->result = $2; L->result_term = ')'; YYACCEPT; }
/* POV-Ray reads the comma between two macro arguments as optional
 * (M(<1, 2, 3> 0.5), as VMD writes): the token read ahead begins the
 * next argument */
| START_ARG arg_value %prec OPT_COMMA
    { if (yychar != YYEMPTY && yychar != END) source_unget(L, yychar, &yylval, yylloc);
      L->result = $2; L->result_term = 0; YYACCEPT; }
| START_FLOAT expr ';'        { L->result = $2; YYACCEPT; }
/* #version 3.7 with no ';': POV-Ray warns and goes on, and so does scry;
 * the token read ahead belongs to what follows */
| START_FLOAT expr %prec OPT_COMMA
    { diag_warning(@2, "expected ';' after #version %g (POV-Ray goes on without it)",
                   $2.kind == VAL_FLOAT ? $2.u.v[0] : 0.0);
      if (yychar != YYEMPTY && yychar != END) source_push_back(L, yychar, &yylval, yylloc);
      L->result = $2; YYACCEPT; }
| START_STRING string         { L->result = $2; YYACCEPT; }
| START_FOR expr opt_comma expr ')' { L->result = expr_pack(L, @2, 2, V2($2, $4)); YYACCEPT; }
| START_FOR expr opt_comma expr opt_comma expr ')'
    { L->result = expr_pack(L, @2, 3, (value[]){$2, $4, $6}); YYACCEPT; }
| START_INDEX expr ']'        { L->result = $2; YYACCEPT; }
| START_RANGE '(' expr opt_comma expr ')'
    { L->result = expr_pack(L, @3, 2, V2($3, $5)); YYACCEPT; }
| START_DEFAULT '{' default_items '}'  { YYACCEPT; }
;

/* #default { texture | pigment | finish ... }, each in turn; also written
 * default { } without '#', as POV-Ray still reads it */
default_items:
  default_item
| default_items default_item
;

default_item:
  texture                     { eval_default(L, $1); }
| pigment                     { eval_default(L, $1); }
| finish                      { eval_default(L, $1); }
| normal                      { eval_default(L, $1); }
;

/* #declare NAME = value: numbers, vectors and colours end with `;`; a
 * string or a block ends where it is complete (the source consumes an
 * optional `;` after it). */
decl_value:
  colour ';'                  { $$ = $1; }
| string
| object                      { $$ = eval_object_value(L, $1); }
| texture                     { $$ = eval_texture_value(L, $1); }
| pigment                     { $$ = eval_pigment_value(L, $1); }
| finish                      { $$ = eval_finish_value(L, $1); }
| normal                      { $$ = evtex_normal_value(L, $1); }
| map                         { $$ = evtex_map_value(L, $1); }
| material                    { $$ = evtex_material_value(L, $1); }
| interior                    { $$ = eval_interior_value(L, $1); }
| camera                      { $$ = eval_camera_value(L, $1); }
| sky_sphere                  { $$ = eval_sky_sphere_value(L, $1); }
| fog                         { $$ = eval_fog_value(L, $1); }
| transform_block             { $$ = eval_transform_value(L, $1); }
| array_value
| function_value
| spline_value
| any_id                      { $$ = eval_copy_array(L, $1); }
;

arg_value:
  colour
| string
| object                      { $$ = eval_object_value(L, $1); }
| texture                     { $$ = eval_texture_value(L, $1); }
| pigment                     { $$ = eval_pigment_value(L, $1); }
| finish                      { $$ = eval_finish_value(L, $1); }
| normal                      { $$ = evtex_normal_value(L, $1); }
| map                         { $$ = evtex_map_value(L, $1); }
| material                    { $$ = evtex_material_value(L, $1); }
| interior                    { $$ = eval_interior_value(L, $1); }
| camera                      { $$ = eval_camera_value(L, $1); }
| sky_sphere                  { $$ = eval_sky_sphere_value(L, $1); }
| fog                         { $$ = eval_fog_value(L, $1); }
| transform_block             { $$ = eval_transform_value(L, $1); }
| array_value
| function_value
| spline_value
| any_id
;

/* array[N]...[M] [{ ITEMS }]: the sizes, then an optional initializer
 * whose items are values or nested { } lists, one level per dimension. */
array_value:
  K_ARRAY array_dims ARRAY_END   { $$ = eval_array(L, @1, $2, NULL); }
| K_ARRAY array_dims array_init  { $$ = eval_array(L, @1, $2, $3.head); }
;

array_dims:
  '[' expr ']'                { $$ = ast_list_one(ast_new(L, AST_VALUE, @2, 1, V1($2), L1(@2))); }
| array_dims '[' expr ']'     { $$ = ast_list_add($1, ast_new(L, AST_VALUE, @3, 1, V1($3), L1(@3))); }
;

/* POV-Ray allows a comma after the last item */
array_init:
  '{' init_list '}'           { $$ = ast_list_one(ast_block(L, AST_LIST, @1, 0, NULL, NULL, $2)); }
| '{' init_list ',' '}'       { $$ = ast_list_one(ast_block(L, AST_LIST, @1, 0, NULL, NULL, $2)); }
;

/* POV-Ray takes the commas between items as optional too (its own
 * scenes leave some out at line ends) */
init_list:
  init_item                   { $$ = ast_list_one($1); }
| init_list opt_comma init_item %prec OPT_COMMA { $$ = ast_list_add($1, $3); }
;

init_item:
  arg_value                   { $$ = ast_new(L, AST_VALUE, @1, 1, V1($1), L1(@1)); }
| array_init                  { $$ = $1.head; }
;

/* Identifiers of scene things used whole, as in #declare A = B; */
any_id:
  TEXTURE_ID | PIGMENT_ID | FINISH_ID | INTERIOR_ID
| TRANSFORM_ID | CAMERA_ID | ARRAY_ID | FUNCTION_ID
| NORMAL_ID | COLOUR_MAP_ID | PIGMENT_MAP_ID | NORMAL_MAP_ID
| TEXTURE_MAP_ID | SLOPE_MAP_ID | MATERIAL_ID | SKY_SPHERE_ID | FOG_ID
| SPLINE_ID
;

/* ---- The scene ------------------------------------------------------- */

scene:
  %empty
| scene scene_item
;

scene_item:
  object                      { eval_statement(L, $1); }
| camera                      { eval_statement(L, $1); }
| K_GLOBAL_SETTINGS '{' gs_items '}'
    { eval_statement(L, ast_block(L, K_GLOBAL_SETTINGS, @1, 0, NULL, NULL, $3)); }
| K_BACKGROUND '{' colour '}'
    { eval_statement(L, ast_block(L, K_BACKGROUND, @1, 1, V1($3), L1(@3), ast_list_empty())); }
| K_DEFAULT '{' default_items '}'
| fog                         { eval_statement(L, $1); }
| sky_sphere                  { eval_statement(L, $1); }
;

/* fog { [FOG_ID] ITEMS } and sky_sphere { [SKY_SPHERE_ID] ITEMS }: an
 * identifier first is the base the items change */
fog:
  K_FOG '{' fog_head fog_items '}'
    { $$ = ast_block(L, K_FOG, @1, 0, NULL, NULL, ast_list_join($3, $4)); }
;

fog_head:
  %empty                      { $$ = ast_list_empty(); }
| FOG_ID                      { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
;

sky_sphere:
  K_SKY_SPHERE '{' sky_head sky_items '}'
    { $$ = ast_block(L, K_SKY_SPHERE, @1, 0, NULL, NULL, ast_list_join($3, $4)); }
;

sky_head:
  %empty                      { $$ = ast_list_empty(); }
| SKY_SPHERE_ID               { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
;

fog_items:
  %empty                      { $$ = ast_list_empty(); }
| fog_items fog_item          { $$ = ast_list_add($1, $2); }
;

fog_item:
  K_FOG_TYPE expr %prec OPT_COMMA
    { $$ = ast_new(L, K_FOG_TYPE, @1, 1, V1($2), L1(@2)); }
/* a colour expression without the keyword: fog { White distance 10 } */
| expr %prec OPT_COMMA        { $$ = ast_new(L, K_COLOR, @1, 1, V1($1), L1(@1)); }
| K_DISTANCE expr %prec OPT_COMMA
    { $$ = ast_new(L, K_DISTANCE, @1, 1, V1($2), L1(@2)); }
| kw_colour                   { $$ = ast_new(L, K_COLOR, @1, 1, V1($1), L1(@1)); }
| K_FOG_OFFSET expr %prec OPT_COMMA
    { $$ = ast_new(L, K_FOG_OFFSET, @1, 1, V1($2), L1(@2)); }
| K_FOG_ALT expr %prec OPT_COMMA
    { $$ = ast_new(L, K_FOG_ALT, @1, 1, V1($2), L1(@2)); }
| K_UP expr %prec OPT_COMMA
    { $$ = ast_new(L, K_UP, @1, 1, V1($2), L1(@2)); }
| K_TURBULENCE expr %prec OPT_COMMA
    { $$ = ast_new(L, K_TURBULENCE, @1, 1, V1($2), L1(@2)); }
| K_TURB_DEPTH expr %prec OPT_COMMA
    { $$ = ast_new(L, K_TURB_DEPTH, @1, 1, V1($2), L1(@2)); }
| K_OMEGA expr %prec OPT_COMMA
    { $$ = ast_new(L, K_OMEGA, @1, 1, V1($2), L1(@2)); }
| K_LAMBDA expr %prec OPT_COMMA
    { $$ = ast_new(L, K_LAMBDA, @1, 1, V1($2), L1(@2)); }
| K_OCTAVES expr %prec OPT_COMMA
    { $$ = ast_new(L, K_OCTAVES, @1, 1, V1($2), L1(@2)); }
| transformation
;

sky_items:
  %empty                      { $$ = ast_list_empty(); }
| sky_items sky_item          { $$ = ast_list_add($1, $2); }
;

sky_item:
  pigment
| K_EMISSION colour           { $$ = ast_new(L, K_EMISSION, @1, 1, V1($2), L1(@2)); }
| transformation
;

/* ---- Objects --------------------------------------------------------- */

/* A bare object identifier is an object too, as POV-Ray reads it. */
object:
  shape                       { $$ = $1; stc_learn(L, $1, @1, yychar != YYEMPTY); }
| csg
| object_ref                  { $$ = $1; stc_learn(L, $1, @1, yychar != YYEMPTY); }
| light
| OBJECT_ID                   { $$ = ast_block(L, K_OBJECT, @1, 1, V1($1), L1(@1), ast_list_empty()); }
| OBJECT_AST                  { $$ = stc_instance(L, $1); }
;

opt_comma:
  %empty %prec OPT_COMMA
| ','
;

shape:
  K_SPHERE '{' expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_SPHERE, @1, 2, V2($3, $5), L2(@3, @5), $6); }
| K_PLANE '{' expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_PLANE, @1, 2, V2($3, $5), L2(@3, @5), $6); }
| K_BOX '{' expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_BOX, @1, 2, V2($3, $5), L2(@3, @5), $6); }
| K_CYLINDER '{' expr opt_comma expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_CYLINDER, @1, 3, (value[]){$3, $5, $7},
                     (srcloc[]){@3, @5, @7}, $8); }
| K_CONE '{' expr opt_comma expr opt_comma expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_CONE, @1, 4, (value[]){$3, $5, $7, $9},
                     (srcloc[]){@3, @5, @7, @9}, $10); }
| K_DISC '{' expr opt_comma expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_DISC, @1, 3, (value[]){$3, $5, $7},
                     (srcloc[]){@3, @5, @7}, $8); }
| K_DISC '{' expr opt_comma expr opt_comma expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_DISC, @1, 4, (value[]){$3, $5, $7, $9},
                     (srcloc[]){@3, @5, @7, @9}, $10); }
| K_QUADRIC '{' expr opt_comma expr opt_comma expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_QUADRIC, @1, 4, (value[]){$3, $5, $7, $9},
                     (srcloc[]){@3, @5, @7, @9}, $10); }
| K_TORUS '{' expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_TORUS, @1, 2, V2($3, $5), L2(@3, @5), $6); }
| K_OVUS '{' expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_OVUS, @1, 2, V2($3, $5), L2(@3, @5), $6); }
| K_SUPERELLIPSOID '{' expr object_mods '}'
    { $$ = ast_block(L, K_SUPERELLIPSOID, @1, 1, V1($3), L1(@3), $4); }
/* the coefficients are the block's first item, a list (coefs) */
| K_CUBIC '{' coefs object_mods '}'
    { $$ = ast_block(L, K_CUBIC, @1, 0, NULL, NULL, ast_list_join(ast_list_one($3), $4)); }
| K_QUARTIC '{' coefs object_mods '}'
    { $$ = ast_block(L, K_QUARTIC, @1, 0, NULL, NULL, ast_list_join(ast_list_one($3), $4)); }
| K_POLY '{' expr opt_comma coefs object_mods '}'
    { $$ = ast_block(L, K_POLY, @1, 1, V1($3), L1(@3), ast_list_join(ast_list_one($5), $6)); }
/* sphere { SphereId ... } and the like: a copy, as object { } */
| K_SPHERE '{' OBJECT_ID object_mods '}'   { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_BOX '{' OBJECT_ID object_mods '}'      { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_CYLINDER '{' OBJECT_ID object_mods '}' { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_CONE '{' OBJECT_ID object_mods '}'     { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_PLANE '{' OBJECT_ID object_mods '}'    { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_DISC '{' OBJECT_ID object_mods '}'     { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_QUADRIC '{' OBJECT_ID object_mods '}'  { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_TORUS '{' OBJECT_ID object_mods '}'    { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_OVUS '{' OBJECT_ID object_mods '}'     { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_SUPERELLIPSOID '{' OBJECT_ID object_mods '}' { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_CUBIC '{' OBJECT_ID object_mods '}'    { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_QUARTIC '{' OBJECT_ID object_mods '}'  { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_POLY '{' OBJECT_ID object_mods '}'     { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| triangle_shape
/* prism { [SPLINE] [SWEEP] y1, y2, n, points }: the first height is the
 * value, the kinds then the other numbers and the points an AST_LIST */
| K_PRISM '{' prism_kinds expr poly_points object_mods '}'
    { $$ = ast_block(L, K_PRISM, @1, 1, V1($4), L1(@4),
                     ast_list_join(ast_list_one(ast_block(L, AST_LIST, @4, 0,
                                                          NULL, NULL,
                                                          ast_list_join($3, $5))),
                                   $6)); }
| K_PRISM '{' OBJECT_ID object_mods '}'    { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
/* lathe { [SPLINE] n, points }: laid out as a prism with one number less */
| K_LATHE '{' prism_kinds expr poly_points object_mods '}'
    { $$ = ast_block(L, K_LATHE, @1, 1, V1($4), L1(@4),
                     ast_list_join(ast_list_one(ast_block(L, AST_LIST, @4, 0,
                                                          NULL, NULL,
                                                          ast_list_join($3, $5))),
                                   $6)); }
| K_LATHE '{' OBJECT_ID object_mods '}'    { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
/* sor { n, points }: the points are the first item, an AST_LIST */
| K_SOR '{' expr poly_points object_mods '}'
    { $$ = ast_block(L, K_SOR, @1, 1, V1($3), L1(@3),
                     ast_list_join(ast_list_one(ast_block(L, AST_LIST, @3, 0,
                                                          NULL, NULL, $4)), $5)); }
| K_SOR '{' OBJECT_ID object_mods '}'      { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
/* text { ttf FONT STRING thickness, offset }: the four values (the font
 * and the string are string expressions: a bare expression there would
 * run into the thickness's sign), and a
 * first item, an AST_LIST, that holds K_INTERNAL for text { internal N } */
| K_TEXT '{' K_TTF string opt_comma string opt_comma expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_TEXT, @1, 4, (value[]){$4, $6, $8, $10},
                     (srcloc[]){@4, @6, @8, @10},
                     ast_list_join(ast_list_one(ast_block(L, AST_LIST, @3, 0,
                                                          NULL, NULL,
                                                          ast_list_empty())),
                                   $11)); }
| K_TEXT '{' K_INTERNAL expr opt_comma string opt_comma expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_TEXT, @1, 4, (value[]){$4, $6, $8, $10},
                     (srcloc[]){@4, @6, @8, @10},
                     ast_list_join(ast_list_one(ast_block(L, AST_LIST, @3, 0,
                                                          NULL, NULL,
                                                          ast_list_one(ast_new(L, K_INTERNAL, @3, 0, NULL, NULL)))),
                                   $11)); }
| K_TEXT '{' OBJECT_ID object_mods '}'     { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
;

%type <list> prism_kinds;
prism_kinds:
  %empty                      { $$ = ast_list_empty(); }
| prism_kinds prism_kind      { $$ = ast_list_add($1, $2); }
;

%type <node> prism_kind;
prism_kind:
  K_LINEAR_SPLINE             { $$ = ast_new(L, K_LINEAR_SPLINE, @1, 0, NULL, NULL); }
| K_QUADRATIC_SPLINE          { $$ = ast_new(L, K_QUADRATIC_SPLINE, @1, 0, NULL, NULL); }
| K_CUBIC_SPLINE              { $$ = ast_new(L, K_CUBIC_SPLINE, @1, 0, NULL, NULL); }
| K_BEZIER_SPLINE             { $$ = ast_new(L, K_BEZIER_SPLINE, @1, 0, NULL, NULL); }
| K_LINEAR_SWEEP              { $$ = ast_new(L, K_LINEAR_SWEEP, @1, 0, NULL, NULL); }
| K_CONIC_SWEEP               { $$ = ast_new(L, K_CONIC_SWEEP, @1, 0, NULL, NULL); }
;

/* ---- Triangles, polygons and meshes (evaluated by lang/eval_mesh.c) -- */

/* triangle and smooth_triangle take their corners (and normals) as
 * values; a polygon's points are its first item, an AST_LIST.  mesh and
 * mesh2 are built while they are read (no AST per triangle): mesh and
 * mesh2 below give the finished object as a value. */
%type <node> triangle_shape;
triangle_shape:
  K_TRIANGLE '{' expr opt_comma expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_TRIANGLE, @1, 3, (value[]){$3, $5, $7},
                     (srcloc[]){@3, @5, @7}, $8); }
| K_SMOOTH_TRIANGLE '{' expr opt_comma expr opt_comma expr opt_comma expr
    opt_comma expr opt_comma expr object_mods '}'
    { $$ = ast_block(L, K_SMOOTH_TRIANGLE, @1, 6,
                     (value[]){$3, $5, $7, $9, $11, $13},
                     (srcloc[]){@3, @5, @7, @9, @11, @13}, $14); }
| K_POLYGON '{' expr poly_points object_mods '}'
    { $$ = ast_block(L, K_POLYGON, @1, 1, V1($3), L1(@3),
                     ast_list_join(ast_list_one(ast_block(L, AST_LIST, @3, 0,
                                                          NULL, NULL, $4)), $5)); }
| mesh object_mods '}'
    { $$ = ast_block(L, K_MESH, @1, 1, V1($1), L1(@1), $2); }
| mesh2 object_mods '}'
    { $$ = ast_block(L, K_MESH2, @1, 1, V1($1), L1(@1), $2); }
| K_TRIANGLE '{' OBJECT_ID object_mods '}' { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_SMOOTH_TRIANGLE '{' OBJECT_ID object_mods '}' { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_POLYGON '{' OBJECT_ID object_mods '}'  { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_MESH '{' OBJECT_ID object_mods '}'     { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
| K_MESH2 '{' OBJECT_ID object_mods '}'    { $$ = ast_block(L, K_OBJECT, @1, 1, V1($3), L1(@3), $4); }
;

/* the points after a polygon's count, commas optional */
%type <list> poly_points;
poly_points:
  %empty %prec OPT_COMMA      { $$ = ast_list_empty(); }
| poly_points opt_comma expr %prec OPT_COMMA
    { $$ = ast_list_add($1, ast_new(L, AST_VALUE, @3, 1, V1($3), L1(@3))); }
;

/* mesh { triangle {...} smooth_triangle {...} inside_vector V }: each
 * triangle goes into the mesh as soon as it is read. */
%type <val> mesh mesh2;
mesh:
  K_MESH '{' { eval_mesh_begin(L, false, @1); } mesh_items
    { $$ = eval_mesh_end(L, @1); }
;

mesh_items:
  %empty
| mesh_items mesh_item
;

mesh_item:
  K_TRIANGLE { eval_mesh_triangle_begin(L); }
    '{' expr opt_comma expr opt_comma expr mesh_tri_mods '}'
    { eval_mesh_triangle(L, (value[]){$4, $6, $8}, (srcloc[]){@4, @6, @8},
                         false, @1); }
| K_SMOOTH_TRIANGLE { eval_mesh_triangle_begin(L); }
    '{' expr opt_comma expr opt_comma expr opt_comma expr opt_comma expr
    opt_comma expr mesh_tri_mods '}'
    { eval_mesh_triangle(L, (value[]){$4, $6, $8, $10, $12, $14},
                         (srcloc[]){@4, @6, @8, @10, @12, @14}, true, @1); }
| K_INSIDE_VECTOR expr        { eval_mesh_inside(L, $2, @2); }
;

/* a mesh triangle's uv coordinates and its texture (an identifier), or
 * one texture per corner */
mesh_tri_mods:
  %empty
| mesh_tri_mods mesh_tri_mod
;

mesh_tri_mod:
  K_UV_VECTORS expr opt_comma expr opt_comma expr
    { eval_mesh_triangle_uv(L, (value[]){$2, $4, $6}, (srcloc[]){@2, @4, @6}); }
| K_TEXTURE '{' TEXTURE_ID '}' { eval_mesh_triangle_texture(L, &$3, 1, @3); }
| K_TEXTURE_LIST '{' TEXTURE_ID opt_comma TEXTURE_ID opt_comma TEXTURE_ID '}'
    { eval_mesh_triangle_texture(L, (value[]){$3, $5, $7}, 3, @3); }
;

/* mesh2 { vertex_vectors { N, V... } ... face_indices { N, F... } ... }:
 * each list opens with its count, then every item goes straight into the
 * mesh's arrays.  Runs of literal vectors are taken from the token stream
 * by eval_mesh2_bulk, without the grammar, when no lookahead is held. */
mesh2:
  K_MESH2 '{' { eval_mesh_begin(L, true, @1); } mesh2_sections
    { $$ = eval_mesh_end(L, @1); }
;

mesh2_sections:
  %empty
| mesh2_sections mesh2_section
;

mesh2_section:
  mesh2_list '{' expr opt_comma
    { eval_mesh2_section(L, $1, $3, @3); if (yychar == YYEMPTY) eval_mesh2_bulk(L); }
    mesh2_items '}'           { eval_mesh2_section_end(L, @7); }
| K_TEXTURE_LIST '{' expr opt_comma
    { eval_mesh2_section(L, K_TEXTURE_LIST, $3, @3); }
    mesh2_textures '}'        { eval_mesh2_section_end(L, @7); }
| K_INSIDE_VECTOR expr        { eval_mesh_inside(L, $2, @2); }
;

%type <tok> mesh2_list;
mesh2_list:
  K_VERTEX_VECTORS { $$ = K_VERTEX_VECTORS; }
| K_NORMAL_VECTORS { $$ = K_NORMAL_VECTORS; }
| K_UV_VECTORS { $$ = K_UV_VECTORS; }
| K_FACE_INDICES { $$ = K_FACE_INDICES; }
| K_NORMAL_INDICES { $$ = K_NORMAL_INDICES; }
| K_UV_INDICES { $$ = K_UV_INDICES; }
;

mesh2_items:
  %empty
| mesh2_items expr opt_comma
    { eval_mesh2_item(L, &$2, @2); if (yychar == YYEMPTY) eval_mesh2_bulk(L); }
;

mesh2_textures:
  %empty
| mesh2_textures { eval_mesh2_texture_begin(L); } texture opt_comma
    { eval_mesh2_texture(L, $3); }
;

/* <A1, A2, ...>: the coefficients of poly, cubic and quartic, as many as
 * given (the evaluator checks the count), commas optional as in vectors.
 * An AST_LIST of AST_VALUE items. */
%type <node> coefs;
%type <list> coef_list;
coefs:
  '<' coef_list '>'           { $$ = ast_block(L, AST_LIST, @1, 0, NULL, NULL, $2); }
| VECTOR_LIT                  { $$ = ast_block(L, AST_LIST, @1, 0, NULL, NULL, vector_items(L, $1, @1)); }
;

coef_list:
  expr %prec OPT_COMMA        { $$ = ast_list_one(ast_new(L, AST_VALUE, @1, 1, V1($1), L1(@1))); }
| coef_list opt_comma expr %prec OPT_COMMA
    { $$ = ast_list_add($1, ast_new(L, AST_VALUE, @3, 1, V1($3), L1(@3))); }
;

/* POV-Ray reads a CSG's children first, then its modifiers. */
csg:
  csg_kw '{' csg_kids object_mods '}'
    { $$ = ast_block(L, $1, @1, 0, NULL, NULL, ast_list_join($3, $4)); }
;

%type <tok> csg_kw;
csg_kw:
  K_UNION { $$ = K_UNION; } | K_MERGE { $$ = K_MERGE; }
| K_LIGHT_GROUP { $$ = K_LIGHT_GROUP; }
| K_INTERSECTION { $$ = K_INTERSECTION; } | K_DIFFERENCE { $$ = K_DIFFERENCE; }
;

/* Each child is evaluated as soon as it is read and its AST given back
 * (eval_kid), so a CSG of many children, or a tree of them built by a
 * recursive macro, holds one child's AST at a time, not the whole tree's.
 * The mark is taken before the child's first token is shifted; the child
 * ends on its own `}` (or is one identifier), so it is reduced before any
 * token after it is read. */
csg_kids:
  %empty                      { $$ = ast_list_empty(); }
| csg_kids kid_mark object    { $$ = ast_list_add($1, eval_kid(L, $2, $3)); }
;

%type <mark> kid_mark;
kid_mark:
  %empty                      { $$ = arena_save(&L->ast_mem); }
;

object_ref:
  K_OBJECT '{' object object_mods '}'
    { $$ = ast_block(L, K_OBJECT, @1, 0, NULL, NULL, ast_list_join(ast_list_one($3), $4)); }
;

light:
  K_LIGHT_SOURCE '{' expr opt_comma colour light_items '}'
    { $$ = ast_block(L, K_LIGHT_SOURCE, @1, 2, V2($3, $5), L2(@3, @5), $6); }
/* a copy of a declared light, moved by the object modifiers after it
 * (POV-Ray takes no light items there) */
| K_LIGHT_SOURCE '{' OBJECT_ID object_mods '}'
    { $$ = ast_block(L, K_LIGHT_SOURCE, @1, 1, V1($3), L1(@3), $4); }
;

light_items:
  %empty                      { $$ = ast_list_empty(); }
| light_items light_item      { $$ = ast_list_add($1, $2); }
;

light_item:
  K_SHADOWLESS                { $$ = ast_new(L, K_SHADOWLESS, @1, 0, NULL, NULL); }
| K_SPOTLIGHT                 { $$ = ast_new(L, K_SPOTLIGHT, @1, 0, NULL, NULL); }
| K_CYLINDER                  { $$ = ast_new(L, K_CYLINDER, @1, 0, NULL, NULL); }
| K_PARALLEL                  { $$ = ast_new(L, K_PARALLEL, @1, 0, NULL, NULL); }
| K_POINT_AT expr             { $$ = ast_new(L, K_POINT_AT, @1, 1, V1($2), L1(@2)); }
| K_RADIUS expr               { $$ = ast_new(L, K_RADIUS, @1, 1, V1($2), L1(@2)); }
| K_FALLOFF expr              { $$ = ast_new(L, K_FALLOFF, @1, 1, V1($2), L1(@2)); }
| K_TIGHTNESS expr            { $$ = ast_new(L, K_TIGHTNESS, @1, 1, V1($2), L1(@2)); }
| K_AREA_LIGHT expr opt_comma expr opt_comma expr opt_comma expr
    { $$ = ast_new(L, K_AREA_LIGHT, @1, 4, (value[]){$2, $4, $6, $8},
                   (srcloc[]){@2, @4, @6, @8}); }
| K_ADAPTIVE expr             { $$ = ast_new(L, K_ADAPTIVE, @1, 1, V1($2), L1(@2)); }
| K_JITTER                    { $$ = ast_new(L, K_JITTER, @1, 0, NULL, NULL); }
| K_CIRCULAR                  { $$ = ast_new(L, K_CIRCULAR, @1, 0, NULL, NULL); }
| K_ORIENT                    { $$ = ast_new(L, K_ORIENT, @1, 0, NULL, NULL); }
| K_AREA_ILLUMINATION opt_num { $$ = ast_new(L, K_AREA_ILLUMINATION, @1, 1, V1($2), L1(@1)); }
| K_MEDIA_INTERACTION opt_num { $$ = ast_new(L, K_MEDIA_INTERACTION, @1, 1, V1($2), L1(@1)); }
| K_MEDIA_ATTENUATION opt_num { $$ = ast_new(L, K_MEDIA_ATTENUATION, @1, 1, V1($2), L1(@1)); }
| K_PHOTONS '{' sim_items '}' { $$ = ast_new(L, K_PHOTONS, @1, 0, NULL, NULL); }
/* the object, then its own modifiers; it stands at the light's place */
| K_LOOKS_LIKE '{' object object_mods '}'
    { $$ = ast_block(L, K_LOOKS_LIKE, @1, 0, NULL, NULL, ast_list_join(ast_list_one($3), $4)); }
| K_PROJECTED_THROUGH '{' object object_mods '}'
    { $$ = ast_block(L, K_PROJECTED_THROUGH, @1, 0, NULL, NULL, ast_list_join(ast_list_one($3), $4)); }
| K_FADE_DISTANCE expr        { $$ = ast_new(L, K_FADE_DISTANCE, @1, 1, V1($2), L1(@2)); }
| K_FADE_POWER expr           { $$ = ast_new(L, K_FADE_POWER, @1, 1, V1($2), L1(@2)); }
| kw_colour                   { $$ = ast_new(L, K_COLOR, @1, 1, V1($1), L1(@1)); }
| transformation
;

object_mods:
  %empty                      { $$ = ast_list_empty(); }
| object_mods object_mod      { $$ = ast_list_add($1, $2); }
;

object_mod:
  transformation
| texture
| pigment
| finish
| normal
| material
| interior
| K_INTERIOR_TEXTURE '{' texture_body '}'
    { $$ = ast_block(L, K_INTERIOR_TEXTURE, @1, 0, NULL, NULL, $3); }
| K_UV_MAPPING                { $$ = ast_new(L, K_UV_MAPPING, @1, 0, NULL, NULL); }
| K_CUTAWAY_TEXTURES          { $$ = ast_new(L, K_CUTAWAY_TEXTURES, @1, 0, NULL, NULL); }
| K_NO_SHADOW                 { $$ = ast_new(L, K_NO_SHADOW, @1, 0, NULL, NULL); }
| K_GLOBAL_LIGHTS opt_num     { $$ = ast_new(L, K_GLOBAL_LIGHTS, @1, 1, V1($2), L1(@1)); }
/* photon and radiosity settings of an object: read, no effect without
   those features */
| K_PHOTONS '{' sim_items '}'   { $$ = ast_new(L, K_PHOTONS, @1, 0, NULL, NULL); }
| K_RADIOSITY '{' sim_items '}' { $$ = ast_new(L, K_RADIOSITY, @1, 0, NULL, NULL); }
| K_OPEN                      { $$ = ast_new(L, K_OPEN, @1, 0, NULL, NULL); }
| K_INVERSE                   { $$ = ast_new(L, K_INVERSE, @1, 0, NULL, NULL); }
| K_NO_IMAGE opt_num          { $$ = ast_new(L, K_NO_IMAGE, @1, 1, V1($2), L1(@1)); }
| K_NO_REFLECTION opt_num     { $$ = ast_new(L, K_NO_REFLECTION, @1, 1, V1($2), L1(@1)); }
| K_DOUBLE_ILLUMINATE opt_num { $$ = ast_new(L, K_DOUBLE_ILLUMINATE, @1, 1, V1($2), L1(@1)); }
| K_CLIPPED_BY '{' clip_body '}'
    { $$ = ast_block(L, K_CLIPPED_BY, @1, 0, NULL, NULL, $3); }
| K_BOUNDED_BY '{' clip_body '}'
    { $$ = ast_block(L, K_BOUNDED_BY, @1, 0, NULL, NULL, $3); }
| K_STURM opt_num             { $$ = ast_new(L, K_STURM, @1, 1, V1($2), L1(@1)); }
| K_HOLLOW opt_num            { $$ = ast_new(L, K_HOLLOW, @1, 1, V1($2), L1(@1)); }
| K_HIERARCHY opt_num         { $$ = ast_new(L, K_HIERARCHY, @1, 1, V1($2), L1(@1)); }
;

/* clipped_by { OBJECTS } | clipped_by { bounded_by }, and the other way
 * round: the same objects serve both. */
%type <list> clip_body;
clip_body:
  csg_kids
| K_BOUNDED_BY                { $$ = ast_list_one(ast_new(L, K_BOUNDED_BY, @1, 0, NULL, NULL)); }
| K_CLIPPED_BY                { $$ = ast_list_one(ast_new(L, K_CLIPPED_BY, @1, 0, NULL, NULL)); }
;

/* An optional number after a keyword (`hollow`, `hollow off`,
 * `metallic 0.5`); absent means 1 (on). */
opt_num:
  %empty                      { $$ = value_float(1); }
| expr
;

/* ---- Transformations ------------------------------------------------- */

transformation:
  K_TRANSLATE expr %prec OPT_COMMA { $$ = ast_new(L, K_TRANSLATE, @1, 1, V1($2), L1(@2)); }
| K_ROTATE expr %prec OPT_COMMA { $$ = ast_new(L, K_ROTATE, @1, 1, V1($2), L1(@2)); }
| K_SCALE expr %prec OPT_COMMA { $$ = ast_new(L, K_SCALE, @1, 1, V1($2), L1(@2)); }
| K_MATRIX '<' expr ',' expr ',' expr ',' expr ',' expr ',' expr ','
               expr ',' expr ',' expr ',' expr ',' expr ',' expr '>'
    { $$ = ast_new(L, K_MATRIX, @1, 12,
                   (value[]){$3, $5, $7, $9, $11, $13, $15, $17, $19, $21, $23, $25},
                   (srcloc[]){@3, @5, @7, @9, @11, @13, @15, @17, @19, @21, @23, @25}); }
| K_TRANSFORM TRANSFORM_ID    { $$ = ast_new(L, AST_IDENT, @2, 1, V1($2), L1(@2)); }
| transform_block
;

transform_block:
  K_TRANSFORM '{' transform_head transform_items '}'
    { $$ = ast_block(L, K_TRANSFORM, @1, 0, NULL, NULL, ast_list_join($3, $4)); }
;

transform_head:
  %empty                      { $$ = ast_list_empty(); }
| TRANSFORM_ID                { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
;

transform_items:
  %empty                      { $$ = ast_list_empty(); }
| transform_items transform_item { $$ = ast_list_add($1, $2); }
;

transform_item:
  transformation
| K_INVERSE                   { $$ = ast_new(L, K_INVERSE, @1, 0, NULL, NULL); }
;

/* ---- Textures (reference 3.4.6) --------------------------------------- */

/* texture { [TEXTURE_ID] ITEMS }: a plain texture (pigment, normal,
 * finish) or a patterned one (PATTERN texture_map, tiles, material_map);
 * the evaluator tells them apart by their items. */
texture:
  K_TEXTURE '{' texture_body '}'
    { $$ = ast_block(L, K_TEXTURE, @1, 0, NULL, NULL, $3); }
;

texture_body:
  texture_head texture_items
    { if ($1.head && $2.head && $2.head->kind == AST_IDENT &&
          $2.head->v[0].kind == VAL_TEXTURE)
        diag_error($2.head->loc, "%s", TEXTURE_ID_NOT_FIRST);
      $$ = ast_list_join($1, $2); }
;

/* a texture identifier, then pigment, normal and finish identifiers, as
   POV-Ray takes them before the blocks (texture { T_Id P_Id F_Id ... }) */
texture_head:
  %empty                      { $$ = ast_list_empty(); }
| TEXTURE_ID                  { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
| texture_head texture_part_id { $$ = ast_list_add($1, ast_new(L, AST_IDENT, @2, 1, V1($2), L1(@2))); }
;

texture_part_id:
  PIGMENT_ID
| NORMAL_ID
| FINISH_ID
;

texture_items:
  %empty                      { $$ = ast_list_empty(); }
| texture_items texture_item  { $$ = ast_list_add($1, $2); }
| texture_items texture_pattern { $$ = ast_list_join($1, $2); }
/* texture { uv_mapping TEXTURE_ID ... }, which POV-Ray takes: the
   identifier's texture, uv-mapped */
| texture_items K_UV_MAPPING TEXTURE_ID
    { ast *id = ast_new(L, AST_IDENT, @3, 1, V1($3), L1(@3));
      if ($1.head) {
        diag_error(@3, "%s", TEXTURE_ID_NOT_FIRST);
        $$ = $1;
      } else {
        $$ = ast_list_add(
            ast_list_one(ast_new(L, K_UV_MAPPING, @2, 0, NULL, NULL)), id);
      } }
;

texture_item:
  pigment
| finish
| normal
| pattern_mod
| K_UV_MAPPING                { $$ = ast_new(L, K_UV_MAPPING, @1, 0, NULL, NULL); }
| K_TILES '{' texture_list K_TILE2 texture_list '}'
    { ast *mark = ast_new(L, K_TILE2, @4, 0, NULL, NULL);
      $$ = ast_block(L, K_TILES, @1, 0, NULL, NULL,
                     ast_list_join(ast_list_add($3, mark), $5)); }
| K_MATERIAL_MAP '{' image_spec image_items texture_list '}'
    { $$ = ast_block(L, K_MATERIAL_MAP, @1, 1, V1($3), L1(@3), ast_list_join($4, $5)); }
;

texture_list:
  %empty                      { $$ = ast_list_empty(); }
| texture_list texture opt_comma { $$ = ast_list_add($1, $2); }
;

/* pigment { [PIGMENT_ID] [PATTERN | COLOR] MODIFIERS }, or
 * pigment { uv_mapping PIGMENT_BODY } */
pigment:
  K_PIGMENT '{' pigment_body '}'
    { $$ = ast_block(L, K_PIGMENT, @1, 0, NULL, NULL, $3); }
;

pigment_body:
  pigment_head pattern_mods   { $$ = ast_list_join($1, $2); }
| K_UV_MAPPING pigment_body
    { $$ = ast_list_one(ast_block(L, K_UV_MAPPING, @1, 0, NULL, NULL, $2)); }
;

pigment_head:
  %empty                      { $$ = ast_list_empty(); }
| PIGMENT_ID                  { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
/* a pigment identifier followed by colour components: POV-Ray replaces
 * the pigment by a colour made of those components alone */
| PIGMENT_ID colour_item colour_items
    { value c = expr_colour_items(L, value_colour(0, 0, 0, 0, 0),
                                  ast_list_join(ast_list_one($2), $3), true);
      $$ = ast_list_one(ast_new(L, AST_COLOUR, @2, 1, V1(c), L1(@2))); }
/* ... or by a whole colour (pigment { P color rgb <...> }) */
| PIGMENT_ID colour_head colour_items
    { value c = expr_colour_items(L, $2, $3, false);
      $$ = ast_list_one(ast_new(L, AST_COLOUR, @2, 1, V1(c), L1(@2))); }
| colour                      { $$ = ast_list_one(ast_new(L, AST_COLOUR, @1, 1, V1($1), L1(@1))); }
| pigment_pattern
| PIGMENT_ID pigment_pattern
    { $$ = ast_list_join(ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))), $2); }
;

/* normal { [NORMAL_ID] [PATTERN [BUMP_SIZE]] MODIFIERS } */
normal:
  K_NORMAL '{' normal_body '}'
    { $$ = ast_block(L, K_NORMAL, @1, 0, NULL, NULL, $3); }
;

normal_body:
  normal_head pattern_mods    { $$ = ast_list_join($1, $2); }
| K_UV_MAPPING normal_body
    { $$ = ast_list_one(ast_block(L, K_UV_MAPPING, @1, 0, NULL, NULL, $2)); }
;

normal_head:
  %empty                      { $$ = ast_list_empty(); }
| NORMAL_ID                   { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
| normal_pattern
| NORMAL_ID normal_pattern
    { $$ = ast_list_join(ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))), $2); }
;

/* ---- Patterns (reference 3.4.9) --------------------------------------- */

/* A pattern is its keyword and arguments; a list pattern (checker,
 * hexagon, brick...) also takes the items it chooses between, which are
 * colours or pigments in a pigment, normals in a normal and textures in
 * a texture.  A normal's bump size may follow the pattern. */
pigment_pattern:
  pattern_core                { $$ = ast_list_one($1); }
| list_kw pigment_list        { $$ = ast_list_one(ast_block(L, $1, @1, 0, NULL, NULL, $2)); }
| K_OBJECT '{' object pigment_list '}'
    { $$ = ast_list_one(ast_block(L, K_OBJECT, @1, 0, NULL, NULL,
                                  ast_list_join(ast_list_one($3), $4))); }
| K_IMAGE_MAP '{' image_spec image_items '}'
    { $$ = ast_list_one(ast_block(L, K_IMAGE_MAP, @1, 1, V1($3), L1(@3), $4)); }
| pattern_core bump_amount    { $$ = ast_list_join(ast_list_one($1), $2); }
;

normal_pattern:
  pattern_core                { $$ = ast_list_one($1); }
| pattern_core bump_amount    { $$ = ast_list_join(ast_list_one($1), $2); }
| list_kw normal_list         { $$ = ast_list_one(ast_block(L, $1, @1, 0, NULL, NULL, $2)); }
| list_kw normal_list expr
    { $$ = ast_list_join(ast_list_one(ast_block(L, $1, @1, 0, NULL, NULL, $2)),
                         ast_list_one(ast_new(L, K_BUMP_SIZE, @3, 1, V1($3), L1(@3)))); }
| K_OBJECT '{' object normal_list '}'
    { $$ = ast_list_one(ast_block(L, K_OBJECT, @1, 0, NULL, NULL,
                                  ast_list_join(ast_list_one($3), $4))); }
| K_OBJECT '{' object normal_list '}' bump_amount
    { $$ = ast_list_join(ast_list_one(ast_block(L, K_OBJECT, @1, 0, NULL, NULL,
                                  ast_list_join(ast_list_one($3), $4))), $6); }
| K_BUMP_MAP '{' image_spec image_items '}'
    { $$ = ast_list_one(ast_block(L, K_BUMP_MAP, @1, 1, V1($3), L1(@3), $4)); }
| K_BUMP_MAP '{' image_spec image_items '}' bump_amount
    { $$ = ast_list_join(ast_list_one(ast_block(L, K_BUMP_MAP, @1, 1, V1($3), L1(@3), $4)), $6); }
;

texture_pattern:
  pattern_core                { $$ = ast_list_one($1); }
| list_kw texture_list        { $$ = ast_list_one(ast_block(L, $1, @1, 0, NULL, NULL, $2)); }
;

bump_amount:
  expr                        { $$ = ast_list_one(ast_new(L, K_BUMP_SIZE, @1, 1, V1($1), L1(@1))); }
| ',' expr                    { $$ = ast_list_one(ast_new(L, K_BUMP_SIZE, @2, 1, V1($2), L1(@2))); }
;

%type <tok> list_kw pattern_kw wave_kw;
list_kw:
  K_CHECKER { $$ = K_CHECKER; } | K_HEXAGON { $$ = K_HEXAGON; }
| K_BRICK { $$ = K_BRICK; } | K_SQUARE { $$ = K_SQUARE; }
| K_TRIANGULAR { $$ = K_TRIANGULAR; } | K_CUBIC { $$ = K_CUBIC; }
;

/* Patterns without arguments. */
pattern_kw:
  K_AGATE { $$ = K_AGATE; } | K_AOI { $$ = K_AOI; } | K_AVERAGE { $$ = K_AVERAGE; }
| K_BOXED { $$ = K_BOXED; } | K_BOZO { $$ = K_BOZO; } | K_BUMPS { $$ = K_BUMPS; }
| K_CELLS { $$ = K_CELLS; } | K_CRACKLE { $$ = K_CRACKLE; }
| K_CYLINDRICAL { $$ = K_CYLINDRICAL; } | K_DENTS { $$ = K_DENTS; }
| K_FACETS { $$ = K_FACETS; } | K_GRANITE { $$ = K_GRANITE; }
| K_LEOPARD { $$ = K_LEOPARD; } | K_MARBLE { $$ = K_MARBLE; }
| K_ONION { $$ = K_ONION; } | K_PLANAR { $$ = K_PLANAR; }
| K_QUILTED { $$ = K_QUILTED; } | K_RADIAL { $$ = K_RADIAL; }
| K_RIPPLES { $$ = K_RIPPLES; } | K_SPHERICAL { $$ = K_SPHERICAL; }
| K_SPOTTED { $$ = K_SPOTTED; } | K_WAVES { $$ = K_WAVES; }
| K_WOOD { $$ = K_WOOD; } | K_WRINKLES { $$ = K_WRINKLES; }
;

pattern_core:
  pattern_kw                  { $$ = ast_new(L, $1, @1, 0, NULL, NULL); }
| K_GRADIENT expr %prec OPT_COMMA
    { $$ = ast_new(L, K_GRADIENT, @1, 1, V1($2), L1(@2)); }
| K_SPIRAL1 expr %prec OPT_COMMA
    { $$ = ast_new(L, K_SPIRAL1, @1, 1, V1($2), L1(@2)); }
| K_SPIRAL2 expr %prec OPT_COMMA
    { $$ = ast_new(L, K_SPIRAL2, @1, 1, V1($2), L1(@2)); }
| K_MANDEL expr %prec OPT_COMMA
    { $$ = ast_new(L, K_MANDEL, @1, 1, V1($2), L1(@2)); }
| K_JULIA expr opt_comma expr %prec OPT_COMMA
    { $$ = ast_new(L, K_JULIA, @1, 2, V2($2, $4), L2(@2, @4)); }
| K_MAGNET expr K_MANDEL expr %prec OPT_COMMA
    { $$ = ast_block(L, K_MAGNET, @1, 1, V1($2), L1(@2),
                     ast_list_one(ast_new(L, K_MANDEL, @3, 1, V1($4), L1(@4)))); }
| K_MAGNET expr K_JULIA expr opt_comma expr %prec OPT_COMMA
    { $$ = ast_block(L, K_MAGNET, @1, 1, V1($2), L1(@2),
                     ast_list_one(ast_new(L, K_JULIA, @3, 2, V2($4, $6), L2(@4, @6)))); }
| K_SLOPE expr %prec OPT_COMMA
    { $$ = ast_new(L, K_SLOPE, @1, 1, V1($2), L1(@2)); }
| K_SLOPE '{' slope_spec '}'  { $$ = ast_block(L, K_SLOPE, @1, 0, NULL, NULL, $3); }
| function_value              { $$ = ast_new(L, K_FUNCTION, @1, 1, V1($1), L1(@1)); }
| K_PIGMENT_PATTERN '{' pigment_body '}'
    { $$ = ast_block(L, K_PIGMENT_PATTERN, @1, 0, NULL, NULL, $3); }
| K_IMAGE_PATTERN '{' image_spec image_items '}'
    { $$ = ast_block(L, K_IMAGE_PATTERN, @1, 1, V1($3), L1(@3), $4); }
;

/* slope { [point_at] DIRECTION [, LOW, HIGH] [altitude VECTOR [, LOW, HIGH]] } */
slope_spec:
  slope_point slope_range     { $$ = ast_list_join($1, $2); }
| slope_point slope_range K_ALTITUDE expr slope_alt_range
    { $$ = ast_list_join(ast_list_join($1, $2),
                         ast_list_one(ast_block(L, K_ALTITUDE, @3, 1, V1($4), L1(@4), $5))); }
;

slope_point:
  expr                        { $$ = ast_list_one(ast_new(L, K_SLOPE, @1, 1, V1($1), L1(@1))); }
| K_POINT_AT expr             { $$ = ast_list_one(ast_new(L, K_POINT_AT, @2, 1, V1($2), L1(@2))); }
;

slope_range:
  %empty                      { $$ = ast_list_empty(); }
| ',' expr ',' expr
    { $$ = ast_list_one(ast_new(L, K_RANGE, @2, 2, V2($2, $4), L2(@2, @4))); }
;

slope_alt_range:
  %empty                      { $$ = ast_list_empty(); }
| ',' expr ',' expr
    { $$ = ast_list_one(ast_new(L, K_RANGE, @2, 2, V2($2, $4), L2(@2, @4))); }
;

pigment_list:
  %empty                      { $$ = ast_list_empty(); }
| pigment_list colour2 opt_comma
    { $$ = ast_list_add($1, ast_new(L, AST_COLOUR, @2, 1, V1($2), L1(@2))); }
| pigment_list pigment opt_comma { $$ = ast_list_add($1, $2); }
;

normal_list:
  %empty                      { $$ = ast_list_empty(); }
| normal_list normal opt_comma { $$ = ast_list_add($1, $2); }
;

/* Pattern modifiers (reference 3.4.9.1), for pigments, normals and
 * patterned textures alike; the evaluator says which fit where. */
pattern_mods:
  %empty                      { $$ = ast_list_empty(); }
| pattern_mods pattern_mod    { $$ = ast_list_add($1, $2); }
;

pattern_mod:
  transformation
| K_TURBULENCE expr           { $$ = ast_new(L, K_TURBULENCE, @1, 1, V1($2), L1(@2)); }
| K_OCTAVES expr              { $$ = ast_new(L, K_OCTAVES, @1, 1, V1($2), L1(@2)); }
| K_OMEGA expr                { $$ = ast_new(L, K_OMEGA, @1, 1, V1($2), L1(@2)); }
| K_LAMBDA expr               { $$ = ast_new(L, K_LAMBDA, @1, 1, V1($2), L1(@2)); }
| K_FREQUENCY expr            { $$ = ast_new(L, K_FREQUENCY, @1, 1, V1($2), L1(@2)); }
| K_PHASE expr                { $$ = ast_new(L, K_PHASE, @1, 1, V1($2), L1(@2)); }
| wave_kw                     { $$ = ast_new(L, $1, @1, 0, NULL, NULL); }
| K_POLY_WAVE                 { $$ = ast_new(L, K_POLY_WAVE, @1, 0, NULL, NULL); }
| K_POLY_WAVE expr            { $$ = ast_new(L, K_POLY_WAVE, @1, 1, V1($2), L1(@2)); }
| K_NOISE_GENERATOR expr      { $$ = ast_new(L, K_NOISE_GENERATOR, @1, 1, V1($2), L1(@2)); }
| K_WARP '{' warp_body '}'    { $$ = ast_block(L, K_WARP, @1, 0, NULL, NULL, $3); }
| map
| K_QUICK_COLOR colour        { $$ = ast_new(L, K_QUICK_COLOR, @1, 1, V1($2), L1(@2)); }
| K_AGATE_TURB expr           { $$ = ast_new(L, K_AGATE_TURB, @1, 1, V1($2), L1(@2)); }
| K_BRICK_SIZE expr           { $$ = ast_new(L, K_BRICK_SIZE, @1, 1, V1($2), L1(@2)); }
| K_MORTAR expr               { $$ = ast_new(L, K_MORTAR, @1, 1, V1($2), L1(@2)); }
| K_CONTROL0 expr             { $$ = ast_new(L, K_CONTROL0, @1, 1, V1($2), L1(@2)); }
| K_CONTROL1 expr             { $$ = ast_new(L, K_CONTROL1, @1, 1, V1($2), L1(@2)); }
| K_METRIC expr               { $$ = ast_new(L, K_METRIC, @1, 1, V1($2), L1(@2)); }
| K_FORM expr                 { $$ = ast_new(L, K_FORM, @1, 1, V1($2), L1(@2)); }
| K_OFFSET expr               { $$ = ast_new(L, K_OFFSET, @1, 1, V1($2), L1(@2)); }
| K_SOLID                     { $$ = ast_new(L, K_SOLID, @1, 0, NULL, NULL); }
| K_EXTERIOR expr ',' expr    { $$ = ast_new(L, K_EXTERIOR, @1, 2, V2($2, $4), L2(@2, @4)); }
| K_INTERIOR expr ',' expr    { $$ = ast_new(L, K_INTERIOR, @1, 2, V2($2, $4), L2(@2, @4)); }
| K_EXPONENT expr             { $$ = ast_new(L, K_EXPONENT, @1, 1, V1($2), L1(@2)); }
| K_COORDS expr               { $$ = ast_new(L, K_COORDS, @1, 1, V1($2), L1(@2)); }
| K_SIZE expr                 { $$ = ast_new(L, K_SIZE, @1, 1, V1($2), L1(@2)); }
| K_ACCURACY expr             { $$ = ast_new(L, K_ACCURACY, @1, 1, V1($2), L1(@2)); }
| K_BUMP_SIZE expr            { $$ = ast_new(L, K_BUMP_SIZE, @1, 1, V1($2), L1(@2)); }
| K_NO_BUMP_SCALE opt_num     { $$ = ast_new(L, K_NO_BUMP_SCALE, @1, 1, V1($2), L1(@1)); }
;

wave_kw:
  K_RAMP_WAVE { $$ = K_RAMP_WAVE; } | K_TRIANGLE_WAVE { $$ = K_TRIANGLE_WAVE; }
| K_SINE_WAVE { $$ = K_SINE_WAVE; } | K_SCALLOP_WAVE { $$ = K_SCALLOP_WAVE; }
| K_CUBIC_WAVE { $$ = K_CUBIC_WAVE; }
;

/* warp { turbulence V ... | repeat V ... | black_hole C, R ... |
 * planar [V, D] | cylindrical ... | spherical ... | toroidal ... | cubic } */
warp_body:
  K_TURBULENCE expr warp_items
    { $$ = ast_list_join(ast_list_one(ast_new(L, K_TURBULENCE, @1, 1, V1($2), L1(@2))), $3); }
| K_REPEAT expr warp_items
    { $$ = ast_list_join(ast_list_one(ast_new(L, K_REPEAT, @1, 1, V1($2), L1(@2))), $3); }
| K_BLACK_HOLE expr ',' expr warp_items
    { $$ = ast_list_join(ast_list_one(ast_new(L, K_BLACK_HOLE, @1, 2, V2($2, $4), L2(@2, @4))), $5); }
| K_PLANAR                    { $$ = ast_list_one(ast_new(L, K_PLANAR, @1, 0, NULL, NULL)); }
| K_PLANAR expr ',' expr      { $$ = ast_list_one(ast_new(L, K_PLANAR, @1, 2, V2($2, $4), L2(@2, @4))); }
| K_CYLINDRICAL warp_items
    { $$ = ast_list_join(ast_list_one(ast_new(L, K_CYLINDRICAL, @1, 0, NULL, NULL)), $2); }
| K_SPHERICAL warp_items
    { $$ = ast_list_join(ast_list_one(ast_new(L, K_SPHERICAL, @1, 0, NULL, NULL)), $2); }
| K_TOROIDAL warp_items
    { $$ = ast_list_join(ast_list_one(ast_new(L, K_TOROIDAL, @1, 0, NULL, NULL)), $2); }
| K_CUBIC                     { $$ = ast_list_one(ast_new(L, K_CUBIC, @1, 0, NULL, NULL)); }
;

warp_items:
  %empty                      { $$ = ast_list_empty(); }
| warp_items warp_item        { $$ = ast_list_add($1, $2); }
;

warp_item:
  K_OCTAVES expr              { $$ = ast_new(L, K_OCTAVES, @1, 1, V1($2), L1(@2)); }
| K_OMEGA expr                { $$ = ast_new(L, K_OMEGA, @1, 1, V1($2), L1(@2)); }
| K_LAMBDA expr               { $$ = ast_new(L, K_LAMBDA, @1, 1, V1($2), L1(@2)); }
| K_OFFSET expr               { $$ = ast_new(L, K_OFFSET, @1, 1, V1($2), L1(@2)); }
| K_FLIP expr                 { $$ = ast_new(L, K_FLIP, @1, 1, V1($2), L1(@2)); }
| K_STRENGTH expr             { $$ = ast_new(L, K_STRENGTH, @1, 1, V1($2), L1(@2)); }
| K_FALLOFF expr              { $$ = ast_new(L, K_FALLOFF, @1, 1, V1($2), L1(@2)); }
| K_INVERSE                   { $$ = ast_new(L, K_INVERSE, @1, 0, NULL, NULL); }
| K_TYPE expr                 { $$ = ast_new(L, K_TYPE, @1, 1, V1($2), L1(@2)); }
| K_REPEAT expr               { $$ = ast_new(L, K_REPEAT, @1, 1, V1($2), L1(@2)); }
| K_TURBULENCE expr           { $$ = ast_new(L, K_TURBULENCE, @1, 1, V1($2), L1(@2)); }
| K_ORIENTATION expr          { $$ = ast_new(L, K_ORIENTATION, @1, 1, V1($2), L1(@2)); }
| K_DIST_EXP expr             { $$ = ast_new(L, K_DIST_EXP, @1, 1, V1($2), L1(@2)); }
| K_MAJOR_RADIUS expr         { $$ = ast_new(L, K_MAJOR_RADIUS, @1, 1, V1($2), L1(@2)); }
;

/* ---- Maps (reference 3.4.8.1) ---------------------------------------- */

/* KIND_map { [ID] | [VALUE ENTRY]... }; an entry holds what the map
 * blends: a colour, a pigment, a normal or a texture (each written
 * without its braces), or a slope_map's <height, slope>. */
map:
  K_COLOR_MAP '{' colour_entries '}'
    { $$ = ast_block(L, K_COLOR_MAP, @1, 0, NULL, NULL, $3); }
| K_COLOR_MAP '{' COLOUR_MAP_ID '}'
    { $$ = ast_new(L, K_COLOR_MAP, @1, 1, V1($3), L1(@3)); }
| K_PIGMENT_MAP '{' pigment_entries '}'
    { $$ = ast_block(L, K_PIGMENT_MAP, @1, 0, NULL, NULL, $3); }
| K_PIGMENT_MAP '{' PIGMENT_MAP_ID '}'
    { $$ = ast_new(L, K_PIGMENT_MAP, @1, 1, V1($3), L1(@3)); }
| K_NORMAL_MAP '{' normal_entries '}'
    { $$ = ast_block(L, K_NORMAL_MAP, @1, 0, NULL, NULL, $3); }
| K_NORMAL_MAP '{' NORMAL_MAP_ID '}'
    { $$ = ast_new(L, K_NORMAL_MAP, @1, 1, V1($3), L1(@3)); }
| K_TEXTURE_MAP '{' texture_entries '}'
    { $$ = ast_block(L, K_TEXTURE_MAP, @1, 0, NULL, NULL, $3); }
| K_TEXTURE_MAP '{' TEXTURE_MAP_ID '}'
    { $$ = ast_new(L, K_TEXTURE_MAP, @1, 1, V1($3), L1(@3)); }
| K_SLOPE_MAP '{' slope_entries '}'
    { $$ = ast_block(L, K_SLOPE_MAP, @1, 0, NULL, NULL, $3); }
| K_SLOPE_MAP '{' SLOPE_MAP_ID '}'
    { $$ = ast_new(L, K_SLOPE_MAP, @1, 1, V1($3), L1(@3)); }
;

/* [V COLOR], or POV-Ray 1's [V1, V2 COLOR1 COLOR2] */
colour_entries:
  %empty                      { $$ = ast_list_empty(); }
| colour_entries '[' expr opt_comma colour ']'
    { $$ = ast_list_add($1, ast_block(L, '[', @2, 1, V1($3), L1(@3),
                        ast_list_one(ast_new(L, AST_COLOUR, @5, 1, V1($5), L1(@5))))); }
| colour_entries '[' expr opt_comma colour colour2 colour2 ']'
    { ast_list k = ast_list_one(ast_new(L, AST_COLOUR, @5, 1, V1($5), L1(@5)));
      k = ast_list_add(k, ast_new(L, AST_COLOUR, @6, 1, V1($6), L1(@6)));
      k = ast_list_add(k, ast_new(L, AST_COLOUR, @7, 1, V1($7), L1(@7)));
      $$ = ast_list_add($1, ast_block(L, '[', @2, 1, V1($3), L1(@3), k)); }
;

/* An average's entries may leave out their weight (1 then): such an
 * entry starts with a pattern or an identifier of its kind (a texture's
 * also with pigment, normal or finish); the evaluator refuses it in any
 * other map. */
pigment_entries:
  %empty                      { $$ = ast_list_empty(); }
| pigment_entries '[' expr opt_comma pigment_body ']'
    { $$ = ast_list_add($1, ast_block(L, '[', @2, 1, V1($3), L1(@3), $5)); }
| pigment_entries '[' pigment_pattern pattern_mods ']'
    { $$ = ast_list_add($1, ast_block(L, '[', @2, 0, NULL, NULL, ast_list_join($3, $4))); }
| pigment_entries '[' PIGMENT_ID pattern_mods ']'
    { $$ = ast_list_add($1, ast_block(L, '[', @2, 0, NULL, NULL,
          ast_list_join(ast_list_one(ast_new(L, AST_IDENT, @3, 1, V1($3), L1(@3))), $4))); }
;

normal_entries:
  %empty                      { $$ = ast_list_empty(); }
| normal_entries '[' expr opt_comma normal_body ']'
    { $$ = ast_list_add($1, ast_block(L, '[', @2, 1, V1($3), L1(@3), $5)); }
| normal_entries '[' normal_pattern pattern_mods ']'
    { $$ = ast_list_add($1, ast_block(L, '[', @2, 0, NULL, NULL, ast_list_join($3, $4))); }
| normal_entries '[' NORMAL_ID pattern_mods ']'
    { $$ = ast_list_add($1, ast_block(L, '[', @2, 0, NULL, NULL,
          ast_list_join(ast_list_one(ast_new(L, AST_IDENT, @3, 1, V1($3), L1(@3))), $4))); }
;

texture_entries:
  %empty                      { $$ = ast_list_empty(); }
| texture_entries '[' expr opt_comma texture_body ']'
    { $$ = ast_list_add($1, ast_block(L, '[', @2, 1, V1($3), L1(@3), $5)); }
| texture_entries '[' texture_lead texture_items ']'
    { $$ = ast_list_add($1, ast_block(L, '[', @2, 0, NULL, NULL, ast_list_join($3, $4))); }
;

%type <list> texture_lead;
texture_lead:
  TEXTURE_ID                  { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
| pigment                     { $$ = ast_list_one($1); }
| normal                      { $$ = ast_list_one($1); }
| finish                      { $$ = ast_list_one($1); }
| texture_pattern
;

slope_entries:
  %empty                      { $$ = ast_list_empty(); }
| slope_entries '[' expr opt_comma expr ']'
    { $$ = ast_list_add($1, ast_new(L, '[', @2, 2, V2($3, $5), L2(@3, @5))); }
;

/* ---- Images (reference 3.4.6.1.5) ------------------------------------ */

/* [FILE_TYPE] "file" [gamma G] [premultiplied B]: the file's name (the
 * type is read from it) */
%type <val> image_spec;
image_spec:
  string
| image_type string           { $$ = $2; }
;

image_type:
  K_PNG | K_GIF | K_TGA | K_IFF | K_PPM | K_PGM | K_SYS | K_JPEG | K_TIFF
;

image_items:
  %empty                      { $$ = ast_list_empty(); }
| image_items image_item      { $$ = ast_list_add($1, $2); }
;

image_item:
  K_ONCE                      { $$ = ast_new(L, K_ONCE, @1, 0, NULL, NULL); }
| K_INTERPOLATE expr          { $$ = ast_new(L, K_INTERPOLATE, @1, 1, V1($2), L1(@2)); }
| K_MAP_TYPE expr             { $$ = ast_new(L, K_MAP_TYPE, @1, 1, V1($2), L1(@2)); }
| K_USE_COLOR                 { $$ = ast_new(L, K_USE_COLOR, @1, 0, NULL, NULL); }
| K_USE_INDEX                 { $$ = ast_new(L, K_USE_INDEX, @1, 0, NULL, NULL); }
| K_USE_ALPHA                 { $$ = ast_new(L, K_USE_ALPHA, @1, 0, NULL, NULL); }
| K_REPEAT expr               { $$ = ast_new(L, K_REPEAT, @1, 1, V1($2), L1(@2)); }
| K_OFFSET expr               { $$ = ast_new(L, K_OFFSET, @1, 1, V1($2), L1(@2)); }
| K_GAMMA expr                { $$ = ast_new(L, K_GAMMA, @1, 1, V1($2), L1(@2)); }
| K_GAMMA K_SRGB              { $$ = ast_new(L, K_SRGB, @1, 0, NULL, NULL); }
| K_PREMULTIPLIED expr        { $$ = ast_new(L, K_PREMULTIPLIED, @1, 1, V1($2), L1(@2)); }
| K_BUMP_SIZE expr            { $$ = ast_new(L, K_BUMP_SIZE, @1, 1, V1($2), L1(@2)); }
| K_FILTER K_ALL expr         { $$ = ast_new(L, K_FILTER, @1, 1, V1($3), L1(@3)); }
| K_FILTER expr ',' expr      { $$ = ast_new(L, K_FILTER, @1, 2, V2($2, $4), L2(@2, @4)); }
| K_TRANSMIT K_ALL expr       { $$ = ast_new(L, K_TRANSMIT, @1, 1, V1($3), L1(@3)); }
| K_TRANSMIT expr ',' expr    { $$ = ast_new(L, K_TRANSMIT, @1, 2, V2($2, $4), L2(@2, @4)); }
;

/* material { [MATERIAL_ID] texture {} interior_texture {} interior {}
 * TRANSFORMATIONS } */
material:
  K_MATERIAL '{' material_head material_items '}'
    { $$ = ast_block(L, K_MATERIAL, @1, 0, NULL, NULL, ast_list_join($3, $4)); }
;

material_head:
  %empty                      { $$ = ast_list_empty(); }
| MATERIAL_ID                 { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
;

material_items:
  %empty                      { $$ = ast_list_empty(); }
| material_items material_item { $$ = ast_list_add($1, $2); }
;

material_item:
  texture
| interior
| transformation
| K_INTERIOR_TEXTURE '{' texture_body '}'
    { $$ = ast_block(L, K_INTERIOR_TEXTURE, @1, 0, NULL, NULL, $3); }
;

finish:
  K_FINISH '{' finish_head finish_items '}'
    { $$ = ast_block(L, K_FINISH, @1, 0, NULL, NULL, ast_list_join($3, $4)); }
;

finish_head:
  %empty                      { $$ = ast_list_empty(); }
| FINISH_ID                   { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
;

finish_items:
  %empty                      { $$ = ast_list_empty(); }
| finish_items finish_item    { $$ = ast_list_add($1, $2); }
;

finish_item:
  K_AMBIENT colour            { $$ = ast_new(L, K_AMBIENT, @1, 1, V1($2), L1(@2)); }
/* subsurface { translucency C }: read, not simulated (said so) */
| K_SUBSURFACE '{' sim_items '}' { $$ = ast_new(L, K_SUBSURFACE, @1, 0, NULL, NULL); }
| K_EMISSION colour           { $$ = ast_new(L, K_EMISSION, @1, 1, V1($2), L1(@2)); }
| K_DIFFUSE expr              { $$ = ast_new(L, K_DIFFUSE, @1, 1, V1($2), L1(@2)); }
/* front, back */
| K_DIFFUSE expr opt_comma expr { $$ = ast_new(L, K_DIFFUSE, @1, 2, V2($2, $4), L2(@2, @4)); }
/* albedo: scaled so that 1 sends back all the light that comes in */
| K_DIFFUSE K_ALBEDO expr     { $$ = ast_new(L, K_ALBEDO, @1, 1, V1($3), L1(@3)); }
| K_DIFFUSE K_ALBEDO expr opt_comma expr
    { $$ = ast_new(L, K_ALBEDO, @1, 2, V2($3, $5), L2(@3, @5)); }
/* phong albedo V, specular albedo V: a second value marks albedo */
| K_PHONG K_ALBEDO expr       { $$ = ast_new(L, K_PHONG, @1, 2, V2($3, value_float(1)), L2(@3, @2)); }
| K_SPECULAR K_ALBEDO expr    { $$ = ast_new(L, K_SPECULAR, @1, 2, V2($3, value_float(1)), L2(@3, @2)); }
| K_CRAND expr                { $$ = ast_new(L, K_CRAND, @1, 1, V1($2), L1(@2)); }
| K_IRID '{' expr irid_items '}'
    { $$ = ast_block(L, K_IRID, @1, 1, V1($3), L1(@3), $4); }
| K_BRILLIANCE expr           { $$ = ast_new(L, K_BRILLIANCE, @1, 1, V1($2), L1(@2)); }
| K_PHONG expr                { $$ = ast_new(L, K_PHONG, @1, 1, V1($2), L1(@2)); }
| K_PHONG_SIZE expr           { $$ = ast_new(L, K_PHONG_SIZE, @1, 1, V1($2), L1(@2)); }
| K_SPECULAR expr             { $$ = ast_new(L, K_SPECULAR, @1, 1, V1($2), L1(@2)); }
| K_ROUGHNESS expr            { $$ = ast_new(L, K_ROUGHNESS, @1, 1, V1($2), L1(@2)); }
| K_METALLIC opt_num          { $$ = ast_new(L, K_METALLIC, @1, 1, V1($2), L1(@1)); }
| K_REFLECTION colour         { $$ = ast_new(L, K_REFLECTION, @1, 1, V1($2), L1(@2)); }
| K_REFLECTION '{' colour refl_items '}'
    { $$ = ast_block(L, K_REFLECTION, @1, 1, V1($3), L1(@3), $4); }
| K_REFLECTION '{' colour opt_comma colour2 refl_items '}'
    { $$ = ast_block(L, K_REFLECTION, @1, 2, V2($3, $5), L2(@3, @5), $6); }
| K_REFLECTION_EXPONENT expr  { $$ = ast_new(L, K_REFLECTION_EXPONENT, @1, 1, V1($2), L1(@2)); }
| K_CONSERVE_ENERGY opt_num   { $$ = ast_new(L, K_CONSERVE_ENERGY, @1, 1, V1($2), L1(@1)); }
;

/* The settings of simulations scry does not do (radiosity, photons,
 * subsurface): their values are read and checked as expressions, then
 * dropped. */
sim_items:
  %empty
| sim_items sim_kw sim_args
;

sim_args:
  %empty
| sim_arg_list
;

sim_arg_list:
  expr                        { (void)$1; }
| string                      { (void)$1; }
| sim_arg_list ',' expr       { (void)$3; }
;

sim_kw:
  K_ADC_BAILOUT | K_ALWAYS_SAMPLE | K_BRIGHTNESS | K_COUNT | K_ERROR_BOUND
| K_GRAY_THRESHOLD | K_LOW_ERROR_FACTOR | K_MAX_SAMPLE | K_MEDIA
| K_MAXIMUM_REUSE | K_MINIMUM_REUSE | K_NEAREST_COUNT | K_NORMAL
| K_PRETRACE_START | K_PRETRACE_END | K_RECURSION_LIMIT | K_SUBSURFACE
| K_SPACING | K_GATHER | K_JITTER | K_MAX_TRACE_LEVEL | K_SAVE_FILE
| K_LOAD_FILE | K_AUTOSTOP | K_EXPAND_THRESHOLDS | K_RADIUS | K_TARGET
| K_REFRACTION | K_REFLECTION | K_COLLECT | K_PASS_THROUGH | K_IMPORTANCE
| K_AREA_LIGHT | K_SPLIT_UNION | K_TRANSLUCENCY | K_SAMPLES | K_RADIOSITY
;

irid_items:
  %empty                      { $$ = ast_list_empty(); }
| irid_items irid_item        { $$ = ast_list_add($1, $2); }
;

irid_item:
  K_THICKNESS expr            { $$ = ast_new(L, K_THICKNESS, @1, 1, V1($2), L1(@2)); }
| K_TURBULENCE expr           { $$ = ast_new(L, K_TURBULENCE, @1, 1, V1($2), L1(@2)); }
;

refl_items:
  %empty                      { $$ = ast_list_empty(); }
| refl_items refl_item        { $$ = ast_list_add($1, $2); }
;

refl_item:
  K_FRESNEL opt_num           { $$ = ast_new(L, K_FRESNEL, @1, 1, V1($2), L1(@1)); }
| K_FALLOFF expr              { $$ = ast_new(L, K_FALLOFF, @1, 1, V1($2), L1(@2)); }
| K_EXPONENT expr             { $$ = ast_new(L, K_EXPONENT, @1, 1, V1($2), L1(@2)); }
| K_METALLIC opt_num          { $$ = ast_new(L, K_METALLIC, @1, 1, V1($2), L1(@1)); }
;

interior:
  K_INTERIOR '{' interior_head interior_items '}'
    { $$ = ast_block(L, K_INTERIOR, @1, 0, NULL, NULL, ast_list_join($3, $4)); }
;

interior_head:
  %empty                      { $$ = ast_list_empty(); }
| INTERIOR_ID                 { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
;

interior_items:
  %empty                      { $$ = ast_list_empty(); }
| interior_items interior_item { $$ = ast_list_add($1, $2); }
;

interior_item:
  K_IOR expr                  { $$ = ast_new(L, K_IOR, @1, 1, V1($2), L1(@2)); }
| K_FADE_DISTANCE expr        { $$ = ast_new(L, K_FADE_DISTANCE, @1, 1, V1($2), L1(@2)); }
| K_FADE_POWER expr           { $$ = ast_new(L, K_FADE_POWER, @1, 1, V1($2), L1(@2)); }
| K_FADE_COLOR colour         { $$ = ast_new(L, K_FADE_COLOR, @1, 1, V1($2), L1(@2)); }
| K_DISPERSION expr           { $$ = ast_new(L, K_DISPERSION, @1, 1, V1($2), L1(@2)); }
| K_DISPERSION_SAMPLES expr   { $$ = ast_new(L, K_DISPERSION_SAMPLES, @1, 1, V1($2), L1(@2)); }
| K_CAUSTICS expr             { $$ = ast_new(L, K_CAUSTICS, @1, 1, V1($2), L1(@2)); }
;

/* ---- Camera and global settings -------------------------------------- */

camera:
  K_CAMERA '{' camera_head camera_items '}'
    { $$ = ast_block(L, K_CAMERA, @1, 0, NULL, NULL, ast_list_join($3, $4)); }
;

camera_head:
  %empty                      { $$ = ast_list_empty(); }
| CAMERA_ID                   { $$ = ast_list_one(ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1))); }
;

camera_items:
  %empty                      { $$ = ast_list_empty(); }
| camera_items camera_item    { $$ = ast_list_add($1, $2); }
;

camera_item:
  K_PERSPECTIVE               { $$ = ast_new(L, K_PERSPECTIVE, @1, 0, NULL, NULL); }
| K_ORTHOGRAPHIC              { $$ = ast_new(L, K_ORTHOGRAPHIC, @1, 0, NULL, NULL); }
| K_LOCATION expr             { $$ = ast_new(L, K_LOCATION, @1, 1, V1($2), L1(@2)); }
| K_LOOK_AT expr              { $$ = ast_new(L, K_LOOK_AT, @1, 1, V1($2), L1(@2)); }
| K_DIRECTION expr            { $$ = ast_new(L, K_DIRECTION, @1, 1, V1($2), L1(@2)); }
| K_UP expr                   { $$ = ast_new(L, K_UP, @1, 1, V1($2), L1(@2)); }
| K_RIGHT expr                { $$ = ast_new(L, K_RIGHT, @1, 1, V1($2), L1(@2)); }
| K_SKY expr                  { $$ = ast_new(L, K_SKY, @1, 1, V1($2), L1(@2)); }
| K_ANGLE expr                { $$ = ast_new(L, K_ANGLE, @1, 1, V1($2), L1(@2)); }
/* spherical: horizontal, vertical */
| K_ANGLE expr ',' expr       { $$ = ast_new(L, K_ANGLE, @1, 2, V2($2, $4), L2(@2, @4)); }
| K_FISHEYE                   { $$ = ast_new(L, K_FISHEYE, @1, 0, NULL, NULL); }
| K_ULTRA_WIDE_ANGLE          { $$ = ast_new(L, K_ULTRA_WIDE_ANGLE, @1, 0, NULL, NULL); }
| K_OMNIMAX                   { $$ = ast_new(L, K_OMNIMAX, @1, 0, NULL, NULL); }
| K_PANORAMIC                 { $$ = ast_new(L, K_PANORAMIC, @1, 0, NULL, NULL); }
| K_SPHERICAL                 { $$ = ast_new(L, K_SPHERICAL, @1, 0, NULL, NULL); }
| K_CYLINDER expr             { $$ = ast_new(L, K_CYLINDER, @1, 1, V1($2), L1(@2)); }
| K_APERTURE expr             { $$ = ast_new(L, K_APERTURE, @1, 1, V1($2), L1(@2)); }
| K_BLUR_SAMPLES expr         { $$ = ast_new(L, K_BLUR_SAMPLES, @1, 1, V1($2), L1(@2)); }
| K_BLUR_SAMPLES expr ',' expr
    { $$ = ast_new(L, K_BLUR_SAMPLES, @1, 2, V2($2, $4), L2(@2, @4)); }
| K_FOCAL_POINT expr          { $$ = ast_new(L, K_FOCAL_POINT, @1, 1, V1($2), L1(@2)); }
| K_CONFIDENCE expr           { $$ = ast_new(L, K_CONFIDENCE, @1, 1, V1($2), L1(@2)); }
| K_VARIANCE expr             { $$ = ast_new(L, K_VARIANCE, @1, 1, V1($2), L1(@2)); }
| transformation
;

gs_items:
  %empty                      { $$ = ast_list_empty(); }
| gs_items gs_item            { $$ = ast_list_add($1, $2); }
;

gs_item:
  K_ASSUMED_GAMMA expr        { $$ = ast_new(L, K_ASSUMED_GAMMA, @1, 1, V1($2), L1(@2)); }
| K_ASSUMED_GAMMA K_SRGB      { $$ = ast_new(L, K_SRGB, @1, 0, NULL, NULL); }
| K_MAX_TRACE_LEVEL expr      { $$ = ast_new(L, K_MAX_TRACE_LEVEL, @1, 1, V1($2), L1(@2)); }
| K_ADC_BAILOUT expr          { $$ = ast_new(L, K_ADC_BAILOUT, @1, 1, V1($2), L1(@2)); }
| K_AMBIENT_LIGHT colour      { $$ = ast_new(L, K_AMBIENT_LIGHT, @1, 1, V1($2), L1(@2)); }
/* read, so that scenes using them render (without them, and told so) */
| K_RADIOSITY '{' sim_items '}' { $$ = ast_new(L, K_RADIOSITY, @1, 0, NULL, NULL); }
| K_PHOTONS '{' sim_items '}'   { $$ = ast_new(L, K_PHOTONS, @1, 0, NULL, NULL); }
| K_SUBSURFACE '{' sim_items '}' { $$ = ast_new(L, K_SUBSURFACE, @1, 0, NULL, NULL); }
/* the scale of subsurface scattering, which is not simulated */
| K_MM_PER_UNIT expr          { $$ = ast_new(L, K_MM_PER_UNIT, @1, 1, V1($2), L1(@2)); }
| K_MAX_INTERSECTIONS expr    { $$ = ast_new(L, K_MAX_INTERSECTIONS, @1, 1, V1($2), L1(@2)); }
| K_NUMBER_OF_WAVES expr      { $$ = ast_new(L, K_NUMBER_OF_WAVES, @1, 1, V1($2), L1(@2)); }
| K_NOISE_GENERATOR expr      { $$ = ast_new(L, K_NOISE_GENERATOR, @1, 1, V1($2), L1(@2)); }
| K_IRID_WAVELENGTH colour    { $$ = ast_new(L, K_IRID_WAVELENGTH, @1, 1, V1($2), L1(@2)); }
| K_CHARSET K_ASCII           { $$ = ast_new(L, K_CHARSET, @1, 0, NULL, NULL); }
| K_CHARSET K_UTF8            { $$ = ast_new(L, K_CHARSET, @1, 0, NULL, NULL); }
| K_CHARSET K_SYS             { $$ = ast_new(L, K_CHARSET, @1, 0, NULL, NULL); }
;

/* ---- Colours --------------------------------------------------------- */

/* COLOR: [color] (rgb... VECTOR | EXPRESSION | nothing) [red F | green F
 * | blue F | filter F | transmit F]...  A plain expression keeps its own
 * type (`#declare A = 5;` is a float); any colour keyword makes the
 * result a colour. */
colour:
  colour_head colour_items %prec OPT_COMMA { $$ = expr_colour_items(L, $1, $2, false); }
| colour_item colour_items %prec OPT_COMMA { $$ = expr_colour_items(L, value_colour(0, 0, 0, 0, 0),
                                                      ast_list_join(ast_list_one($1), $2), true); }
;

/* The second colour of reflection { min max } may not start with a
 * component keyword, which would belong to the first. */
colour2:
  colour_head colour_items    { $$ = expr_colour_items(L, $1, $2, false); }
;

colour_head:
  expr %prec OPT_COMMA
| rgb_form
| kw_colour
;

kw_colour:
  K_COLOR colour_item         { $$ = expr_colour_items(L, value_colour(0, 0, 0, 0, 0),
                                                      ast_list_one($2), true); }
| K_COLOR expr %prec OPT_COMMA { $$ = expr_to_colour(L, $2, @2); }
| K_COLOR rgb_form            { $$ = $2; }
;

rgb_form:
  K_RGB expr %prec OPT_COMMA { $$ = expr_rgb(L, K_RGB, $2, @2); }
| K_RGBF expr %prec OPT_COMMA { $$ = expr_rgb(L, K_RGBF, $2, @2); }
| K_RGBT expr %prec OPT_COMMA { $$ = expr_rgb(L, K_RGBT, $2, @2); }
| K_RGBFT expr %prec OPT_COMMA { $$ = expr_rgb(L, K_RGBFT, $2, @2); }
| K_SRGB expr %prec OPT_COMMA { $$ = expr_rgb(L, K_SRGB, $2, @2); }
| K_SRGBF expr %prec OPT_COMMA { $$ = expr_rgb(L, K_SRGBF, $2, @2); }
| K_SRGBT expr %prec OPT_COMMA { $$ = expr_rgb(L, K_SRGBT, $2, @2); }
| K_SRGBFT expr %prec OPT_COMMA { $$ = expr_rgb(L, K_SRGBFT, $2, @2); }
;

colour_items:
  %empty                      { $$ = ast_list_empty(); }
| colour_items colour_item    { $$ = ast_list_add($1, $2); }
;

colour_item:
  K_RED expr %prec OPT_COMMA { $$ = ast_new(L, K_RED, @1, 1, V1($2), L1(@2)); }
| K_GREEN expr %prec OPT_COMMA { $$ = ast_new(L, K_GREEN, @1, 1, V1($2), L1(@2)); }
| K_BLUE expr %prec OPT_COMMA { $$ = ast_new(L, K_BLUE, @1, 1, V1($2), L1(@2)); }
| K_FILTER expr %prec OPT_COMMA { $$ = ast_new(L, K_FILTER, @1, 1, V1($2), L1(@2)); }
| K_TRANSMIT expr %prec OPT_COMMA { $$ = ast_new(L, K_TRANSMIT, @1, 1, V1($2), L1(@2)); }
;

/* ---- Expressions ----------------------------------------------------- */

/* Arithmetic: unary + - ! bind tightest (after the '.' of members), then
 * * /, then + -; the precedence declarations above say so, which keeps
 * each number or identifier a single reduction.  Relational, logical and
 * conditional operators exist only inside parentheses (full), which is
 * how POV-Ray tells `<` as "less than" from `<` opening a vector. */
expr:
  NUMBER                      { $$ = value_float($1); }
| NUM_ID
| vector
| '(' full ')'                { $$ = value_plain($2); }
| const_kw                    { $$ = expr_constant(L, $1, @1); }
| num_fn '(' args ')'         { $$ = expr_call(L, $1, @1, $3); }
| FUNCTION_ID '(' args ')'    { $$ = fnp_call(L, $1, $3, @1); }
| SPLINE_ID '(' full ')'      { $$ = expr_spline_at(L, $1, $3, 0, @3); }
| SPLINE_ID '(' full opt_comma spline_kind ')'
    { $$ = expr_spline_at(L, $1, $3, (int)$5, @3); }
| K_DEFINED '(' defined_arg ')'  { $$ = value_float($3); }
| K_DIMENSIONS '(' ARRAY_ID ')'  { $$ = value_float($3.u.arr->ndims); }
| K_DIMENSION_SIZE '(' ARRAY_ID opt_comma expr ')'
    { $$ = eval_dimension_size(L, $3, $5, @5); }
| K_INSIDE '(' OBJECT_ID opt_comma expr ')'   { $$ = eval_inside(L, $3, $5, @5); }
| K_MIN_EXTENT '(' OBJECT_ID ')'        { $$ = eval_extent(L, $3, false, @3); }
| K_MAX_EXTENT '(' OBJECT_ID ')'        { $$ = eval_extent(L, $3, true, @3); }
| K_TRACE '(' OBJECT_ID opt_comma expr opt_comma expr ')'
    { $$ = eval_trace(L, $3, $5, $7, NULL, @1); }
| K_TRACE '(' OBJECT_ID opt_comma expr opt_comma expr opt_comma IDENT ')'
    { $$ = eval_trace(L, $3, $5, $7, &$9, @1); }
| K_TRACE '(' OBJECT_ID opt_comma expr opt_comma expr opt_comma NUM_ID ')'
    { sym_id s = L->last_ident; $$ = eval_trace(L, $3, $5, $7, &s, @1); }
| expr '+' expr               { $$ = expr_binary(L, '+', $1, $3, @2); }
| expr '-' expr               { $$ = expr_binary(L, '-', $1, $3, @2); }
| expr '*' expr               { $$ = expr_binary(L, '*', $1, $3, @2); }
| expr '/' expr               { $$ = expr_binary(L, '/', $1, $3, @2); }
| '-' expr %prec UNARY        { $$ = expr_unary(L, '-', $2, @1); }
| '+' expr %prec UNARY        { $$ = expr_unary(L, '+', $2, @1); }
| '!' expr %prec UNARY        { $$ = expr_unary(L, '!', $2, @1); }
| expr '.' member             { $$ = expr_member(L, $1, $3, @3); }
;

member:
  K_X { $$ = K_X; } | K_Y { $$ = K_Y; } | K_Z { $$ = K_Z; } | K_T { $$ = K_T; }
| K_U { $$ = K_U; } | K_V { $$ = K_V; } | K_RED { $$ = K_RED; }
| K_GREEN { $$ = K_GREEN; } | K_BLUE { $$ = K_BLUE; }
| K_FILTER { $$ = K_FILTER; } | K_TRANSMIT { $$ = K_TRANSMIT; }
| K_GRAY { $$ = K_GRAY; }
;

/* defined(NAME): an identifier of any kind is defined; an undeclared one
 * or an array element not yet given a value is not. */
defined_arg:
  IDENT { $$ = 0; } | UNDEFINED_ELEM { $$ = 0; }
| NUM_ID { $$ = 1; } | STRING_ID { $$ = 1; } | any_id { $$ = 1; }
| OBJECT_ID { $$ = 1; }
| MACRO_ID { $$ = 1; }
;

/* Commas between components are optional, as in POV-Ray: <1 -2 3> is
 * <1-2, 3>, since an expression goes on as long as it can. */
vector:
  VECTOR_LIT
| '<' expr opt_comma expr '>'       { $$ = expr_pack(L, @1, 2, V2($2, $4)); }
| '<' expr opt_comma expr opt_comma expr '>'
    { $$ = expr_pack(L, @1, 3, (value[]){$2, $4, $6}); }
| '<' expr opt_comma expr opt_comma expr opt_comma expr '>'
    { $$ = expr_pack(L, @1, 4, (value[]){$2, $4, $6, $8}); }
| '<' expr opt_comma expr opt_comma expr opt_comma expr opt_comma expr '>'
    { $$ = expr_pack(L, @1, 5, (value[]){$2, $4, $6, $8, $10}); }
/* a comma after the last component, which POV-Ray accepts */
| '<' expr opt_comma expr ',' '>'   { $$ = expr_pack(L, @1, 2, V2($2, $4)); }
| '<' expr opt_comma expr opt_comma expr ',' '>'
    { $$ = expr_pack(L, @1, 3, (value[]){$2, $4, $6}); }
| '<' expr opt_comma expr opt_comma expr opt_comma expr ',' '>'
    { $$ = expr_pack(L, @1, 4, (value[]){$2, $4, $6, $8}); }
| '<' expr opt_comma expr opt_comma expr opt_comma expr opt_comma expr ',' '>'
    { $$ = expr_pack(L, @1, 5, (value[]){$2, $4, $6, $8, $10}); }
;

full:
  expr %prec OPT_COMMA
| full '?' full ':' full      { $$ = expr_select(L, $1, $3, $5, @1); }
| full '&' full               { $$ = expr_binary(L, '&', $1, $3, @2); }
| full '|' full               { $$ = expr_binary(L, '|', $1, $3, @2); }
| full rel_op full %prec '<'  { $$ = expr_binary(L, $2, $1, $3, @2); }
| string rel_op string        { $$ = expr_binary(L, $2, $1, $3, @2); }
;

rel_op:
  '<' { $$ = '<'; } | LE { $$ = LE; } | '=' { $$ = '='; } | NE { $$ = NE; }
| GE { $$ = GE; } | '>' { $$ = '>'; }
;

const_kw:
  K_PI { $$ = K_PI; } | K_TRUE { $$ = K_TRUE; } | K_FALSE { $$ = K_FALSE; }
| K_YES { $$ = K_YES; } | K_NO { $$ = K_NO; } | K_ON { $$ = K_ON; }
| K_OFF { $$ = K_OFF; } | K_X { $$ = K_X; } | K_Y { $$ = K_Y; }
| K_Z { $$ = K_Z; } | K_T { $$ = K_T; } | K_U { $$ = K_U; } | K_V { $$ = K_V; }
| K_VERSION { $$ = K_VERSION; } | K_CLOCK { $$ = K_CLOCK; }
| K_CLOCK_DELTA { $$ = K_CLOCK_DELTA; } | K_CLOCK_ON { $$ = K_CLOCK_ON; }
| K_INITIAL_CLOCK { $$ = K_INITIAL_CLOCK; } | K_FINAL_CLOCK { $$ = K_FINAL_CLOCK; }
| K_INITIAL_FRAME { $$ = K_INITIAL_FRAME; } | K_FINAL_FRAME { $$ = K_FINAL_FRAME; }
| K_FRAME_NUMBER { $$ = K_FRAME_NUMBER; } | K_IMAGE_WIDTH { $$ = K_IMAGE_WIDTH; }
| K_IMAGE_HEIGHT { $$ = K_IMAGE_HEIGHT; } | K_NOW { $$ = K_NOW; }
;

/* Built-in functions that return a number; expr.c holds their table. */
num_fn:
  K_ABS { $$ = K_ABS; } | K_ACOS { $$ = K_ACOS; } | K_ACOSH { $$ = K_ACOSH; }
| K_ASC { $$ = K_ASC; } | K_ASIN { $$ = K_ASIN; } | K_ASINH { $$ = K_ASINH; }
| K_ATAN { $$ = K_ATAN; } | K_ATAN2 { $$ = K_ATAN2; } | K_ATANH { $$ = K_ATANH; }
| K_CEIL { $$ = K_CEIL; } | K_COS { $$ = K_COS; } | K_COSH { $$ = K_COSH; }
| K_DEGREES { $$ = K_DEGREES; } | K_DIV { $$ = K_DIV; } | K_EXP { $$ = K_EXP; }
| K_FLOOR { $$ = K_FLOOR; } | K_INT { $$ = K_INT; } | K_LN { $$ = K_LN; }
| K_LOG { $$ = K_LOG; } | K_MAX { $$ = K_MAX; } | K_MIN { $$ = K_MIN; }
| K_MOD { $$ = K_MOD; } | K_POW { $$ = K_POW; } | K_RADIANS { $$ = K_RADIANS; }
| K_SELECT { $$ = K_SELECT; } | K_SIN { $$ = K_SIN; } | K_SINH { $$ = K_SINH; }
| K_SQRT { $$ = K_SQRT; } | K_STRCMP { $$ = K_STRCMP; } | K_STRLEN { $$ = K_STRLEN; }
| K_TAN { $$ = K_TAN; } | K_TANH { $$ = K_TANH; } | K_VAL { $$ = K_VAL; }
| K_VDOT { $$ = K_VDOT; } | K_VLENGTH { $$ = K_VLENGTH; }
| K_VAXIS_ROTATE { $$ = K_VAXIS_ROTATE; } | K_VCROSS { $$ = K_VCROSS; }
| K_VNORMALIZE { $$ = K_VNORMALIZE; } | K_VROTATE { $$ = K_VROTATE; }
| K_BITWISE_AND { $$ = K_BITWISE_AND; } | K_BITWISE_OR { $$ = K_BITWISE_OR; }
| K_BITWISE_XOR { $$ = K_BITWISE_XOR; } | K_FILE_EXISTS { $$ = K_FILE_EXISTS; }
| K_SEED { $$ = K_SEED; } | K_RAND { $$ = K_RAND; }
| K_VTURBULENCE { $$ = K_VTURBULENCE; }
;

args:
  %empty                      { $$ = ast_list_empty(); }
| arg_list
;

/* POV-Ray reads the comma between two arguments of a built-in function
 * as optional (pow(2 3), vdot(A B)); an operator after an argument goes
 * on with it (pow(2 -3) is pow(-1)), as there */
arg_list:
  arg                         { $$ = ast_list_one($1); }
| arg_list ',' arg            { $$ = ast_list_add($1, $3); }
| arg_list arg %prec OPT_COMMA
    { $2->flags |= AST_NO_COMMA; $$ = ast_list_add($1, $2); }
;

/* (a '<' after an argument compares, as in POV-Ray, rather than open a
 * vector as the next argument: %prec OPT_COMMA) */
arg:
  full %prec OPT_COMMA        { $$ = ast_new(L, AST_VALUE, @1, 1, V1($1), L1(@1)); }
| string %prec OPT_COMMA      { $$ = ast_new(L, AST_VALUE, @1, 1, V1($1), L1(@1)); }
;

/* ---- User functions (reference 3.3.1.8) ----------------------------- */

/* function [(PARAMS)] { BODY }: the token source has read the parameter
 * list and bound the names, so the body's identifiers arrive as
 * FNPARAM_ID; x, y, z, u, v and t arrive as keywords and are looked up
 * among the parameters here. */
/* spline { [KIND] [SPLINE] T, POINT [,] ... } (reference 3.3.1.11) */
spline_value:
  K_SPLINE '{' spline_items '}'  { $$ = expr_spline(L, @1, $3); }
;

spline_items:
  %empty                      { $$ = ast_list_empty(); }
| spline_items spline_item    { $$ = $2 ? ast_list_add($1, $2) : $1; }
;

spline_item:
  spline_kind                 { $$ = ast_new(L, $1, @1, 0, NULL, NULL); }
| SPLINE_ID                   { $$ = ast_new(L, AST_IDENT, @1, 1, V1($1), L1(@1)); }
| expr %prec OPT_COMMA        { $$ = ast_new(L, AST_VALUE, @1, 1, V1($1), L1(@1)); }
| ','                         { $$ = NULL; }
;

%type <num> spline_kind;
spline_kind:
  K_LINEAR_SPLINE { $$ = K_LINEAR_SPLINE; } | K_QUADRATIC_SPLINE { $$ = K_QUADRATIC_SPLINE; }
| K_CUBIC_SPLINE { $$ = K_CUBIC_SPLINE; } | K_NATURAL_SPLINE { $$ = K_NATURAL_SPLINE; }
;

function_value:
  K_FUNCTION '{' fexpr '}'    { $$ = fnp_define(L, $3, @1); }
/* a spline as a function of one parameter, giving its points */
| K_FUNCTION '{' spline_value '}'  { $$ = expr_spline_function(L, $3, @1); }
| K_FUNCTION '{' SPLINE_ID '}'  { $$ = expr_spline_function(L, $3, @1); }
/* pattern functions: the pattern's value, or the pigment's colour */
| K_FUNCTION '{' K_PATTERN '{' pigment_body '}' '}'
    { $$ = evtex_pattern_function(L, ast_block(L, K_PATTERN, @3, 0, NULL, NULL, $5), @1); }
| K_FUNCTION '{' pigment '}'  { $$ = evtex_pattern_function(L, $3, @1); }
| K_FUNCTION '{' K_INTERNAL '(' expr ')' '}'
    { $$ = fnp_internal(L, $5, @5); }
;

/* Functions have their own precedence: | lowest, then &, then one
 * relational operator, then + -, then * /, then unary - +; relational
 * operators need no parentheses here. */
fexpr:
  f_and
| fexpr '|' f_and             { $$ = fnp_binary(L, FN_OR, $1, $3, @2); }
;

f_and:
  f_rel
| f_and '&' f_rel             { $$ = fnp_binary(L, FN_AND, $1, $3, @2); }
;

f_rel:
  f_sum
| f_sum '<' f_sum             { $$ = fnp_binary(L, FN_LT, $1, $3, @2); }
| f_sum LE f_sum              { $$ = fnp_binary(L, FN_LE, $1, $3, @2); }
| f_sum '=' f_sum             { $$ = fnp_binary(L, FN_EQ, $1, $3, @2); }
| f_sum NE f_sum              { $$ = fnp_binary(L, FN_NE, $1, $3, @2); }
| f_sum GE f_sum              { $$ = fnp_binary(L, FN_GE, $1, $3, @2); }
| f_sum '>' f_sum             { $$ = fnp_binary(L, FN_GT, $1, $3, @2); }
;

f_sum:
  f_term
| f_sum '+' f_term            { $$ = fnp_binary(L, FN_ADD, $1, $3, @2); }
| f_sum '-' f_term            { $$ = fnp_binary(L, FN_SUB, $1, $3, @2); }
;

f_term:
  f_unary
| f_term '*' f_unary          { $$ = fnp_binary(L, FN_MUL, $1, $3, @2); }
| f_term '/' f_unary          { $$ = fnp_binary(L, FN_DIV, $1, $3, @2); }
;

f_unary:
  f_prim
| '-' f_unary                 { $$ = fnp_unary(L, FN_NEG, $2, @1); }
| '+' f_unary                 { $$ = $2; }
;

f_prim:
  NUMBER                      { $$ = fn_node_const(&L->ast_mem, $1, @1); }
| NUM_ID                      { $$ = fnp_constant(L, $1, @1); }
| FNPARAM_ID                  { $$ = fn_node_local(&L->ast_mem, (int)$1.u.v[0], @1); }
| K_X { $$ = fnp_keyword(L, K_X, @1); } | K_Y { $$ = fnp_keyword(L, K_Y, @1); }
| K_Z { $$ = fnp_keyword(L, K_Z, @1); } | K_U { $$ = fnp_keyword(L, K_U, @1); }
| K_V { $$ = fnp_keyword(L, K_V, @1); } | K_T { $$ = fnp_keyword(L, K_T, @1); }
| const_kw2                   { $$ = fn_node_const(&L->ast_mem, $1, @1); }
| scene_kw                    { $$ = fnp_constant(L, expr_constant(L, $1, @1), @1); }
| '(' fexpr ')'               { $$ = $2; }
| num_fn '(' f_args ')'       { $$ = fnp_builtin(L, $1, $3, @1); }
| FUNCTION_ID '(' f_args ')'  { $$ = fnp_user_call(L, $1, $3, @1); }
| FUNCTION_ID '(' f_args ')' '.' member
    { $$ = fnp_user_call_part(L, $1, $3, $6, @6); }
| K_SUM '(' FNPARAM_ID ',' fexpr ',' fexpr ',' fexpr ')'
    { $$ = fnp_loop(L, FN_SUM, (int)$3.u.v[0], $5, $7, $9, @1); }
| K_PROD '(' FNPARAM_ID ',' fexpr ',' fexpr ',' fexpr ')'
    { $$ = fnp_loop(L, FN_PROD, (int)$3.u.v[0], $5, $7, $9, @1); }
;

/* values of the scene and the run, constant while a function runs */
%type <num> scene_kw;
scene_kw:
  K_VERSION { $$ = K_VERSION; } | K_CLOCK { $$ = K_CLOCK; }
| K_CLOCK_DELTA { $$ = K_CLOCK_DELTA; } | K_CLOCK_ON { $$ = K_CLOCK_ON; }
| K_INITIAL_CLOCK { $$ = K_INITIAL_CLOCK; } | K_FINAL_CLOCK { $$ = K_FINAL_CLOCK; }
| K_INITIAL_FRAME { $$ = K_INITIAL_FRAME; } | K_FINAL_FRAME { $$ = K_FINAL_FRAME; }
| K_FRAME_NUMBER { $$ = K_FRAME_NUMBER; } | K_IMAGE_WIDTH { $$ = K_IMAGE_WIDTH; }
| K_IMAGE_HEIGHT { $$ = K_IMAGE_HEIGHT; } | K_NOW { $$ = K_NOW; }
;

%type <num> const_kw2;
const_kw2:
  K_PI { $$ = 3.14159265358979323846; }
| K_TRUE { $$ = 1; } | K_YES { $$ = 1; } | K_ON { $$ = 1; }
| K_FALSE { $$ = 0; } | K_NO { $$ = 0; } | K_OFF { $$ = 0; }
;

f_args:
  %empty                      { $$ = fnp_list(L, NULL, NULL); }
| f_arg_list
;

f_arg_list:
  fexpr                       { $$ = fnp_list(L, NULL, $1); }
| f_arg_list ',' fexpr        { $$ = fnp_list(L, $1, $3); }
;

string:
  STRING
| STRING_ID
| K_INPUT_FILE_NAME           { $$ = eval_input_file_name(L); }
| str_fn '(' args ')'         { $$ = expr_call(L, $1, @1, $3); }
;

str_fn:
  K_CONCAT { $$ = K_CONCAT; } | K_STR { $$ = K_STR; } | K_CHR { $$ = K_CHR; }
| K_SUBSTR { $$ = K_SUBSTR; } | K_STRUPR { $$ = K_STRUPR; }
| K_STRLWR { $$ = K_STRLWR; } | K_VSTR { $$ = K_VSTR; }
| K_DATETIME { $$ = K_DATETIME; }
;

%%

static int yylex(YYSTYPE *lval, srcloc *loc, struct lang *L) {
  if (L->start_token) {
    int t = L->start_token;
    L->start_token = 0;
    *loc = source_here(L);
    return t;
  }
  return source_next(L, lval, loc);
}

/* ---- Messages -------------------------------------------------------- */

/* Only for bison's own failures: its stack grows past YYMAXDEPTH when
 * blocks are nested absurdly deep. */
static void yyerror(const srcloc *loc, struct lang *L, const char *msg) {
  if (L->aborted) return;
  L->aborted = true;
  diag_error(*loc, "%s: the scene nests blocks too deeply", msg);
}

/* How many expected tokens a syntax error lists before giving up on the
 * list: past a handful the list says nothing useful. */
#define MAX_EXPECTED 6

static bool is_word_token(int t) {
  return (t >= FIRST_KEYWORD_TOKEN && t <= LAST_KEYWORD_TOKEN) ||
         (t >= FIRST_DIRECTIVE_TOKEN && t <= LAST_DIRECTIVE_TOKEN);
}

/* A token's name for messages: keywords in quotes ('sphere'), the rest as
 * bison names them ("number", '{').  Symbols are numbered in declaration
 * order, so the keyword symbols form ranges too. */
static const char *symbol_text(yysymbol_kind_t sym) {
  static _Thread_local char buf[80];
  const char *name = yysymbol_name(sym);
  bool word = (sym >= YYTRANSLATE(FIRST_KEYWORD_TOKEN) &&
               sym <= YYTRANSLATE(LAST_KEYWORD_TOKEN)) ||
              (sym >= YYTRANSLATE(FIRST_DIRECTIVE_TOKEN) &&
               sym <= YYTRANSLATE(LAST_DIRECTIVE_TOKEN));
  if (!word) return name;
  snprintf(buf, sizeof buf, "'%s'", name);
  return buf;
}

static bool is_operator_symbol(yysymbol_kind_t s) {
  static const int ops[] = {'+', '-', '*', '/', '<', '>', '=', LE, GE, NE,
                            '&', '|', '?', ':', '.'};
  for (size_t i = 0; i < sizeof ops / sizeof *ops; i++)
    if (s == YYTRANSLATE(ops[i])) return true;
  return false;
}

static bool is_compare_symbol(yysymbol_kind_t s) {
  static const int ops[] = {'<', '>', '=', LE, GE, NE};
  for (size_t i = 0; i < sizeof ops / sizeof *ops; i++)
    if (s == YYTRANSLATE(ops[i])) return true;
  return false;
}

/* Identifier tokens that stand for a whole thing, never a number. */
static bool is_whole_thing_id(int tok) {
  switch (tok) {
  case OBJECT_ID: case TEXTURE_ID: case PIGMENT_ID: case FINISH_ID:
  case INTERIOR_ID: case TRANSFORM_ID: case CAMERA_ID: case ARRAY_ID:
  case STRING_ID: case FUNCTION_ID: case MACRO_ID: case NORMAL_ID:
  case COLOUR_MAP_ID: case PIGMENT_MAP_ID: case NORMAL_MAP_ID:
  case TEXTURE_MAP_ID: case SLOPE_MAP_ID: case MATERIAL_ID:
  case SKY_SPHERE_ID: case FOG_ID:
    return true;
  default: return false;
  }
}

static const char *article(const char *word) {
  return strchr("aeiou", word[0]) ? "an" : "a";
}

/* The token number of a symbol, for comparing with what the source sent. */
static int yysymbol_token(yysymbol_kind_t s) {
  for (int t = 0; t <= YYMAXUTOK; t++)
    if (YYTRANSLATE(t) == s) return t;
  return -1;
}

/* The identifier token a block takes as its base (pigment { P ... }). */
static int block_id_token(int kw) {
  switch (kw) {
  case K_PIGMENT: return PIGMENT_ID;
  case K_TEXTURE: return TEXTURE_ID;
  case K_FINISH: return FINISH_ID;
  case K_INTERIOR: return INTERIOR_ID;
  case K_CAMERA: return CAMERA_ID;
  case K_TRANSFORM: return TRANSFORM_ID;
  case K_SKY_SPHERE: return SKY_SPHERE_ID;
  case K_FOG: return FOG_ID;
  default: return 0;
  }
}

/* An identifier of the wrong kind right inside a block, as in
 * `pigment { TextureId }`: names the kind found and the kind the block
 * takes. */
static bool wrong_kind_in_block(struct lang *L, yysymbol_kind_t bad) {
  if (L->last_tok_sym == SYM_NONE || L->last_tok != yysymbol_token(bad) ||
      !is_whole_thing_id(L->last_tok) || L->n_open_braces == 0)
    return false;
  int kw = L->open_brace_kw[L->n_open_braces - 1];
  int want = block_id_token(kw);
  if (!want || want == L->last_tok) return false;
  const char *found = lex_token_name(L->last_tok);
  const char *wanted = lex_token_name(want);
  if (kw == K_TEXTURE && (L->last_tok == PIGMENT_ID ||
                          L->last_tok == NORMAL_ID || L->last_tok == FINISH_ID)) {
    diag_error(L->last_loc,
               "%s is %s %s: in texture { } it goes before the blocks "
               "(pigment { }, finish { } ...), after a texture identifier "
               "if there is one, as in POV-Ray",
               sym_name(L->last_tok_sym), article(found), found);
    return true;
  }
  diag_error(L->last_loc, "%s is %s %s, but %s { } takes %s %s here",
             sym_name(L->last_tok_sym), article(found), found,
             lex_keyword_name(kw), article(wanted), wanted);
  return true;
}

/* Expected tokens are listed when there are few; where an expression
 * may start (dozens of tokens) the message says "an expression". */
/* Does any state of the parser act on this token?  A keyword of POV-Ray's
 * that no rule uses is one scry reserves but does not have yet. */
static bool symbol_in_grammar(yysymbol_kind_t sym) {
  for (int s = 0; s < YYNSTATES; s++) {
    int n = yypact[s];
    if (yypact_value_is_default(n)) continue;
    n += sym;
    if (n >= 0 && n <= YYLAST && yycheck[n] == sym) return true;
  }
  return false;
}

/* A keyword of POV-Ray's that scry reserves but has no rule for yet:
 * isosurface, tiling..., and media outside the photons and radiosity
 * blocks.  Not the bare words of directives (declare, while), which
 * POV-Ray reserves too but which are written with '#'. */
static bool is_unbuilt_keyword(yysymbol_kind_t sym) {
  if (sym == YYSYMBOL_YYEMPTY) return false;
  /* media is a word of photons and radiosity blocks too: anywhere else it
     starts a media block */
  if (sym == YYTRANSLATE(K_MEDIA)) return true;
  int t = yysymbol_token(sym);
  if (t < FIRST_KEYWORD_TOKEN || t > LAST_KEYWORD_TOKEN) return false;
  const char *name = lex_keyword_name(t);
  return !lex_directive(name, strlen(name)) && !symbol_in_grammar(sym);
}

static int yyreport_syntax_error(const yypcontext_t *ctx, struct lang *L) {
  if (L->aborted) return 0;
  L->aborted = true;
  yysymbol_kind_t bad = yypcontext_token(ctx);
  /* an object statement from a template: as its first keyword */
  if (bad == YYSYMBOL_OBJECT_AST) bad = YYTRANSLATE(L->last_tok);
  const srcloc *at = yypcontext_location(ctx);
  if (bad == YYSYMBOL_IDENT) {
    eval_undeclared(L, *at);
    return 0;
  }
  if (bad == YYSYMBOL_UNDEFINED_ELEM) {
    diag_error(*at, "%s is used before it is given a value", L->undefined_elem);
    return 0;
  }
  const nested_parse *np = &L->parses[L->nesting];
  if (np->suspect) {
    diag_error(np->suspect_at, "expected ';' before this directive: POV-Ray "
               "needs ';' after a float, vector or color declaration");
    return 0;
  }
  if (bad == YYSYMBOL_YYEOF && L->n_open_braces) {
    diag_error(L->open_braces[L->n_open_braces - 1],
               "this '{' has no matching '}' (the file ends first)");
    return 0;
  }
  yysymbol_kind_t expected[YYNTOKENS];
  int n = yypcontext_expected_tokens(ctx, expected, YYNTOKENS);
  for (int i = 0; i < n; i++)
    if (expected[i] == YYSYMBOL_OBJECT_AST) {
      memmove(&expected[i], &expected[i + 1],
              (size_t)(n - i - 1) * sizeof *expected);
      n--;
      break;
    }
  bool expr = false, want_paren = false, want_brace = false;
  bool want_string = false, only_compare = n > 0;
  for (int i = 0; i < n; i++) {
    yysymbol_kind_t e = expected[i];
    expr |= e == YYSYMBOL_NUMBER;
    want_paren |= e == YYTRANSLATE(')');
    want_brace |= e == YYTRANSLATE('}');
    want_string |= e == YYSYMBOL_STRING;
    only_compare &= is_compare_symbol(e);
  }
  /* the identifier the parser just read, when it is the culprit */
  char name[96] = "";
  if (L->last_tok_sym != SYM_NONE && L->last_tok == yysymbol_token(bad))
    snprintf(name, sizeof name, " %s", sym_name(L->last_tok_sym));
  if (wrong_kind_in_block(L, bad)) return 0;
  if (is_operator_symbol(bad) && L->prev_tok_sym != SYM_NONE &&
      is_whole_thing_id(L->prev_tok)) {
    /* Ball + 1, A * 2 with A an array, S + "x" with S a string */
    const char *what = lex_token_name(L->prev_tok);
    diag_error(L->prev_loc, "%s is %s %s: it cannot be used with %s%s",
               sym_name(L->prev_tok_sym), article(what), what, symbol_text(bad),
               L->prev_tok == ARRAY_ID ? " (an element is A[i])"
               : L->prev_tok == STRING_ID ? " (join strings with concat())" : "");
    return 0;
  }
  if ((bad == YYSYMBOL_STRING || bad == YYSYMBOL_STRING_ID) && L->n_fns > 0) {
    diag_error(*at, "a function works on numbers only: strings cannot be used "
               "inside a function");
    return 0;
  }
  if (only_compare) {
    /* after a string inside an expression: concat((A ? "yes" : "no")) */
    diag_error(*at, "unexpected %s after a string: in an expression a string "
               "can only be compared with another one (?: and arithmetic "
               "need numbers)", symbol_text(bad));
    return 0;
  }
  /* a keyword no rule reads, or one scry reads elsewhere but not in this
     block, where POV-Ray gives it a meaning scry does not build */
  static const struct { int word, block; const char *what; } unbuilt[] = {
    {K_NORMAL, K_CAMERA, "a camera's normal"},
    {K_OBJECT, K_TEXTURE, "the object pattern in a texture"},
  };
  const char *part = is_unbuilt_keyword(bad) ? symbol_text(bad) : NULL;
  int block = L->n_open_braces ? L->open_brace_kw[L->n_open_braces - 1] : 0;
  for (size_t i = 0; !part && i < sizeof unbuilt / sizeof *unbuilt; i++)
    if (bad == YYTRANSLATE(unbuilt[i].word) && block == unbuilt[i].block)
      part = unbuilt[i].what;
  if (part) {
    diag_error(*at, "scry does not support %s yet (it is part of POV-Ray "
               "3.7's scene language)", part);
    return 0;
  }
  char msg[640];
  int len = snprintf(msg, sizeof msg, "unexpected %s%s",
                     bad == YYSYMBOL_YYEMPTY ? "token" : symbol_text(bad), name);
  srcloc open_at;
  int open = source_unclosed(L, &open_at);
  /* after a complete operand, what is missing is the closing token */
  bool after_operand = source_ends_operand(L->prev_tok);
  if (open == '(' && after_operand && (want_paren || !expr)) {
    len += snprintf(msg + len, sizeof msg - (size_t)len, "; expected ')'");
    diag_error(*at, "%s", msg);
    diag_note(open_at, "the '(' opened here is not closed");
    return 0;
  } else if (open == '<' && after_operand && !want_brace) {
    len += snprintf(msg + len, sizeof msg - (size_t)len, "; expected ',' or '>'");
    diag_error(*at, "%s", msg);
    diag_note(open_at, "the vector that begins here is not closed");
    return 0;
  } else if (want_string && !expr) {
    len += snprintf(msg + len, sizeof msg - (size_t)len, "; expected a string");
  } else if (expr) {
    len += snprintf(msg + len, sizeof msg - (size_t)len, "; expected an expression");
  } else if (n > 0 && n <= MAX_EXPECTED) {
    len += snprintf(msg + len, sizeof msg - (size_t)len, "; expected ");
    for (int i = 0; i < n && len < (int)sizeof msg - 64; i++) {
      const char *sep = i == 0 ? "" : i == n - 1 ? " or " : ", ";
      len += snprintf(msg + len, sizeof msg - (size_t)len, "%s%s", sep,
                      symbol_text(expected[i]));
    }
  }
  diag_error(*at, "%s", msg);
  return 0;
}

/* ---- Keyword tables, built from the token aliases above -------------- */

typedef struct kw_entry {
  const char *name; /* without quotes */
  uint32_t len;
  int token;
} kw_entry;

static struct {
  kw_entry *slots; /* open addressing, power-of-two size */
  size_t n_slots;
  bool built;
} kw;

static uint32_t kw_hash(const char *s, size_t n) {
  uint32_t h = 2166136261u;
  for (size_t i = 0; i < n; i++) h = (h ^ (unsigned char)s[i]) * 16777619u;
  return h;
}

static void kw_insert(const char *name, size_t len, int token) {
  size_t j = kw_hash(name, len) & (kw.n_slots - 1);
  while (kw.slots[j].name) j = (j + 1) & (kw.n_slots - 1);
  kw.slots[j].name = name;
  kw.slots[j].len = (uint32_t)len;
  kw.slots[j].token = token;
}

/* The names of the keyword and directive tokens are their spellings.  Runs once, before the first file is lexed;
 * the table is read-only afterwards. */
static void kw_build(void) {
  kw.n_slots = 2048;
  kw.slots = calloc(kw.n_slots, sizeof *kw.slots);
  if (!kw.slots) abort();
  for (int t = 256; t <= YYMAXUTOK; t++) {
    if (!is_word_token(t)) continue;
    const char *name = yysymbol_name(YYTRANSLATE(t));
    kw_insert(name, strlen(name), t);
  }
  kw.built = true;
}

static int kw_find(const char *s, size_t n) {
  if (!kw.built) kw_build();
  size_t j = kw_hash(s, n) & (kw.n_slots - 1);
  for (; kw.slots[j].name; j = (j + 1) & (kw.n_slots - 1))
    if (kw.slots[j].len == n && memcmp(kw.slots[j].name, s, n) == 0)
      return kw.slots[j].token;
  return 0;
}

/* Longest keyword, for the "colour" spelling buffer. */
#define KW_MAX_LEN 64

int lex_keyword(const char *s, size_t n) {
  if (n >= KW_MAX_LEN || s[0] < 'a' || s[0] > 'z') return 0;
  const char *colour = memmem(s, n, "colour", 6);
  if (!colour) return kw_find(s, n);
  /* British spelling: colour, colour_map, fade_colour... */
  char buf[KW_MAX_LEN];
  size_t pre = (size_t)(colour - s);
  memcpy(buf, s, pre);
  memcpy(buf + pre, "color", 5);
  memcpy(buf + pre + 5, colour + 6, n - pre - 6);
  return kw_find(buf, n - 1);
}

int lex_directive(const char *s, size_t n) {
  char buf[KW_MAX_LEN];
  if (n + 1 >= KW_MAX_LEN) return 0;
  buf[0] = '#';
  memcpy(buf + 1, s, n);
  return kw_find(buf, n + 1);
}

const char *lex_token_name(int kind) {
  return symbol_text(YYTRANSLATE(kind));
}

const char *lex_keyword_name(int kind) {
  return yysymbol_name(YYTRANSLATE(kind));
}

void parser_init(void) {
  if (!kw.built) kw_build();
}

int parser_run(struct lang *L) {
  return yyparse(L);
}
