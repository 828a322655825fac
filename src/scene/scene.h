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
#include "util/arena.h"

/* ---- Surface: pigment, finish, texture, interior ---------------------- */

typedef enum pigment_kind { PIGMENT_SOLID } pigment_kind;

typedef struct pigment {
  pigment_kind kind;
  rgbft colour;
} pigment;

typedef struct finish {
  rgb ambient;  /* POV-Ray 3.7: a colour, default 0.1 */
  rgb emission; /* default 0 */
  double diffuse, brilliance;
  double phong, phong_size;
  double specular, roughness; /* roughness is the inverse exponent */
  double metallic;            /* highlight tint by the pigment, 0..1 */
  /* reflection: min at normal incidence, max at grazing, as POV-Ray's
   * reflection { min, max } block; the old form sets both */
  rgb refl_min, refl_max;
  double refl_falloff, refl_exponent, refl_metallic;
  bool refl_fresnel;
  bool conserve_energy;
} finish;

typedef struct texture texture;
struct texture {
  const pigment *pigment;
  const finish *finish;
  /* Pattern space: world point to texture point.  The transforms applied
   * to an object after the texture was attached move the texture too. */
  xform *pattern;
  texture *next; /* next layer, below this one (POV-Ray lists layers top
                    first) */
};

typedef struct interior {
  double ior;
  double fade_distance, fade_power;
  rgb fade_colour;
  /* read but not simulated yet: the scene is told (see eval_object) */
  double dispersion; /* 1: none */
  int dispersion_samples;
  double caustics; /* fake caustics, 0: none */
} interior;

/* ---- Lights ---------------------------------------------------------- */

typedef enum light_kind { LIGHT_POINT } light_kind;

typedef struct light {
  light_kind kind;
  vec3 pos;
  rgb colour;
  bool shadowless;
  double fade_distance, fade_power;
  srcloc loc;
} light;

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
} object_more;

struct object {
  const struct shape_ops *ops;
  void *shape;  /* the shape's own data, in object space */
  xform *trans; /* object space to world; NULL for identity */
  texture *tex; /* NULL: the default texture */
  interior *interior;
  light *light;  /* a light source is an object (it can be in a union) */
  object **kids; /* CSG children */
  uint32_t n_kids;
  uint32_t flags;
  /* order in the prepared scene: of two hits at the same distance the
   * object that came later in the scene wins (the tie rule) */
  uint32_t id;
  object_more *more; /* NULL for most objects */
  srcloc loc;
};

static inline uint32_t object_n_clip(const object *o) {
  return o->more ? o->more->n_clip : 0;
}
static inline uint32_t object_n_bound(const object *o) {
  return o->more ? o->more->n_bound : 0;
}

/* ---- Camera ----------------------------------------------------------- */

typedef enum camera_kind {
  CAMERA_PERSPECTIVE,
  CAMERA_ORTHOGRAPHIC
} camera_kind;

typedef struct camera {
  camera_kind kind;
  vec3 location, direction, up, right;
  vec3 sky; /* kept for a later look_at on a copy of this camera */
} camera;

/* ---- The scene -------------------------------------------------------- */

typedef struct scene {
  arena mem;
  object **objects;
  size_t n_objects, cap_objects;
  light **lights;
  size_t n_lights, cap_lights;
  camera cam;
  rgbft background;
  /* global_settings */
  double assumed_gamma; /* 0 when not given */
  int max_trace_level;
  double adc_bailout;
  rgb ambient_light;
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
/* Adds a finished top-level object: pushes textures down CSG trees and
 * collects the light sources in it. */
void scene_add_object(scene *s, object *o);
void camera_default(camera *c);

extern const finish finish_default;
extern const pigment pigment_default;
extern const interior interior_default;

#endif
