#include "render/trace.h"

#include <math.h>

#include <stdlib.h>
#include <string.h>

#include "render/camera.h"
#include "render/atmosphere.h"
#include "render/lighting.h"
#include "render/plan.h"
#include "render/shading.h"
#include "render/spectral.h"
#include "render/stats.h"
#include "texture/pigment.h"
#include "texture/surface.h"
#include "util/arena.h"

/* Tolerances, all POV-Ray 3.7's values (POVRAY-PARITY.md, tracing):
 * MIN_ISECT_DEPTH  a hit closer than this to the ray origin is the surface
 *                  the ray starts on (secondary rays are not offset);
 * SHADOW_TOLERANCE a shadow ray ignores hits this close to either end, so
 *                  that a surface does not shadow itself;
 * MAX_DISTANCE     hits farther than this are dropped;
 * NO_LIGHT         a light this close to grazing (N.L) lights nothing. */
#define MIN_ISECT_DEPTH  1e-4
#define SHADOW_TOLERANCE 1e-3
#define MAX_DISTANCE     1e7
#define NO_LIGHT         1e-10
/* A transparent object in a shadow ray's way is passed by moving on from
 * its hit by this much, so that the same hit is not found again. */
#define SHADOW_STEP 1e-6
/* Relative indices of refraction this close to 1 bend nothing. */
#define IOR_SAME 1e-10

static const texture default_texture = {.pigment = &pigment_default,
                                        .finish = &finish_default};

static const void *interior_key(const object *o);
static const interior *interior_of(const object *o);
static bool stack_push(inside_stack *st, const object *o);

/* The interiors containing p: the objects with an interior of their own
 * (the others change nothing a ray could see), as POV-Ray sets up each
 * camera ray's container state. */
static void interiors_at(const world *w, vec3 p, inside_stack *st) {
  st->n = 0;
  st->wavelength = 0;
  for (uint32_t i = 0; i < w->n_with_interior; i++) {
    const object *o = w->with_interior[i];
    if (object_inside(o, p)) stack_push(st, o);
  }
}

void tracer_init(tracer *t, const world *w, bool antialias) {
  t->w = w;
  t->s = w->scene;
  t->legacy_opacity = !(t->s->version_set && t->s->version >= 3.7);
  plan_scene(&t->plan, t->s, antialias);
  interiors_at(w, t->s->cam.location, &t->camera_inside);
}

static const texture *texture_of(const object *o) {
  return o->tex ? o->tex : &default_texture;
}

/* A pigment with no surface around it (the sky_sphere's). */
static rgbft pigment_at(const tracer *t, const pigment *p, vec3 where) {
  if (p->kind == PIGMENT_SOLID) return p->colour;
  pattern_ctx c = {.noise_generator = t->s->noise_generator,
                   .n_waves = t->s->number_of_waves};
  return pigment_eval(p, where, &c, NULL);
}

/* What the patterns of a texture may ask about the hit: the normal, the
 * ray and, only if they use uv_mapping, the surface's uv. */
typedef struct uv_query {
  const object *o;
  vec3 p;
  const hit *h;
} uv_query;

static bool hit_uv(const void *data, double *u, double *v) {
  const uv_query *q = data;
  return object_uv(q->o, q->p, q->h, u, v);
}

static pattern_ctx hit_ctx(const tracer *t, const uv_query *q, vec3 n,
                           vec3 dir) {
  return (pattern_ctx){.normal = n,
                       .dir = dir,
                       .world = q->p,
                       .uv = hit_uv,
                       .uv_data = q,
                       .noise_generator = t->s->noise_generator,
                       .n_waves = t->s->number_of_waves};
}

/* Where textures are evaluated at a hit: the world point, or (u, v, 0)
 * on an object with uv_mapping (POV-Ray's UV_FLAG). */
static vec3 texture_point(const object *o, vec3 p, const pattern_ctx *c) {
  return (o->flags & OBJ_UV_MAPPING) ? pattern_ctx_uv(c) : p;
}

/* The side of the surface a ray sees: an object's interior_texture is
 * what it shows to rays from inside (its normal pointing away from
 * them). */
static const texture *texture_seen(const object *o, vec3 n, vec3 dir) {
  if (o->more && o->more->interior_tex && v3_dot(n, dir) > 0)
    return o->more->interior_tex;
  return o->tex ? o->tex : &default_texture;
}

/* What a surface lets through, per channel: C*f + t for each layer
 * (POVRAY-PARITY.md, layers), patterned textures blended. */
static rgb surface_filter(const tracer *t, const object *o, const texture *tex,
                          vec3 p, const hit *h, vec3 dir) {
  if (tex->kind == TEXTURE_PLAIN && !tex->next &&
      tex->pigment->kind == PIGMENT_SOLID) {
    rgbft c = tex->pigment->colour; /* the common case, kept quick */
    return rgb_make(c.r * c.f + c.t, c.g * c.f + c.t, c.b * c.f + c.t);
  }
  uv_query q = {o, p, h};
  pattern_ctx c = hit_ctx(t, &q, v3(0, 0, 0), dir);
  return texture_filter(tex, texture_point(o, p, &c), &c);
}

/* The normal fake caustics see at a hit: the top layer's, bent by its
 * normal pattern. */
static vec3 caustic_normal(const tracer *t, const object *o, vec3 q,
                           const hit *h, vec3 dir) {
  vec3 n = v3_norm(object_normal(o, q, h));
  const texture *tex = texture_of(o);
  if (!t->plan.on[EFFECT_NORMALS] || tex->kind != TEXTURE_PLAIN || !tex->normal)
    return n;
  if (v3_dot(n, dir) > 0) n = v3_neg(n); /* facing the ray */
  uv_query uq = {o, q, h};
  pattern_ctx c = hit_ctx(t, &uq, n, dir);
  return surface_normal(tex, NULL, texture_point(o, q, &c), n, &c);
}

/* What the surface at a hit lets through: its texture's filter, or the
 * weighted filters of the textures a shape blends there (weights below
 * adc_bailout skipped, as in shade). */
static rgb hit_filter(const tracer *t, const object *o, vec3 p, const hit *h,
                      vec3 dir) {
  const texture *tex[SHAPE_MAX_TEXTURES];
  double w[SHAPE_MAX_TEXTURES];
  int n = object_textures(o, p, h, tex, w);
  if (n == 0) {
    const texture *seen = texture_of(o);
    if (o->more && o->more->interior_tex)
      seen = texture_seen(o, object_normal(o, p, h), dir);
    return surface_filter(t, o, seen, p, h, dir);
  }
  rgb f = rgb_grey(0);
  for (int i = 0; i < n; i++)
    if (w[i] >= t->s->adc_bailout)
      f = rgb_add(f, rgb_scale(surface_filter(t, o, tex[i], p, h, dir), w[i]));
  return f;
}

static int stack_find(const inside_stack *st, const void *key) {
  for (int i = st->n - 1; i >= 0; i--)
    if (st->key[i] == key) return i;
  return -1;
}

static void stack_remove(inside_stack *st, int at) {
  for (int i = at; i + 1 < st->n; i++) {
    st->key[i] = st->key[i + 1];
    st->in[i] = st->in[i + 1];
    st->hollow[i] = st->hollow[i + 1];
  }
  st->n--;
}

static bool stack_push(inside_stack *st, const object *o) {
  if (st->n >= TRACE_MAX_INSIDE) return false;
  st->key[st->n] = interior_key(o);
  st->in[st->n] = interior_of(o);
  st->hollow[st->n] = (o->flags & OBJ_HOLLOW) != 0;
  st->n++;
  return true;
}

/* A ray inside a solid (not hollow) object sees no fog (POV-Ray's
 * "hollow ray"). */
static bool stack_hollow(const inside_stack *st) {
  for (int i = 0; i < st->n; i++)
    if (!st->hollow[i]) return false;
  return true;
}

/* The identity and the interior of an object for the inside stack. */
static int stack_find(const inside_stack *st, const void *key);
static const void *interior_key(const object *o) {
  return o->interior ? (const void *)o->interior : (const void *)o;
}
static const interior *interior_of(const object *o) {
  return o->interior ? o->interior : &interior_default;
}

static rgb interior_fade(const interior *in, rgb c, double d);

/* A light is no light below this (POV-Ray's EPSILON on each channel). */
static bool is_dark(rgb c) {
  return fabs(c.r) < NO_LIGHT && fabs(c.g) < NO_LIGHT && fabs(c.b) < NO_LIGHT;
}

/* What a shadow ray from p toward a light (dir unit, the light dist away)
 * lets through of the light's colour lc.  Objects in between block it;
 * transparent ones filter it at each surface, without bending it, and a
 * fading interior dims it by the length of the path through it.  The
 * shadow ray starts in the interiors st of the ray that reached p.  With
 * projected_through, only light that passes that object comes, and only
 * what lies between p and it casts shadows. */
static rgb shadow_filter(const tracer *t, const light *l, vec3 p, vec3 dir,
                         double dist, rgb lc, const inside_stack *st) {
  ray r = {p, dir};
  double tmax = dist - SHADOW_TOLERANCE;
  if (l->projected_through) {
    hit h;
    if (!object_intersect(l->projected_through, &r, MIN_ISECT_DEPTH,
                          MAX_DISTANCE, &h) ||
        h.t > dist)
      return rgb_grey(0);
    if (l->shadowless) return lc;
    tmax = h.t;
  }
  inside_stack in = *st;
  double entered[TRACE_MAX_INSIDE] = {0};
  double tmin = SHADOW_TOLERANCE;
  /* media_attenuation: fog dims the light on its way, in hollow space */
  bool fogged = l->media_attenuation && l->media_interaction && t->s->fogs;
  double seg = 0; /* where the current stretch of the path began */
  while (tmin < tmax) {
    hit h;
    stats_ray(RAY_SHADOW);
    /* only objects that cast shadows are looked for */
    if (!world_intersect(t->w, &r, tmin, tmax, OBJ_NO_SHADOW, &h)) break;
    tmin = h.t + SHADOW_STEP;
    if (fogged && !(h.obj->flags & OBJ_NO_SHADOW)) {
      if (stack_hollow(&in)) {
        ray part = {v3_madd(p, dir, seg), dir};
        lc = fog_apply(t->s, &part, h.t - seg, lc, true);
      }
      seg = h.t;
    }
    const object *o = h.obj;
    if (o->flags & OBJ_NO_SHADOW) continue;
    vec3 q = v3_madd(p, dir, h.t);
    lc = rgb_mul(lc, hit_filter(t, o, q, &h, dir));
    if (o->interior && o->interior->caustics != 0) {
      /* fake caustics: light passing a transparent surface head on is
         brightened, 1 + |N.L|^(45 caustics) (POV-Ray's formula), N the
         normal as the surface's normal pattern bends it (wavy water
         throws its pattern on the floor) */
      vec3 n = caustic_normal(t, o, q, &h, dir);
      double k = 1 + pow(fabs(v3_dot(n, dir)), 45 * o->interior->caustics);
      lc = rgb_scale(lc, k);
    }
    if (is_dark(lc)) return rgb_grey(0);
    int at = stack_find(&in, interior_key(o));
    if (at >= 0) {
      lc = interior_fade(in.in[at], lc, h.t - entered[at]);
      for (int i = at; i + 1 < in.n; i++) entered[i] = entered[i + 1];
      stack_remove(&in, at);
    } else if (stack_push(&in, o)) {
      entered[in.n - 1] = h.t;
    }
  }
  if (fogged && dist > seg && stack_hollow(&in)) {
    ray part = {v3_madd(p, dir, seg), dir};
    lc = fog_apply(t->s, &part, dist - seg, lc, true);
  }
  return lc;
}

/* POV-Ray's colour distance for area lights: |dR| + |dG| + |dB|. */
static double colour_distance(rgb a, rgb b) {
  return fabs(a.r - b.r) + fabs(a.g - b.g) + fabs(a.b - b.b);
}

/* Corners of a region of an area light differing by more than this get
 * the region split (POV-Ray's value). */
#define AREA_SPLIT 0.1

/* An area light seen from one point: the light let through at each point
 * of its grid, each computed once. */
typedef struct area_shadow {
  const tracer *t;
  const light *l;
  vec3 p, axis1, axis2;
  rgb lc;
  const inside_stack *st;
  rgb *grid;
  uint8_t *known;
} area_shadow;

/* A deterministic stand-in for POV-Ray's random jitter of the points of
 * an area light: a hash of the point and the grid position, in
 * [-0.5, 0.5). */
static double area_jitter(vec3 p, int u, int v, int which) {
  uint64_t h = 1469598103934665603ULL;
  double c[3] = {p.x, p.y, p.z};
  for (int i = 0; i < 3; i++) {
    uint64_t bits;
    memcpy(&bits, &c[i], sizeof bits);
    h = (h ^ bits) * 1099511628211ULL;
  }
  h = (h ^ (uint64_t)(u * 7919 + v * 104729 + which)) * 1099511628211ULL;
  h ^= h >> 29;
  return (double)(h >> 11) / 9007199254740992.0 - 0.5;
}

static rgb area_point(area_shadow *a, int u, int v) {
  size_t at = (size_t)u * (size_t)a->l->size2 + (size_t)v;
  if (a->known[at]) return a->grid[at];
  double ju = u, jv = v;
  if (a->l->jitter) {
    ju += area_jitter(a->p, u, v, 0);
    jv += area_jitter(a->p, u, v, 1);
  }
  vec3 off = light_area_offset(a->l, ju, jv, a->axis1, a->axis2);
  vec3 dir;
  double depth;
  light_ray(a->l, a->p, off, &dir, &depth);
  rgb c = shadow_filter(a->t, a->l, a->p, dir, depth, a->lc, a->st);
  a->grid[at] = c;
  a->known[at] = 1;
  return c;
}

/* The light of the region [u1, u2] x [v1, v2] of the grid: the average
 * of its corners, or of its four quarters when the corners differ or the
 * adaptive level asks for more (POV-Ray's recursion, weights and all). */
static rgb area_region(area_shadow *a, int u1, int v1, int u2, int v2,
                       int level) {
  rgb c[4] = {area_point(a, u1, v1), area_point(a, u2, v1),
              area_point(a, u1, v2), area_point(a, u2, v2)};
  if ((u2 - u1 > 1 || v2 - v1 > 1) &&
      (level < a->l->adaptive || colour_distance(c[0], c[1]) > AREA_SPLIT ||
       colour_distance(c[1], c[3]) > AREA_SPLIT ||
       colour_distance(c[3], c[2]) > AREA_SPLIT ||
       colour_distance(c[2], c[0]) > AREA_SPLIT)) {
    int ul = (int)floor((u1 + u2) / 2.0), uh = (int)ceil((u1 + u2) / 2.0);
    int vl = (int)floor((v1 + v2) / 2.0), vh = (int)ceil((v1 + v2) / 2.0);
    c[0] = area_region(a, u1, v1, ul, vl, level + 1);
    c[1] = area_region(a, uh, v1, u2, vl, level + 1);
    c[2] = area_region(a, u1, vh, ul, v2, level + 1);
    c[3] = area_region(a, uh, vh, u2, v2, level + 1);
  }
  return rgb_scale(rgb_add(rgb_add(c[0], c[1]), rgb_add(c[2], c[3])), 0.25);
}

/* Area light grids up to this many points live on the stack. */
#define AREA_STACK_POINTS 1089 /* 33 x 33 */

/* The light of an area light reaching p (lc: its colour there, already
 * dimmed by its cone and fading; dir: toward its centre). */
static rgb area_shadow_filter(const tracer *t, const light *l, vec3 p, vec3 dir,
                              rgb lc, const inside_stack *st) {
  size_t n = (size_t)l->size1 * (size_t)l->size2;
  rgb grid_here[AREA_STACK_POINTS];
  uint8_t known_here[AREA_STACK_POINTS];
  bool big = n > AREA_STACK_POINTS;
  rgb *grid = big ? xmalloc(n * sizeof *grid) : grid_here;
  uint8_t *known = big ? xmalloc(n) : known_here;
  memset(known, 0, n);
  area_shadow a = {t, l, p, l->axis1, l->axis2, lc, st, grid, known};
  if (l->orient) light_oriented_axes(l, dir, &a.axis1, &a.axis2);
  rgb c = area_region(&a, 0, 0, l->size1 - 1, l->size2 - 1, 0);
  if (big) {
    free(grid);
    free(known);
  }
  return c;
}

typedef struct surface {
  vec3 p, n; /* point, normal facing the incoming ray */
  vec3 raw;  /* the true normal (facing the ray), before normal patterns */
  vec3 in;   /* incoming direction (unit) */
  bool double_illuminate;
} surface;

/* A deterministic stand-in for POV-Ray's random crand graininess. */
static double crand_at(vec3 p) {
  return area_jitter(p, 31, 17, 5) + 0.5;
}

/* Diffuse, highlights and iridescence of one layer from light lc
 * arriving along ldir. */
static rgb light_contribution(const tracer *t, const surface *sf,
                              const finish *f, rgb colour, double opacity,
                              const light *l, vec3 ldir, rgb lc, bool back) {
  rgb sum = rgb_grey(0);
  double n_dot_l = v3_dot(sf->n, ldir);
  double diffuse = back ? f->diffuse_back : f->diffuse;
  if (diffuse > 0) {
    double k = shading_diffuse(diffuse, f->brilliance, n_dot_l) * opacity;
    if (f->crand > 0) k -= crand_at(sf->p) * f->crand;
    sum = rgb_add(sum, rgb_scale(rgb_mul(lc, colour), k));
  }
  /* shadowless lights and the far side make no highlights */
  if (!l->shadowless && !back) {
    double k = 0;
    if (f->phong > 0)
      k += shading_phong(f->phong, f->phong_size, sf->in, sf->n, ldir);
    if (f->specular > 0)
      k += shading_specular(f->specular, f->roughness, sf->in, sf->n, ldir);
    if (k > 0)
      sum = rgb_add(
          sum,
          rgb_scale(shading_metallic(lc, colour, f->metallic, n_dot_l), k));
  }
  if (f->irid > 0) {
    double d = shading_irid_thickness(f, sf->p, t->s->noise_generator);
    sum = rgb_mul(
        sum, shading_irid(f, d, t->s->irid_wavelength, sf->n, ldir, sf->in));
  }
  return sum;
}

/* area_illumination: the light of every point of the area light, each
 * with its own direction, cone and fading (shadows as computed for the
 * whole light). */
static rgb full_area_light(const tracer *t, const surface *sf, const finish *f,
                           rgb colour, double opacity, const light *l, vec3 dir,
                           rgb shadowed) {
  vec3 a1 = l->axis1, a2 = l->axis2;
  if (l->orient) light_oriented_axes(l, dir, &a1, &a2);
  rgb each = rgb_scale(shadowed, 1.0 / (l->size1 * l->size2));
  rgb sum = rgb_grey(0);
  for (int v = 0; v < l->size2; v++) {
    for (int u = 0; u < l->size1; u++) {
      double ju = u, jv = v;
      if (l->jitter) {
        ju += area_jitter(sf->p, u, v, 0);
        jv += area_jitter(sf->p, u, v, 1);
      }
      vec3 ldir;
      double depth;
      light_ray(l, sf->p, light_area_offset(l, ju, jv, a1, a2), &ldir, &depth);
      rgb lc = rgb_scale(each, light_attenuation(l, sf->p, ldir, depth));
      bool back = false;
      if (!sf->double_illuminate && v3_dot(sf->n, ldir) < NO_LIGHT) {
        if (f->diffuse_back == 0) continue;
        back = true;
      }
      sum = rgb_add(sum, light_contribution(t, sf, f, colour, opacity, l, ldir,
                                            lc, back));
    }
  }
  return sum;
}

/* One light's share of a layer's diffuse and highlights. */
static rgb one_light(const tracer *t, const surface *sf, const finish *f,
                     rgb colour, double opacity, const light *l,
                     const inside_stack *st) {
  vec3 ldir;
  double depth;
  light_ray(l, sf->p, v3(0, 0, 0), &ldir, &depth);
  rgb lc = l->colour;
  /* area_illumination dims each point of the light by itself, later */
  if (!(l->area && l->area_illumination))
    lc = rgb_scale(lc, light_attenuation(l, sf->p, ldir, depth));
  if (is_dark(lc)) return rgb_grey(0); /* outside a spotlight's cone */
  bool back = false;
  if (!sf->double_illuminate && !l->area_illumination &&
      v3_dot(sf->n, ldir) < NO_LIGHT) {
    if (f->diffuse_back == 0) return rgb_grey(0);
    back = true;
  }
  if ((!l->shadowless && t->plan.on[EFFECT_SHADOWS]) || l->projected_through) {
    lc = l->area ? area_shadow_filter(t, l, sf->p, ldir, lc, st)
                 : shadow_filter(t, l, sf->p, ldir, depth, lc, st);
    if (is_dark(lc)) return rgb_grey(0);
  }
  if (l->area && l->area_illumination)
    return full_area_light(t, sf, f, colour, opacity, l, ldir, lc);
  return light_contribution(t, sf, f, colour, opacity, l, ldir, lc, back);
}

/* Diffuse and highlights of one layer from all the lights that light the
 * object: the scene's, unless it is in a light_group without
 * global_lights, and its group's. */
static rgb direct_light(const tracer *t, const surface *sf, const object *o,
                        const finish *f, rgb colour, double opacity,
                        const inside_stack *st) {
  rgb sum = rgb_grey(0);
  const light_group *g = o->more ? o->more->group : NULL;
  if (!g || g->global_lights)
    for (uint32_t i = 0; i < t->w->n_lights; i++)
      sum = rgb_add(sum,
                    one_light(t, sf, f, colour, opacity, t->w->lights[i], st));
  if (g)
    for (uint32_t i = 0; i < g->n_lights; i++)
      sum =
          rgb_add(sum, one_light(t, sf, f, colour, opacity, g->lights[i], st));
  return sum;
}

static rgb trace(const tracer *t, const ray *r, int level, double weight,
                 const inside_stack *st, ray_kind kind);

static double medium_ior(const inside_stack *st) {
  return st->n ? st->in[st->n - 1]->ior : 1.0;
}

static double medium_dispersion(const inside_stack *st) {
  return st->n ? st->in[st->n - 1]->dispersion : 1.0;
}

/* What crossing the surface of o means for a ray in the interiors st:
 * leaving one it is in, or entering a new one; the index of refraction on
 * each side; and the interiors beyond. */
typedef struct crossing {
  bool leaving;
  const interior *in; /* the interior left or entered */
  double n_from, n_to;
  double d_from, d_to; /* the dispersion on each side */
  int bands;           /* dispersion_samples, if it disperses */
  inside_stack beyond;
} crossing;

static void cross(const inside_stack *st, const object *o, crossing *c) {
  c->in = interior_of(o);
  c->beyond = *st;
  int at = stack_find(st, interior_key(o));
  c->leaving = at >= 0;
  if (c->leaving) {
    stack_remove(&c->beyond, at);
    /* leaving an interior that is not the innermost bends nothing, as in
     * POV-Ray: the ray is still inside the ones it entered later */
    c->n_from = c->n_to = 1;
    c->d_from = c->d_to = 1;
    c->bands = c->in->dispersion_samples;
    if (at == st->n - 1) {
      c->n_from = c->in->ior;
      c->n_to = medium_ior(&c->beyond);
      c->d_from = c->in->dispersion;
      c->d_to = medium_dispersion(&c->beyond);
      /* into another interior: the finer of the two spectra */
      if (c->beyond.n) {
        const interior *next = c->beyond.in[c->beyond.n - 1];
        if (next->dispersion_samples > c->bands)
          c->bands = next->dispersion_samples;
      }
    }
  } else {
    c->n_from = medium_ior(st);
    c->n_to = c->in->ior;
    c->d_from = medium_dispersion(st);
    c->d_to = c->in->dispersion;
    c->bands = c->in->dispersion_samples;
    stack_push(&c->beyond, o);
  }
}

/* The ray carried on through the surface: bent by the change of index of
 * refraction (Heckbert's form), or reflected when the angle is past the
 * critical one.  *tir tells the caller which: POV-Ray adds the totally
 * reflected light without the surface's filter colour, and then no other
 * reflection of that surface. */
static rgb refract(const tracer *t, const surface *sf, double eta,
                   const inside_stack *beyond, int level, double weight,
                   const inside_stack *st, bool *tir);

/* Dispersion (render/spectral.h): one refracted ray for each band, each
 * bent by its own index and weighted by its hue.  A band totally
 * reflected brings back the reflection, weighted the same; POV-Ray then
 * treats the surface as not totally reflecting. */
static rgb disperse(const tracer *t, const surface *sf, const crossing *cr,
                    double eta, double dispersion, int level, double weight,
                    const inside_stack *st) {
  rgb sum = rgb_grey(0);
  inside_stack beyond = cr->beyond;
  for (int i = 0; i < cr->bands; i++) {
    spectral_band b = spectral_band_of(i, cr->bands);
    beyond.wavelength = b.wavelength;
    bool tir;
    rgb c = refract(t, sf, spectral_ior(eta, dispersion, b.wavelength), &beyond,
                    level, weight, st, &tir);
    sum = rgb_add(sum, rgb_mul(c, spectral_hue(b)));
  }
  return rgb_scale(sum, 1.0 / cr->bands);
}

static rgb transmit(const tracer *t, const surface *sf, const crossing *cr,
                    int level, double weight, const inside_stack *st,
                    bool *tir) {
  double eta = cr->n_from / cr->n_to;
  double dispersion = cr->d_from / cr->d_to;
  bool disperses = fabs(dispersion - 1) >= IOR_SAME;
  ray out = {sf->p, sf->in};
  *tir = false;
  if (fabs(eta - 1) < IOR_SAME && !disperses)
    return trace(t, &out, level, weight, &cr->beyond, RAY_TRANSMITTED);
  if (disperses && st->wavelength == 0)
    return disperse(t, sf, cr, eta, dispersion, level, weight, st);
  if (disperses) eta = spectral_ior(eta, dispersion, st->wavelength);
  return refract(t, sf, eta, &cr->beyond, level, weight, st, tir);
}

static vec3 reflect_dir(vec3 in, vec3 n, vec3 raw);

/* The ray bent into beyond by the ratio of indices eta, or reflected
 * inside st past the critical angle (off a bent normal as any reflection
 * is, kept on the inside of the true surface). */
static rgb refract(const tracer *t, const surface *sf, double eta,
                   const inside_stack *beyond, int level, double weight,
                   const inside_stack *st, bool *tir) {
  ray out = {sf->p, sf->in};
  *tir = false;
  double c = -v3_dot(sf->in, sf->n);
  double k = 1 + eta * eta * (c * c - 1);
  if (k < 0) { /* total internal reflection: the ray stays inside */
    *tir = true;
    out.d = reflect_dir(sf->in, sf->n, sf->raw);
    return trace(t, &out, level + 1, weight, st, RAY_REFLECTED);
  }
  out.d = v3_norm(
      v3_add(v3_scale(sf->in, eta), v3_scale(sf->n, eta * c - sqrt(k))));
  return trace(t, &out, level + 1, weight, beyond, RAY_REFRACTED);
}

/* One texture layer's reflection, kept until the reflected ray is traced. */
typedef struct layer_reflection {
  rgb rho;         /* reflectivity, already filtered by the layers above */
  double exponent; /* reflection exponent */
  const finish *f;
  vec3 n; /* the layer's normal: layers with a normal pattern reflect
             their own way */
} layer_reflection;

/* Up to this many texture layers reflect separately; deeper layers of a
 * stack that tall add nothing visible. */
#define MAX_REFLECTING_LAYERS 16
/* Normals closer than this (per component) are the same normal (POV-Ray's
 * EPSILON, in its test for reflections lost to total internal
 * reflection). */
#define SAME_NORMAL 1e-10

static rgb interior_fade(const interior *in, rgb c, double d);

/* Where a texture is shaded: the point its patterns see, the patterned
 * textures enclosing it, and what its patterns may ask about the hit. */
typedef struct tex_site {
  vec3 point;
  const tex_frame *up;
  const pattern_ctx *ctx;
} tex_site;

static bool same_normal(vec3 a, vec3 b) {
  return fabs(a.x - b.x) <= SAME_NORMAL && fabs(a.y - b.y) <= SAME_NORMAL &&
         fabs(a.z - b.z) <= SAME_NORMAL;
}

/* The mirror direction off normal n.  A bent normal can send the ray
 * below the true surface (raw); POV-Ray then reflects it once more off
 * the true surface, or off the true surface alone if it went below the
 * bent one too. */
static vec3 reflect_dir(vec3 in, vec3 n, vec3 raw) {
  vec3 d = v3_madd(in, n, -2 * v3_dot(in, n));
  if (n.x == raw.x && n.y == raw.y && n.z == raw.z) return d;
  double k = v3_dot(d, raw);
  if (k < 0) {
    if (v3_dot(d, n) < 0)
      d = v3_madd(in, raw, -2 * v3_dot(in, raw));
    else
      d = v3_madd(d, raw, -2 * k);
  }
  return v3_norm(d);
}

/* The reflections of the layers: one ray for each run of layers sharing
 * a normal (a plain stack shares the surface's), none for the layers
 * reflecting off the top normal when that normal reflected the
 * transmitted ray totally. */
static rgb layer_reflections(const tracer *t, const surface *sf,
                             const layer_reflection *refl, int n_refl, bool tir,
                             vec3 top_n, int level, double weight,
                             const inside_stack *st) {
  rgb result = rgb_grey(0);
  for (int i = 0; i < n_refl;) {
    int j = i + 1;
    double w = rgb_max(refl[i].rho);
    while (j < n_refl && same_normal(refl[j].n, refl[i].n))
      w = fmax(w, rgb_max(refl[j].rho)), j++;
    if (tir && same_normal(refl[i].n, top_n)) {
      i = j;
      continue;
    }
    ray rr = {sf->p, reflect_dir(sf->in, refl[i].n, sf->n)};
    rgb rc = trace(t, &rr, level + 1, weight * w, st, RAY_REFLECTED);
    for (; i < j; i++) {
      rgb seen = rc;
      /* reflection exponent: POV-Ray raises the reflected colour to 1/E */
      if (refl[i].exponent != 1)
        seen = rgb_make(pow(fmax(0, rc.r), 1 / refl[i].exponent),
                        pow(fmax(0, rc.g), 1 / refl[i].exponent),
                        pow(fmax(0, rc.b), 1 / refl[i].exponent));
      /* iridescence tints what the surface reflects too */
      if (refl[i].f->irid > 0) {
        const finish *f = refl[i].f;
        double d = shading_irid_thickness(f, sf->p, t->s->noise_generator);
        seen = rgb_mul(seen, shading_irid(f, d, t->s->irid_wavelength,
                                          refl[i].n, rr.d, sf->in));
      }
      result = rgb_add(result, rgb_mul(seen, refl[i].rho));
    }
  }
  return result;
}

/* The colour of the surface hit with one plain texture, all its layers,
 * each lit with its own normal (POVRAY-PARITY.md, lighting). */
static rgb shade_layers(const tracer *t, const hit *h, const texture *tex,
                        const surface *sf, const crossing *cr, int level,
                        double weight, const inside_stack *st,
                        const tex_site *ts) {
  const scene *s = t->s;
  const object *o = h->obj;
  rgb result = rgb_grey(0);
  rgb filter = rgb_grey(1); /* what the layers so far let through */
  layer_reflection refl[MAX_REFLECTING_LAYERS];
  int n_refl = 0;
  vec3 top_n = sf->n;
  bool bumps = t->plan.on[EFFECT_NORMALS];
  for (const texture *l = tex; l; l = l->next) {
    /* a patterned texture cannot be a layer (POV-Ray reference 3.4.6.6);
       one under plain layers ends the stack */
    if (l->kind != TEXTURE_PLAIN) break;
    bool found = true;
    rgbft c = surface_pigment(l, ts->point, ts->ctx, &found);
    surface ls = *sf;
    if (bumps && l->normal)
      ls.n = surface_normal(l, ts->up, ts->point, sf->n, ts->ctx);
    if (l == tex) top_n = ls.n;
    double cos_i = -v3_dot(sf->in, ls.n);
    rgb col = rgbft_rgb(c);
    const finish *f = l->finish;
    double opacity =
        t->legacy_opacity ? 1 - (c.f * rgb_max(col) + c.t) : 1 - c.f - c.t;
    rgb layer = rgb_mul(
        col, rgb_add(rgb_mul(f->ambient, s->ambient_light), f->emission));
    layer = rgb_scale(layer, opacity);
    layer = rgb_add(layer, direct_light(t, &ls, o, f, col, opacity, st));
    result = rgb_add(result, rgb_mul(layer, filter));
    /* the plan knows whether anything in the scene reflects or lets
       light through at all */
    rgb rho = rgb_grey(0);
    if (t->plan.on[EFFECT_REFLECTION]) {
      rho = shading_reflectivity(f, cos_i, cr->n_to / cr->n_from);
      if (f->refl_metallic > 0)
        rho = shading_metallic(rho, col, f->refl_metallic, cos_i);
    }
    rgb pass = rgb_grey(0);
    if (t->plan.on[EFFECT_TRANSMISSION])
      pass = rgb_make(c.r * c.f + c.t, c.g * c.f + c.t, c.b * c.f + c.t);
    /* conserve_energy: what is reflected is not also transmitted */
    if (f->conserve_energy)
      pass = rgb_mul(pass, rgb_make(1 - rho.r, 1 - rho.g, 1 - rho.b));
    if (rgb_max(rho) > 0 && n_refl < MAX_REFLECTING_LAYERS)
      refl[n_refl++] =
          (layer_reflection){rgb_mul(rho, filter), f->refl_exponent, f, ls.n};
    /* outside an image map used once the layer lets everything through */
    if (found) filter = rgb_mul(filter, pass);
    if (rgb_max_abs(filter) < s->adc_bailout) break;
  }
  bool tir = false;
  double trans_w = rgb_max_abs(filter);
  if (trans_w > s->adc_bailout) {
    /* the ray goes on through the top layer's normal, turned to face the
       ray if the bump turned it away */
    surface ts_top = *sf;
    ts_top.n = v3_dot(sf->in, top_n) > 0 ? v3_neg(top_n) : top_n;
    rgb tc = transmit(t, &ts_top, cr, level, weight * trans_w, st, &tir);
    if (!tir) tc = rgb_mul(tc, filter);
    /* fading: the light that comes on through this surface (refracted or
     * totally reflected) has crossed the interior the ray was in, and is
     * dimmed by the length of that crossing; the surface's own light and
     * its reflection are not, as in POV-Ray */
    if (st->n) tc = interior_fade(st->in[st->n - 1], tc, h->t);
    result = rgb_add(result, tc);
  }
  if (n_refl)
    result = rgb_add(result, layer_reflections(t, sf, refl, n_refl, tir, top_n,
                                               level, weight, st));
  return result;
}

/* The colour of the surface hit with one texture: a plain one's layers,
 * or the textures a patterned one chooses there, each lit in full and
 * blended by weight (POV-Ray's ComputeOneTextureColour). */
static rgb shade_texture(const tracer *t, const hit *h, const texture *tex,
                         const surface *sf, const crossing *cr, int level,
                         double weight, const inside_stack *st,
                         const tex_site *ts) {
  if (tex->kind == TEXTURE_PLAIN)
    return shade_layers(t, h, tex, sf, cr, level, weight, st, ts);
  texture_choice k;
  texture_pick(tex, ts->point, ts->ctx, &k);
  tex_frame f = {tex, ts->up};
  tex_site sub = {k.point, &f, ts->ctx};
  rgb sum = rgb_grey(0);
  for (uint32_t i = 0; i < k.n; i++) {
    double w = texture_choice_weight(&k, i);
    if (w == 0) continue;
    rgb c = shade_texture(t, h, texture_choice_tex(&k, i), sf, cr, level,
                          weight, st, &sub);
    sum = rgb_add(sum, rgb_scale(c, w));
  }
  return sum;
}

/* The colour of the surface hit.  Where a shape blends several textures
 * (a mesh triangle's corner textures), each is shaded in full and the
 * results are weighted, skipping textures that weigh less than
 * adc_bailout, as POV-Ray does. */
static rgb shade(const tracer *t, const ray *r, const hit *h, int level,
                 double weight, const inside_stack *st) {
  const object *o = h->obj;
  surface sf;
  sf.p = v3_madd(r->o, r->d, h->t);
  sf.in = r->d;
  sf.n = object_normal(o, sf.p, h);
  const texture *seen = texture_seen(o, sf.n, sf.in);
  if (v3_dot(sf.n, sf.in) > 0) sf.n = v3_neg(sf.n);
  sf.raw = sf.n;
  sf.double_illuminate = o->flags & OBJ_DOUBLE_ILLUMINATE;
  crossing cr;
  cross(st, o, &cr);
  uv_query q = {o, sf.p, h};
  pattern_ctx pc = hit_ctx(t, &q, sf.n, sf.in);
  tex_site ts = {texture_point(o, sf.p, &pc), NULL, &pc};
  const texture *tex[SHAPE_MAX_TEXTURES];
  double w[SHAPE_MAX_TEXTURES];
  int n = object_textures(o, sf.p, h, tex, w);
  if (n == 0)
    return shade_texture(t, h, seen, &sf, &cr, level, weight, st, &ts);
  rgb sum = rgb_grey(0);
  for (int i = 0; i < n; i++)
    if (w[i] >= t->s->adc_bailout)
      sum = rgb_add(sum, rgb_scale(shade_texture(t, h, tex[i], &sf, &cr, level,
                                                 weight, st, &ts),
                                   w[i]));
  return sum;
}

/* Fading inside an interior over the distance d travelled in it. */
static rgb interior_fade(const interior *in, rgb c, double d) {
  if (in->fade_distance <= 0 || in->fade_power <= 0) return c;
  rgb fc = in->fade_colour;
  double k[3], base[3] = {fc.r, fc.g, fc.b};
  for (int i = 0; i < 3; i++) {
    if (in->fade_power >= 1000)
      k[i] = exp(-(1 - base[i]) * d / in->fade_distance);
    else
      k[i] = base[i] +
             (1 - base[i]) / (1 + pow(d / in->fade_distance, in->fade_power));
  }
  return rgb_make(c.r * k[0], c.g * k[1], c.b * k[2]);
}

/* What a ray that meets nothing sees: the sky_sphere's layers over the
 * background (POV-Ray's two formulas, before and from version 3.7). */
static rgb sky_colour(const tracer *t, const ray *r) {
  const scene *s = t->s;
  const sky_sphere *sk = s->sky;
  rgb bg = rgbft_rgb(s->background);
  if (!sk) return bg;
  vec3 p = sk->trans ? xform_inv_point(sk->trans, r->d) : r->d;
  rgb col = rgb_grey(0);
  if (t->legacy_opacity) {
    rgbft fil = {1, 1, 1, 1, 1};
    double trans = 1;
    for (int i = (int)sk->n_layers - 1; i >= 0; i--) {
      rgbft c = pigment_at(t, sk->layers[i], p);
      col = rgb_add(col, rgb_scale(rgbft_rgb(c), trans * (1 - c.f - c.t)));
      fil = (rgbft){fil.r * c.r, fil.g * c.g, fil.b * c.b, fil.f * c.f,
                    fil.t * c.t};
      trans = fabs(fil.f) + fabs(fil.t);
    }
    col = rgb_mul(col, sk->emission);
    return rgb_add(
        col, rgb_mul(bg, rgb_make(fil.r * fil.f + fil.t, fil.g * fil.f + fil.t,
                                  fil.b * fil.f + fil.t)));
  }
  rgb fil = rgb_grey(1);
  for (int i = (int)sk->n_layers - 1; i >= 0; i--) {
    rgbft c = pigment_at(t, sk->layers[i], p);
    rgb seen = rgb_scale(rgbft_rgb(c), 1 - c.f - c.t);
    col = rgb_add(col, rgb_mul(rgb_mul(seen, fil), sk->emission));
    fil = rgb_mul(fil,
                  rgb_make(c.r * c.f + c.t, c.g * c.f + c.t, c.b * c.f + c.t));
  }
  /* the background is one more layer, opaque (no alpha channel) */
  return rgb_add(col, rgb_mul(bg, fil));
}

static rgb trace(const tracer *t, const ray *r, int level, double weight,
                 const inside_stack *st, ray_kind kind) {
  const scene *s = t->s;
  if (level >= s->max_trace_level || weight < s->adc_bailout)
    return rgb_grey(0);
  stats_ray(kind);
  if (stats_current && (uint64_t)level > stats_current->max_level)
    stats_current->max_level = (uint64_t)level;
  hit h;
  rgb c;
  double dist;
  uint32_t skip = kind == RAY_CAMERA      ? OBJ_NO_IMAGE
                  : kind == RAY_REFLECTED ? OBJ_NO_REFLECTION
                                          : 0;
  if (world_intersect(t->w, r, MIN_ISECT_DEPTH, MAX_DISTANCE, skip, &h)) {
    c = shade(t, r, &h, level, weight, st);
    dist = h.t;
  } else {
    c = sky_colour(t, r);
    dist = FOG_MISS_DEPTH;
  }
  if (s->fogs && stack_hollow(st)) c = fog_apply(s, r, dist, c, false);
  return c;
}

rgb trace_camera_ray(const tracer *t, const ray *r) {
  if (r->d.x == 0 && r->d.y == 0 && r->d.z == 0) return rgb_grey(0);
  if (camera_rays_share_origin(&t->s->cam))
    return trace(t, r, 0, 1.0, &t->camera_inside, RAY_CAMERA);
  inside_stack st;
  interiors_at(t->w, r->o, &st);
  return trace(t, r, 0, 1.0, &st, RAY_CAMERA);
}

/* A number in [0, 1) from a pixel and a sample number (splitmix64). */
static double sample_hash(uint64_t key) {
  key += 0x9E3779B97F4A7C15ULL;
  key = (key ^ (key >> 30)) * 0xBF58476D1CE4E5B9ULL;
  key = (key ^ (key >> 27)) * 0x94D049BB133111EBULL;
  key ^= key >> 31;
  return (double)(key >> 11) / 9007199254740992.0;
}

/* Focal blur: blur_samples rays through the pixel, each from its own
 * point of the lens (a golden-angle spiral over the disc, turned by a
 * hash of the pixel so that neighbours do not share a pattern) and its
 * own place in the pixel (a 2-D golden-ratio sequence); the average.
 * POV-Ray's own sample positions are random: the two agree in the mean,
 * not pixel for pixel. */
static rgb trace_blurred(const tracer *t, double x, double y, int w, int h) {
  const camera *c = &t->s->cam;
  int n = c->blur_samples;
  uint64_t pixel = (uint64_t)(int64_t)floor(x) * 73856093u ^
                   (uint64_t)(int64_t)floor(y) * 19349663u;
  double turn = 2 * M_PI * sample_hash(pixel);
  double sx = sample_hash(pixel + 1), sy = sample_hash(pixel + 2);
  const double golden = M_PI * (3 - sqrt(5.0));
  rgb sum = rgb_grey(0);
  for (int i = 0; i < n; i++) {
    double rad = 0.5 * sqrt((i + 0.5) / n), a = turn + i * golden;
    double px = fmod(sx + i * 0.7548776662466927, 1.0) - 0.5;
    double py = fmod(sy + i * 0.5698402909980532, 1.0) - 0.5;
    ray r;
    if (!camera_ray_blurred(c, x + px, y + py, w, h, rad * cos(a), rad * sin(a),
                            &r))
      continue; /* outside a fisheye's circle: black */
    inside_stack st;
    interiors_at(t->w, r.o, &st);
    sum = rgb_add(sum, trace(t, &r, 0, 1.0, &st, RAY_CAMERA));
  }
  return rgb_scale(sum, 1.0 / n);
}

rgb trace_pixel_sample(const tracer *t, double x, double y, int w, int h) {
  if (camera_focal_blur(&t->s->cam)) return trace_blurred(t, x, y, w, h);
  ray r = camera_ray(&t->s->cam, x, y, w, h);
  return trace_camera_ray(t, &r);
}
