#include "scene/scene.h"

#include <stdlib.h>
#include <string.h>

/* POV-Ray 3.7's defaults (POVRAY-PARITY.md, "Defaults"). */
const finish finish_default = {
    .ambient = {0.1, 0.1, 0.1},
    .emission = {0, 0, 0},
    .diffuse = 0.6,
    .brilliance = 1,
    .phong = 0,
    .phong_size = 40,
    .specular = 0,
    .roughness = 0.05,
    .metallic = 0,
    .refl_min = {0, 0, 0},
    .refl_max = {0, 0, 0},
    .refl_falloff = 1,
    .refl_exponent = 1,
    .refl_metallic = 0,
    .refl_fresnel = false,
    .conserve_energy = false,
};

const pigment pigment_default = {.kind = PIGMENT_SOLID};

const interior interior_default = {.ior = 1,
                                   .fade_distance = 0,
                                   .fade_power = 0,
                                   .fade_colour = {0, 0, 0},
                                   .dispersion = 1,
                                   .dispersion_samples = 7,
                                   .caustics = 0};

void camera_default(camera *c) {
  c->kind = CAMERA_PERSPECTIVE;
  c->location = v3(0, 0, 0);
  c->direction = v3(0, 0, 1);
  c->up = v3(0, 1, 0);
  c->right = v3(1.33, 0, 0);
  c->sky = v3(0, 1, 0);
  c->look_at = v3(0, 0, 1);
  c->angle = 90;
  c->h_angle = 360;
  c->v_angle = 180;
  c->aperture = 0;
  c->focal_distance = -1; /* the direction's length, when not given */
  c->confidence = 0.9;
  c->variance = 1.0 / 10000.0;
  c->blur_samples = 0;
  c->blur_samples_min = 0;
}

void scene_init(scene *s) {
  memset(s, 0, sizeof *s);
  camera_default(&s->cam);
  s->max_trace_level = SCENE_MAX_TRACE_LEVEL;
  s->adc_bailout = SCENE_ADC_BAILOUT;
  s->ambient_light = rgb_grey(1);
  /* POV-Ray 3.7's default (observed): red 700, green 520, blue 480 nm */
  s->irid_wavelength = rgb_make(0.70, 0.52, 0.48);
}

void scene_free(scene *s) {
  arena_free(&s->mem);
  free(s->objects);
  free(s->lights);
  s->objects = NULL;
  s->lights = NULL;
}

static void add_light(scene *s, light *l) {
  if (s->n_lights == s->cap_lights) {
    s->cap_lights = s->cap_lights ? s->cap_lights * 2 : 8;
    s->lights = xrealloc(s->lights, s->cap_lights * sizeof *s->lights);
  }
  s->lights[s->n_lights++] = l;
}

/* POV-Ray gives a CSG's texture and interior to the children that have
 * none of their own, once the top-level object is complete. */
/* A light's aim, once it is in place. */
static void light_finish(light *l) {
  vec3 d = v3_sub(l->point_at, l->pos);
  double len = v3_len(d);
  l->dir = len > 1e-10 ? v3_scale(d, 1 / len) : d;
}

static void push_down(scene *s, object *o, texture *leaf_default) {
  if (!o->tex && o->ops && !o->n_kids) o->tex = leaf_default;
  light *l = object_light(o);
  if (l) {
    light_finish(l);
    /* a light_group's lights light only that group */
    if (!l->group) add_light(s, l);
  }
  /* the cutaway_textures CSG the children's bare surfaces belong to */
  const object *cut = (o->flags & OBJ_CUTAWAY) ? o
                      : o->more                ? o->more->cutaway
                                               : NULL;
  for (uint32_t i = 0; i < o->n_kids; i++) {
    object *k = o->kids[i];
    /* bare: no texture of its own nor from the CSG nodes above it */
    if (cut && !k->tex && !o->tex) object_more_of(&s->mem, k)->cutaway = cut;
    if (!k->tex) k->tex = o->tex;
    if (!k->interior) k->interior = o->interior;
    if (o->more && o->more->interior_tex && !(k->more && k->more->interior_tex))
      object_more_of(&s->mem, k)->interior_tex = o->more->interior_tex;
    k->flags |= o->flags & (OBJ_NO_SHADOW | OBJ_NO_IMAGE | OBJ_NO_REFLECTION |
                            OBJ_DOUBLE_ILLUMINATE | OBJ_UV_MAPPING);
    push_down(s, k, leaf_default);
  }
}

void scene_add_object(scene *s, object *o, texture *leaf_default) {
  push_down(s, o, leaf_default);
  if (s->n_objects == s->cap_objects) {
    s->cap_objects = s->cap_objects ? s->cap_objects * 2 : 64;
    s->objects = xrealloc(s->objects, s->cap_objects * sizeof *s->objects);
  }
  s->objects[s->n_objects++] = o;
}
