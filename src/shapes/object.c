/* Objects: a shape with its transform, texture and interior, or a CSG node
 * with children, or a light source.  This file carries rays into object
 * space and normals back out, so that shapes never see a transform. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shapes/shape.h"

const char *const shape_kind_names[SHAPE_KIND_COUNT] = {
#define SHAPE_NAME(id, name) name,
    SHAPE_KINDS(SHAPE_NAME)
#undef SHAPE_NAME
};

/* No shape takes sturm yet: the polynomial shapes come with the solvers. */
bool shape_set_sturm(object *o, bool on) {
  (void)o, (void)on;
  return false;
}

object *object_new(arena *a, const shape_ops *ops, void *shape) {
  object *o = ARENA_NEW(a, object);
  o->ops = ops;
  o->shape = shape;
  return o;
}

object *object_copy(arena *a, const object *src) {
  object *o = arena_dup(a, src, sizeof *o);
  if (src->ops && src->ops->copy) o->shape = src->ops->copy(a, src->shape);
  if (src->trans) o->trans = arena_dup(a, src->trans, sizeof *src->trans);
  if (src->light) o->light = arena_dup(a, src->light, sizeof *src->light);
  if (src->n_kids) {
    o->kids = ARENA_ARRAY(a, object *, src->n_kids);
    for (uint32_t i = 0; i < src->n_kids; i++)
      o->kids[i] = object_copy(a, src->kids[i]);
  }
  return o;
}

/* A texture whose layers are all plain colours looks the same however it
 * is moved; only patterned textures need their pattern space carried
 * along with the object. */
static bool texture_is_plain(const texture *t) {
  for (; t; t = t->next)
    if (t->pigment && t->pigment->kind != PIGMENT_SOLID) return false;
  return true;
}

/* Textures are shared between objects, so a moved texture is a copy. */
static texture *texture_transformed(arena *a, const texture *src,
                                    const xform *t) {
  if (!src) return NULL;
  texture *layer = arena_dup(a, src, sizeof *src);
  xform *p = ARENA_NEW(a, xform);
  if (src->pattern)
    *p = *src->pattern;
  else
    xform_identity(p);
  xform_then(p, t);
  layer->pattern = p;
  layer->next = texture_transformed(a, src->next, t);
  return layer;
}

static void light_transform(light *l, const xform *t) {
  l->pos = xform_point(t, l->pos);
}

void object_transform(arena *a, object *o, const xform *t) {
  if (o->tex && !texture_is_plain(o->tex))
    o->tex = texture_transformed(a, o->tex, t);
  if (o->light) light_transform(o->light, t);
  if (o->n_kids) {
    for (uint32_t i = 0; i < o->n_kids; i++) object_transform(a, o->kids[i], t);
    return;
  }
  if (!o->ops) return;
  if (!o->trans && o->ops->absorb && o->ops->absorb(o, t)) return;
  if (!o->trans) {
    o->trans = ARENA_NEW(a, xform);
    *o->trans = *t;
  } else {
    xform_then(o->trans, t);
  }
}

bool object_intersect(const object *o, const ray *r, double tmin, double tmax,
                      hit *h) {
  bool found;
  h->obj = o; /* a CSG node replaces this with the child hit */
  if (o->trans) {
    ray local = {xform_inv_point(o->trans, r->o), xform_inv_dir(o->trans, r->d)};
    found = o->ops->intersect(o, &local, tmin, tmax, h);
  } else {
    found = o->ops->intersect(o, r, tmin, tmax, h);
  }
  shape_count_test(o->ops->kind, found);
  return found;
}

int object_all_hits(const object *o, const ray *r, double tmin, double tmax,
                    hit *out, int max) {
  int n;
  if (o->trans) {
    ray local = {xform_inv_point(o->trans, r->o), xform_inv_dir(o->trans, r->d)};
    n = o->ops->all_hits(o, &local, tmin, tmax, out, max);
  } else {
    n = o->ops->all_hits(o, r, tmin, tmax, out, max);
  }
  shape_count_test(o->ops->kind, n > 0);
  /* CSG nodes name the child hit; a primitive's hits are its own */
  for (int i = 0; i < n; i++)
    if (!out[i].obj) out[i].obj = o;
  return n;
}

/* A hit a hair past the previous one is the same surface found again;
 * stepping searches start this far beyond it. */
#define HIT_STEP 1e-9

int shape_hits_by_stepping(const object *o, const ray *r, double tmin,
                           double tmax, hit *out, int max) {
  int n = 0;
  while (n < max) {
    out[n].obj = NULL;
    if (!o->ops->intersect(o, r, tmin, tmax, &out[n])) break;
    tmin = out[n].t + HIT_STEP * (1 + fabs(out[n].t));
    n++;
  }
  return n;
}

static int by_t(const void *a, const void *b) {
  double x = ((const hit *)a)->t, y = ((const hit *)b)->t;
  return x < y ? -1 : x > y;
}

int shape_emit_hits(hit *cand, int n, double tmin, double tmax, hit *out,
                    int max) {
  int m = 0;
  for (int i = 0; i < n; i++)
    if (cand[i].t > tmin && cand[i].t < tmax) cand[m++] = cand[i];
  qsort(cand, (size_t)m, sizeof *cand, by_t);
  if (m > max) m = max;
  memcpy(out, cand, sizeof *cand * (size_t)m);
  return m;
}

vec3 object_normal(const object *o, vec3 p, const hit *h) {
  if (!o->trans) return v3_norm(o->ops->normal(o, p, h));
  vec3 local = xform_inv_point(o->trans, p);
  return v3_norm(xform_normal(o->trans, o->ops->normal(o, local, h)));
}

bool object_inside(const object *o, vec3 p) {
  if (o->trans) p = xform_inv_point(o->trans, p);
  return o->ops->inside(o, p);
}

bool object_bounds(const object *o, bbox *b) {
  if (!o->ops || !o->ops->bounds(o, b)) return false;
  if (o->trans) *b = bbox_transform(b, &o->trans->fwd);
  return !bbox_is_huge(b);
}
