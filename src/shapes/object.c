/* Objects: a shape with its transform, texture and interior, or a CSG node
 * with children, or a light source.  This file carries rays into object
 * space and normals back out, so that shapes never see a transform. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shapes/shape.h"
#include "shapes/solve.h"

const char *const shape_kind_names[SHAPE_KIND_COUNT] = {
#define SHAPE_NAME(id, name) name,
    SHAPE_KINDS(SHAPE_NAME)
#undef SHAPE_NAME
};

static const shape_extras *const extras[SHAPE_KIND_COUNT] = {
    [SHAPE_MESH] = &mesh_extras,     [SHAPE_SPHERE] = &sphere_extras,
    [SHAPE_BOX] = &box_extras,       [SHAPE_TORUS] = &torus_extras,
    [SHAPE_OVUS] = &ovus_extras,     [SHAPE_CONE] = &cone_extras,
    [SHAPE_CYLINDER] = &cone_extras,
};

const shape_extras *shape_extras_of(shape_kind k) {
  return extras[k];
}

/* The shapes solved by polynomials of degree 3 or more take sturm (in
 * POV-Ray blob, lathe, prism and sor do too; they are not written yet). */
bool shape_set_sturm(object *o, bool on) {
  /* a linear prism has no polynomial to solve: sturm changes nothing */
  return torus_set_sturm(o, on) || poly_set_sturm(o, on) ||
         ovus_set_sturm(o, on) || lathe_set_sturm(o, on) ||
         sor_set_sturm(o, on) || o->ops == &prism_ops;
}

object *object_new(arena *a, const shape_ops *ops, void *shape) {
  object *o = ARENA_NEW(a, object);
  o->ops = ops;
  o->shape = shape;
  return o;
}

static object **copy_list(arena *a, object *const *list, uint32_t n) {
  if (!n) return NULL;
  object **out = ARENA_ARRAY(a, object *, n);
  for (uint32_t i = 0; i < n; i++) out[i] = object_copy(a, list[i]);
  return out;
}

object *object_copy(arena *a, const object *src) {
  object *o = arena_dup(a, src, sizeof *o);
  if (src->ops && src->ops->copy) o->shape = src->ops->copy(a, src->shape);
  if (src->trans) o->trans = arena_dup(a, src->trans, sizeof *src->trans);
  o->kids = copy_list(a, src->kids, src->n_kids);
  if (src->more) {
    o->more = arena_dup(a, src->more, sizeof *src->more);
    const light *l = src->more->light;
    if (l) {
      o->more->light = arena_dup(a, l, sizeof *l);
      if (l->projected_through)
        o->more->light->projected_through =
            object_copy(a, l->projected_through);
    }
    o->more->kid_box = NULL; /* made again by prepare */
    o->more->kid_unbounded = NULL;
    o->more->clip = copy_list(a, src->more->clip, src->more->n_clip);
    o->more->n_clip = src->more->n_clip;
    o->more->bound = copy_list(a, src->more->bound, src->more->n_bound);
    o->more->n_bound = src->more->n_bound;
  }
  return o;
}

/* A texture whose layers are all plain colours looks the same however it
 * is moved; only patterned textures need their pattern space carried
 * along with the object. */
static bool texture_is_plain(const texture *t) {
  for (; t; t = t->next)
    if (t->kind != TEXTURE_PLAIN || t->normal ||
        (t->pigment && t->pigment->kind != PIGMENT_SOLID))
      return false;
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

texture *object_texture_moved(arena *a, texture *tex, const xform *t) {
  return tex && !texture_is_plain(tex) ? texture_transformed(a, tex, t) : tex;
}

/* A light's points move with it, its area axes turn with it; its
 * looks_like object is one of its children and moves as they do. */
static void light_transform(arena *a, light *l, const xform *t) {
  l->pos = xform_point(t, l->pos);
  l->point_at = xform_point(t, l->point_at);
  l->axis1 = xform_dir(t, l->axis1);
  l->axis2 = xform_dir(t, l->axis2);
  if (l->projected_through) object_transform(a, l->projected_through, t);
}

void object_transform(arena *a, object *o, const xform *t) {
  /* uv_mapping: the textures see the surface's (u, v), which move with
   * the object by themselves; POV-Ray leaves their pattern space alone */
  bool uv = o->flags & OBJ_UV_MAPPING;
  if (!uv && o->tex && !texture_is_plain(o->tex))
    o->tex = texture_transformed(a, o->tex, t);
  if (!uv && o->more && o->more->interior_tex)
    o->more->interior_tex = object_texture_moved(a, o->more->interior_tex, t);
  if (object_light(o)) light_transform(a, object_light(o), t);
  for (uint32_t i = 0; i < object_n_clip(o); i++)
    object_transform(a, o->more->clip[i], t);
  /* bounded_by { clipped_by } shares the clipping objects: moved once */
  bool shared = object_n_bound(o) && o->more->bound == o->more->clip;
  for (uint32_t i = 0; !shared && i < object_n_bound(o); i++)
    object_transform(a, o->more->bound[i], t);
  if (o->n_kids) {
    for (uint32_t i = 0; i < o->n_kids; i++) object_transform(a, o->kids[i], t);
    return;
  }
  if (!o->ops) return;
  const shape_extras *x = shape_extras_of(o->ops->kind);
  if (x && x->move_textures) x->move_textures(a, o, t);
  if (!o->trans && o->ops->absorb && o->ops->absorb(o, t)) return;
  if (!o->trans) {
    o->trans = ARENA_NEW(a, xform);
    *o->trans = *t;
  } else {
    xform_then(o->trans, t);
  }
}

/* bounded_by: a ray that meets none of the bounding objects, and does not
 * start inside one, cannot meet the object. */
static bool passes_bound(const object *o, const ray *r, double tmin,
                         double tmax) {
  for (uint32_t i = 0; i < o->more->n_bound; i++) {
    hit h;
    const object *b = o->more->bound[i];
    if (object_inside(b, v3_madd(r->o, r->d, tmin)) ||
        object_intersect(b, r, tmin, tmax, &h))
      return true;
  }
  return false;
}

/* clipped_by: the point must be inside every clipping object. */
static bool inside_clip(const object *o, vec3 p) {
  for (uint32_t i = 0; i < o->more->n_clip; i++)
    if (!object_inside(o->more->clip[i], p)) return false;
  return true;
}

static int raw_all_hits(const object *o, const ray *r, double tmin, double tmax,
                        hit *out, int max) {
  if (o->trans) {
    ray local = {xform_inv_point(o->trans, r->o),
                 xform_inv_dir(o->trans, r->d)};
    return o->ops->all_hits(o, &local, tmin, tmax, out, max);
  }
  return o->ops->all_hits(o, r, tmin, tmax, out, max);
}

/* The hits of a clipped object: its own, kept where inside the clip. */
static int clipped_hits(const object *o, const ray *r, double tmin, double tmax,
                        hit *out, int max) {
  hit tmp[SHAPE_MAX_HITS];
  int n = raw_all_hits(o, r, tmin, tmax, tmp, SHAPE_MAX_HITS), m = 0;
  for (int i = 0; i < n && m < max; i++) {
    if (!tmp[i].obj) tmp[i].obj = o;
    if (inside_clip(o, v3_madd(r->o, r->d, tmp[i].t))) out[m++] = tmp[i];
  }
  return m;
}

bool object_intersect(const object *o, const ray *r, double tmin, double tmax,
                      hit *h) {
  if (object_n_bound(o) && !passes_bound(o, r, tmin, tmax)) return false;
  if (object_n_clip(o)) {
    bool found = clipped_hits(o, r, tmin, tmax, h, 1) == 1;
    shape_count_test(o->ops->kind, found);
    return found;
  }
  bool found;
  h->obj = o; /* a CSG node replaces this with the child hit */
  if (o->trans) {
    ray local = {xform_inv_point(o->trans, r->o),
                 xform_inv_dir(o->trans, r->d)};
    found = o->ops->intersect(o, &local, tmin, tmax, h);
  } else {
    found = o->ops->intersect(o, r, tmin, tmax, h);
  }
  shape_count_test(o->ops->kind, found);
  return found;
}

int object_all_hits(const object *o, const ray *r, double tmin, double tmax,
                    hit *out, int max) {
  if (object_n_bound(o) && !passes_bound(o, r, tmin, tmax)) return 0;
  for (int i = 0; i < max; i++) out[i].obj = NULL;
  int n = object_n_clip(o) ? clipped_hits(o, r, tmin, tmax, out, max)
                           : raw_all_hits(o, r, tmin, tmax, out, max);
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

bool shape_nearest_crossing(shape_crossings_fn crossings, const object *o,
                            const ray *r, double tmin, double tmax, hit *h) {
  hit all[SHAPE_MAX_HITS];
  int n = crossings(o, r, tmin, tmax, all, SHAPE_MAX_HITS);
  if (n == 0) return false;
  int best = 0;
  for (int i = 1; i < n; i++)
    if (all[i].t < all[best].t) best = i;
  /* h->obj is the caller's (object_intersect sets it) */
  h->t = all[best].t;
  h->part = all[best].part;
  return true;
}

int shape_sorted_crossings(shape_crossings_fn crossings, const object *o,
                           const ray *r, double tmin, double tmax, hit *out,
                           int max) {
  hit all[SHAPE_MAX_HITS];
  int n = crossings(o, r, tmin, tmax, all, SHAPE_MAX_HITS);
  return shape_emit_hits(all, n, tmin, tmax, out, max);
}

/* An inverted primitive's normal points into the shape, out of the
 * solid it stands for (csg_prepare sets OBJ_NORMAL_FLIP), as in POV-Ray:
 * the faces a difference cuts face out of the result. */
vec3 object_normal(const object *o, vec3 p, const hit *h) {
  vec3 n;
  if (!o->trans) {
    n = v3_norm(o->ops->normal(o, p, h));
  } else {
    vec3 local = xform_inv_point(o->trans, p);
    n = v3_norm(xform_normal(o->trans, o->ops->normal(o, local, h)));
  }
  return (o->flags & OBJ_NORMAL_FLIP) ? v3_neg(n) : n;
}

/* cutaway_textures (POV-Ray reference 3.4.6.10): the textures of the
 * textured children (or their textured children, for CSG children
 * without one) that contain the world point p, added to tex. */
static int cutaway_collect(const object *o, const object *hit_obj, vec3 p,
                           const texture **tex, int n) {
  for (uint32_t i = 0; i < o->n_kids && n < SHAPE_MAX_TEXTURES; i++) {
    const object *k = o->kids[i];
    /* a difference's cutters (inverted) lend no texture */
    if (k == hit_obj || !k->ops || (k->flags & OBJ_INVERSE) ||
        !object_inside(k, p))
      continue;
    if (!(k->more && k->more->cutaway) && k->tex)
      tex[n++] = k->tex;
    else
      n = cutaway_collect(k, hit_obj, p, tex, n);
  }
  return n;
}

/* A bare surface of a cutaway CSG: the textures around it, averaged
 * with equal weights (0 when none: the surface keeps its own). */
static int cutaway_textures(const object *o, vec3 p, const texture **tex,
                            double *weight) {
  int n = cutaway_collect(o->more->cutaway, o, p, tex, 0);
  for (int i = 0; i < n; i++) weight[i] = 1.0 / n;
  return n;
}

int object_textures(const object *o, vec3 p, const hit *h, const texture **tex,
                    double *weight) {
  if (o->more && o->more->cutaway) return cutaway_textures(o, p, tex, weight);
  const shape_extras *x = o->ops ? shape_extras_of(o->ops->kind) : NULL;
  if (!x || !x->textures) return 0;
  vec3 local = o->trans ? xform_inv_point(o->trans, p) : p;
  return x->textures(o, local, h, tex, weight);
}

bool object_uv(const object *o, vec3 p, const hit *h, double *u, double *v) {
  const shape_extras *x = o->ops ? shape_extras_of(o->ops->kind) : NULL;
  if (!x || !x->uv) {
    /* POV-Ray's default for shapes with no uv of their own (planes,
     * cylinders, cones, superellipsoids...): the world point's x and y */
    *u = p.x, *v = p.y;
    return true;
  }
  vec3 local = o->trans ? xform_inv_point(o->trans, p) : p;
  return x->uv(o, local, h, u, v);
}

/* inverse turns the shape inside out but not its clipping: the inside of
 * an inverse clipped object is the outside of the shape within the
 * clipping objects, as in POV-Ray (its Inside_Object). */
bool object_inside(const object *o, vec3 p) {
  bool in = o->ops->inside(o, o->trans ? xform_inv_point(o->trans, p) : p);
  if (o->flags & OBJ_INVERSE) in = !in;
  return in && (!object_n_clip(o) || inside_clip(o, p));
}

/* World box of a list of objects (bounded_by, clipped_by); false if any is
 * unbounded. */
static bool list_bounds(object *const *list, uint32_t n, bbox *b) {
  *b = bbox_empty();
  for (uint32_t i = 0; i < n; i++) {
    bbox kb;
    if (!object_bounds(list[i], &kb)) return false;
    *b = bbox_union(*b, kb);
  }
  return true;
}

bool object_bounds(const object *o, bbox *b) {
  if (!o->ops) return false;
  if (o->flags & OBJ_INVERSE) return false; /* everything outside a hole */
  if (object_n_bound(o))
    return list_bounds(o->more->bound, o->more->n_bound, b);
  bool bounded = o->ops->bounds(o, b);
  if (bounded && o->trans) *b = bbox_transform(b, &o->trans->fwd);
  bbox cb;
  if (object_n_clip(o) && list_bounds(o->more->clip, o->more->n_clip, &cb)) {
    *b = bounded ? bbox_intersect(*b, cb) : cb;
    bounded = true;
  }
  return bounded && !bbox_is_huge(b);
}
