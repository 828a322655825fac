#include "render/plan.h"

#include <string.h>

#include "shapes/shape.h"
#include "texture/pigment.h"
#include "texture/surface.h"

/* What a walk over the scene found. */
typedef struct census {
  uint32_t objects, casters; /* primitives; those casting shadows */
  uint32_t lights, shadow_lights, area, attenuating;
  uint32_t reflecting, transmitting, caustics, irid; /* primitives */
  uint32_t bumped; /* primitives with a normal pattern */
} census;

static bool finish_reflects(const finish *f) {
  return rgb_max(f->refl_max) > 0 || rgb_max(f->refl_min) > 0 ||
         rgb_min(f->refl_max) < 0 || rgb_min(f->refl_min) < 0;
}

static void count_light(census *c, const light *l) {
  c->lights++;
  if (!l->shadowless || l->projected_through) c->shadow_lights++;
  if (l->area) c->area++;
  if (l->media_attenuation && l->media_interaction) c->attenuating++;
}

/* What one object's textures call for, over every layer of every
 * texture they may show (maps and materials included). */
typedef struct surface_needs {
  bool refl, trans, irid, normal;
} surface_needs;

static void layer_needs(void *data, const texture *t) {
  surface_needs *n = data;
  if (t->finish && finish_reflects(t->finish)) n->refl = true;
  if (t->finish && t->finish->irid > 0) n->irid = true;
  if (t->pigment && pigment_may_transmit(t->pigment)) n->trans = true;
  if (t->normal) n->normal = true;
}

static void own_texture_needs(void *data, const texture *t) {
  texture_each_layer(t, layer_needs, data);
}

static void count_surface(census *c, const object *o) {
  c->objects++;
  if (!(o->flags & OBJ_NO_SHADOW)) c->casters++;
  surface_needs n = {false, false, false, false};
  texture_each_layer(o->tex, layer_needs, &n);
  if (o->more) texture_each_layer(o->more->interior_tex, layer_needs, &n);
  /* the textures of the shape's parts: a mesh's triangles */
  const shape_extras *x = shape_extras_of(o->ops->kind);
  if (x && x->each_texture) x->each_texture(o, own_texture_needs, &n);
  c->reflecting += n.refl;
  c->transmitting += n.trans;
  c->irid += n.irid;
  c->bumped += n.normal;
  if (o->interior && o->interior->caustics != 0) c->caustics++;
}

static void walk(census *c, const object *o) {
  if (object_light(o)) count_light(c, object_light(o));
  for (uint32_t i = 0; i < o->n_kids; i++) walk(c, o->kids[i]);
  if (o->ops && !o->n_kids) count_surface(c, o);
}

static void decide(effect_plan *p, effect e, bool on, const char *why) {
  p->on[e] = on;
  snprintf(p->why[e], sizeof p->why[e], "%s", why);
}

void plan_scene(effect_plan *p, const scene *s, bool antialias) {
  memset(p, 0, sizeof *p);
  census c;
  memset(&c, 0, sizeof c);
  for (size_t i = 0; i < s->n_objects; i++) walk(&c, s->objects[i]);
  char why[96];
  snprintf(why, sizeof why, "%u of %u lights cast shadows, %u of %u objects",
           c.shadow_lights, c.lights, c.casters, c.objects);
  decide(p, EFFECT_SHADOWS, c.shadow_lights > 0 && c.casters > 0, why);
  snprintf(why, sizeof why, "%u area lights", c.area);
  decide(p, EFFECT_AREA_LIGHTS, c.area > 0, why);
  snprintf(why, sizeof why, "%u objects reflect", c.reflecting);
  decide(p, EFFECT_REFLECTION, c.reflecting > 0, why);
  snprintf(why, sizeof why, "%u objects let light through", c.transmitting);
  decide(p, EFFECT_TRANSMISSION, c.transmitting > 0, why);
  snprintf(why, sizeof why, "%u objects", c.caustics);
  decide(p, EFFECT_CAUSTICS, c.caustics > 0, why);
  snprintf(why, sizeof why, "%u objects", c.bumped);
  decide(p, EFFECT_NORMALS, c.bumped > 0, why);
  snprintf(why, sizeof why, "%u objects", c.irid);
  decide(p, EFFECT_IRIDESCENCE, c.irid > 0, why);
  uint32_t fogs = 0;
  for (const fog *f = s->fogs; f; f = f->next) fogs += f->distance != 0;
  snprintf(why, sizeof why, "%u fogs", fogs);
  decide(p, EFFECT_FOG, fogs > 0, why);
  snprintf(why, sizeof why, "%u lights with media_attenuation", c.attenuating);
  decide(p, EFFECT_FOG_ON_LIGHT, fogs > 0 && c.attenuating > 0, why);
  decide(p, EFFECT_SKY, s->sky != NULL, s->sky ? "a sky_sphere" : "none");
  bool blur = s->cam.aperture != 0 && s->cam.blur_samples > 0;
  snprintf(why, sizeof why, "aperture %g, blur_samples %d", s->cam.aperture,
           s->cam.blur_samples);
  decide(p, EFFECT_FOCAL_BLUR, blur, why);
  decide(p, EFFECT_ANTIALIAS, antialias,
         antialias ? "asked for" : "not asked for");
}

void plan_print(const effect_plan *p, FILE *out) {
  static const char *const names[EFFECT_COUNT] = {
#define EFFECT_NAME(id, name, why) name,
      EFFECTS(EFFECT_NAME)
#undef EFFECT_NAME
  };
  fprintf(out, "Effect plan (what this scene calls for):\n");
  for (int e = 0; e < EFFECT_COUNT; e++)
    fprintf(out, "  %-28s %-3s  %s\n", names[e], p->on[e] ? "on" : "off",
            p->why[e]);
}
