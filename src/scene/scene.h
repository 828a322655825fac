/* The scene: plain data built by the evaluator's builders and read by
 * prepare and render.  Nothing here knows the scene language.
 *
 * Ownership: every entity lives in the scene's arena and is never freed
 * before the scene.  Entities are immutable once another entity refers to
 * them; the evaluator copies before it modifies (copy on write), so a
 * finish shared by a thousand textures is stored once. */
#ifndef SCRY_SCENE_SCENE_H
#define SCRY_SCENE_SCENE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "lang/diag.h"
#include "math/bbox.h"
#include "math/vec.h"
#include "math/xform.h"
#include "scene/colour.h"
#include "texture/material.h"
#include "util/arena.h"

/* ---- Surface: pigment, finish, texture, interior ---------------------- */

/* pigment, tnormal and blend_map: src/texture/material.h */

typedef struct finish {
  rgb ambient;  /* POV-Ray 3.7: a colour, default 0.1 */
  rgb emission; /* default 0 */
  double diffuse, brilliance;
  double phong, phong_size;
  double diffuse_back;        /* the far side's diffuse (experimental) */
  double specular, roughness; /* roughness is the inverse exponent */
  double crand;               /* random graininess of diffuse light */
  /* iridescence: amount, film thickness, turbulence of the thickness */
  double irid, irid_thickness, irid_turbulence;
  double metallic; /* highlight tint by the pigment, 0..1 */
  /* reflection: min at normal incidence, max at grazing, as POV-Ray's
   * reflection { min, max } block; the old form sets both */
  rgb refl_min, refl_max;
  double refl_falloff, refl_exponent, refl_metallic;
  bool refl_fresnel;
  bool conserve_energy;
} finish;

/* A texture is either plain (a pigment, a normal and a finish) or
 * patterned: a pattern choosing among the textures of a texture_map (or
 * of a material_map's image).  Layers are plain textures stacked with
 * next; a patterned texture stands alone. */
typedef enum texture_kind {
  TEXTURE_PLAIN,
  TEXTURE_MAP,      /* texture_map (and tiles): pat through map */
  TEXTURE_MATERIAL, /* material_map: pat (PAT_IMAGE) picks materials[] */
  TEXTURE_AVERAGE,  /* the map's textures averaged by weight */
  TEXTURE_UV        /* uv_mapping: the map's one texture at (u, v, 0) */
} texture_kind;

typedef struct texture texture;
struct texture {
  const pigment *pigment;
  const finish *finish;
  const tnormal *normal; /* NULL: the surface's own normal */
  /* Pattern space: world point to texture point.  The transforms applied
   * to an object after the texture was attached move the texture too. */
  xform *pattern;
  texture *next; /* next layer, below this one (POV-Ray lists layers top
                    first) */
  texture_kind kind;
  /* patterned textures: the pattern (its warps apply after `pattern`) and
   * the map, or the materials of a material_map */
  const struct pattern *pat;
  const blend_map *map;
  const texture *const *materials;
  uint32_t n_materials;
};

/* material { texture interior_texture interior }: a bundle an object
 * takes whole. */
typedef struct material {
  texture *tex;
  texture *interior_tex;
  const struct interior *interior;
} material;

typedef struct interior {
  double ior;
  double fade_distance, fade_power;
  rgb fade_colour;
  double dispersion;      /* violet's index over red's; 1: none */
  int dispersion_samples; /* bands of the spectrum (render/spectral.h) */
  double caustics;        /* fake caustics, 0: none */
} interior;

/* ---- Lights ---------------------------------------------------------- */

typedef enum light_kind { LIGHT_POINT, LIGHT_SPOT, LIGHT_CYLINDER } light_kind;

struct object;
struct light_group;

/* A light source, as POV-Ray defines it (reference 3.4.4.1). */
typedef struct light {
  light_kind kind;
  vec3 pos;
  vec3 point_at; /* spotlight, cylinder and parallel lights aim here */
  vec3 dir;      /* unit vector from pos to point_at (light_prepare) */
  rgb colour;
  bool shadowless; /* no shadows, no highlights */
  bool parallel;   /* rays along dir, from the plane through pos */
  /* spotlight: the cosines of the radius and falloff angles; cylinder:
     the radius and falloff distances from the axis; both: tightness */
  double radius, falloff, tightness;
  double fade_distance, fade_power;
  /* area light: size1 x size2 points spread over axis1 x axis2 */
  bool area, jitter, circular, orient, area_illumination;
  vec3 axis1, axis2;
  int size1, size2;
  int adaptive; /* subdivision levels always made before adapting */
  bool media_interaction, media_attenuation; /* accepted: no media yet */
  /* projected_through: only light that passes this object counts */
  struct object *projected_through;
  /* the light_group it belongs to; NULL for a light of the whole scene */
  const struct light_group *group;
  srcloc loc;
} light;

/* A light_group: its lights light only its objects; with global_lights
 * the scene's lights light them too. */
typedef struct light_group {
  light **lights;
  uint32_t n_lights;
  bool global_lights;
} light_group;

/* POV-Ray's defaults for a light (reference 3.4.4.1) */
#define LIGHT_ADAPTIVE_DEFAULT 100 /* that is, every point of the grid */
/* points along one axis of an area light, at most (a typo should not
   cost a whole render) */
#define LIGHT_MAX_AREA_SIZE 1024

/* ---- Objects ---------------------------------------------------------- */

struct shape_ops;

enum object_flags {
  OBJ_NO_SHADOW = 1 << 0,
  OBJ_HOLLOW = 1 << 1,            /* accepted: matters only for media */
  OBJ_HOLLOW_SET = 1 << 2,        /* hollow given explicitly (on or off) */
  OBJ_INVERSE = 1 << 3,           /* inside and outside swapped */
  OBJ_NO_IMAGE = 1 << 4,          /* not seen by camera rays */
  OBJ_NO_REFLECTION = 1 << 5,     /* not seen in reflections */
  OBJ_DOUBLE_ILLUMINATE = 1 << 6, /* lit on both sides */
  OBJ_UV_MAPPING = 1 << 7,        /* textures see the surface's (u, v) */
  /* set by csg_prepare on a primitive inverted an odd number of times,
   * by itself and the CSG nodes above it: its normal is turned round */
  OBJ_NORMAL_FLIP = 1 << 8,
  /* cutaway_textures on a difference or intersection: its children given
   * no texture show the textures of the children they cut into */
  OBJ_CUTAWAY = 1 << 9,
};

typedef struct object object;

/* The parts of an object few objects have, kept apart so that the common
 * object stays small (a scene may hold millions). */
typedef struct object_more {
  /* clipped_by: only the surface inside all of these is kept */
  object **clip;
  uint32_t n_clip;
  /* bounded_by: the object is tested only by rays that meet these */
  object **bound;
  uint32_t n_bound;
  /* CSG: the children's world boxes (prepare fills them; unbounded
   * children have the flag below) */
  bbox *kid_box;
  uint8_t *kid_unbounded;
  /* the light_group the object is in, if any */
  const light_group *group;
  /* interior_texture: seen where a ray meets the surface from inside */
  texture *interior_tex;
  /* a child without a texture of its own under a cutaway_textures CSG:
   * that CSG (object_textures looks for the textured children around the
   * hit there) */
  const object *cutaway;
  /* a light source is an object (it can be in a union); object_light */
  light *light;
} object_more;

struct object {
  const struct shape_ops *ops;
  void *shape;  /* the shape's own data, in object space */
  xform *trans; /* object space to world; NULL for identity */
  texture *tex; /* NULL: the default texture */
  interior *interior;
  object **kids; /* CSG children */
  uint32_t n_kids;
  uint32_t flags;
  /* order in the prepared scene: of two hits at the same distance the
   * object that came later in the scene wins (the tie rule) */
  uint32_t id;
  object_more *more; /* NULL for most objects */
  srcloc loc;
};

/* The object's rarely used part, made on first use. */
static inline object_more *object_more_of(arena *a, object *o) {
  if (!o->more) o->more = ARENA_NEW(a, object_more);
  return o->more;
}

/* The light the object is, or NULL (most objects). */
static inline light *object_light(const object *o) {
  return o->more ? o->more->light : NULL;
}

static inline uint32_t object_n_clip(const object *o) {
  return o->more ? o->more->n_clip : 0;
}
static inline uint32_t object_n_bound(const object *o) {
  return o->more ? o->more->n_bound : 0;
}

/* ---- Camera ----------------------------------------------------------- */

typedef enum camera_kind {
  CAMERA_PERSPECTIVE,
  CAMERA_ORTHOGRAPHIC,
  CAMERA_FISHEYE,
  CAMERA_ULTRA_WIDE_ANGLE,
  CAMERA_OMNIMAX,
  CAMERA_PANORAMIC,
  CAMERA_CYLINDER_1, /* cylinder 1 to 4, in order */
  CAMERA_CYLINDER_2,
  CAMERA_CYLINDER_3,
  CAMERA_CYLINDER_4,
  CAMERA_SPHERICAL
} camera_kind;

typedef struct camera {
  camera_kind kind;
  vec3 location, direction, up, right;
  vec3 sky;     /* kept for a later look_at on a copy of this camera */
  vec3 look_at; /* the last look_at (POV-Ray keeps it for orthographic) */
  double angle; /* degrees; used by the non-perspective kinds */
  double h_angle, v_angle; /* spherical */
  /* focal blur: on when aperture > 0 and blur_samples > 0 */
  double aperture, focal_distance, confidence, variance;
  int blur_samples, blur_samples_min;
} camera;

/* ---- Atmosphere ----------------------------------------------------- */

typedef enum fog_kind { FOG_CONSTANT = 1, FOG_GROUND = 2 } fog_kind;

typedef struct fog {
  fog_kind kind;
  double distance;
  rgbft colour;
  double offset, alt; /* ground fog: its height and falloff */
  vec3 up;            /* ground fog: the direction of height */
  /* turbulence: the amount per axis, its octave sum, and turb_depth */
  bool turbulent;
  vec3 turbulence;
  int octaves;
  double omega, lambda, turb_depth;
  struct fog *next;
} fog;

/* sky_sphere: pigments seen in every direction a ray leaves the scene */
typedef struct sky_sphere {
  const pigment **layers; /* top first */
  uint32_t n_layers;
  rgb emission;
  xform *trans; /* NULL for identity */
} sky_sphere;

/* ---- The scene -------------------------------------------------------- */

typedef struct scene {
  arena mem;
  object **objects;
  size_t n_objects, cap_objects;
  /* object statements the parser was given from a template (--stats) */
  size_t n_templated;
  light **lights;
  size_t n_lights, cap_lights;
  camera cam;
  rgbft background;
  /* global_settings */
  double assumed_gamma; /* 0 when not given */
  int max_trace_level;
  double adc_bailout;
  rgb ambient_light;
  rgb irid_wavelength; /* iridescence's wavelengths of red, green, blue,
                          in microns */
  int noise_generator; /* 1..3; 0: POV-Ray's default (2) */
  int number_of_waves; /* waves and ripples; 0: POV-Ray's default (10) */
  fog *fogs;           /* in the order given */
  sky_sphere *sky;     /* NULL: none */
  /* #version in effect at the end of the parse, and whether gamma
   * handling is on (POVRAY-PARITY.md, gamma table) */
  double version;
  bool version_set;
  bool gamma_on;
} scene;

/* POV-Ray's defaults (POVRAY-PARITY.md). */
#define SCENE_MAX_TRACE_LEVEL       5
#define SCENE_MAX_TRACE_LEVEL_LIMIT 256
#define SCENE_ADC_BAILOUT           (1.0 / 255.0)

void scene_init(scene *s);
void scene_free(scene *s);
/* Adds a finished top-level object: pushes textures down CSG trees,
 * gives `leaf_default` to the shapes left without one (NULL: leaves
 * them), and collects the light sources in it, in one walk. */
void scene_add_object(scene *s, object *o, texture *leaf_default);
void camera_default(camera *c);

extern const finish finish_default;
extern const pigment pigment_default;
extern const interior interior_default;

#endif
