/* box { corner1, corner2 }: an axis-aligned box; the corners may be given
 * in any order. */
#include <math.h>

#include "shapes/shape.h"

/* POV-Ray's DEPTH_TOLERANCE for boxes, kept for pixel parity. */
#define BOX_TOLERANCE 1e-6
/* Direction components smaller than this are treated as parallel to the
 * slab (POV-Ray's EPSILON in the same test). */
#define BOX_PARALLEL 1e-10

typedef struct box {
  vec3 lo, hi;
} box;

/* Slab method (Kay and Kajiya 1986): the ray is inside the box between the
 * largest entry and the smallest exit over the three slabs.  part records
 * the face: axis * 2 + (1 for the high side).  Returns false when the ray
 * misses the box altogether. */
static bool slabs(const box *b, const ray *r, hit cand[2]) {
  double t_in = -INFINITY, t_out = INFINITY;
  int face_in = -1, face_out = -1;
  for (int axis = 0; axis < 3; axis++) {
    double org = v3_comp(r->o, axis), dir = v3_comp(r->d, axis);
    double lo = v3_comp(b->lo, axis), hi = v3_comp(b->hi, axis);
    if (fabs(dir) < BOX_PARALLEL) {
      if (org < lo || org > hi) return false;
      continue;
    }
    double t1 = (lo - org) / dir, t2 = (hi - org) / dir;
    int f1 = axis * 2, f2 = axis * 2 + 1;
    if (t1 > t2) {
      double tt = t1;
      t1 = t2, t2 = tt;
      int ff = f1;
      f1 = f2, f2 = ff;
    }
    if (t1 > t_in) t_in = t1, face_in = f1;
    if (t2 < t_out) t_out = t2, face_out = f2;
    if (t_in > t_out) return false;
  }
  if (face_in < 0 || face_out < 0) return false; /* parallel to all slabs */
  cand[0] = (hit){.t = t_in, .part = face_in};
  cand[1] = (hit){.t = t_out, .part = face_out};
  return true;
}

static bool box_intersect(const object *o, const ray *r, double tmin,
                          double tmax, hit *h) {
  hit cand[2];
  if (!slabs(o->shape, r, cand)) return false;
  double lo = fmax(tmin, BOX_TOLERANCE);
  for (int i = 0; i < 2; i++) {
    if (cand[i].t > lo && cand[i].t < tmax) {
      h->t = cand[i].t;
      h->part = cand[i].part;
      return true;
    }
  }
  return false;
}

static int box_all_hits(const object *o, const ray *r, double tmin, double tmax,
                        hit *out, int max) {
  hit cand[2];
  if (!slabs(o->shape, r, cand)) return 0;
  return shape_emit_hits(cand, 2, fmax(tmin, BOX_TOLERANCE), tmax, out, max);
}

static bool box_inside(const object *o, vec3 p) {
  const box *b = o->shape;
  return p.x > b->lo.x && p.x < b->hi.x && p.y > b->lo.y && p.y < b->hi.y &&
         p.z > b->lo.z && p.z < b->hi.z;
}

static vec3 box_normal(const object *o, vec3 p, const hit *h) {
  (void)o, (void)p;
  double s = (h->part & 1) ? 1 : -1;
  switch (h->part >> 1) {
  case 0: return v3(s, 0, 0);
  case 1: return v3(0, s, 0);
  default: return v3(0, 0, s);
  }
}

static bool box_bounds(const object *o, bbox *out) {
  const box *b = o->shape;
  out->lo = b->lo;
  out->hi = b->hi;
  return true;
}

/* Translations and axis-aligned scales keep a box axis-aligned. */
static bool box_absorb(object *o, const xform *t) {
  const double(*m)[3] = t->fwd.m;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      if (i != j && m[i][j] != 0) return false;
  box *b = o->shape;
  vec3 p = mat_point(&t->fwd, b->lo), q = mat_point(&t->fwd, b->hi);
  b->lo = v3_min(p, q);
  b->hi = v3_max(p, q);
  return true;
}

static void *box_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(box));
}

const shape_ops box_ops = {SHAPE_BOX,  box_intersect, box_all_hits, box_inside,
                           box_normal, box_bounds,    box_absorb,   box_copy};

/* uv_mapping: POV-Ray's unfolded cube.  With the point scaled to
 * [-1, 1] in the box, the four sides share the middle third of v (y up)
 * and take a quarter of u each, going round -x, +z, +x, -z; +y and -y
 * take the top and bottom thirds over the +z quarter.  Measured on
 * POV-Ray 3.7. */
static bool box_uv(const object *o, vec3 p, const hit *h, double *u,
                   double *v) {
  const box *b = o->shape;
  vec3 e = v3_sub(b->hi, b->lo);
  double x = e.x > 0 ? 2 * (p.x - b->lo.x) / e.x - 1 : 0;
  double y = e.y > 0 ? 2 * (p.y - b->lo.y) / e.y - 1 : 0;
  double z = e.z > 0 ? 2 * (p.z - b->lo.z) / e.z - 1 : 0;
  double side = 1.0 / 3 + (1 + y) / 6;
  switch (h->part) {
  case 0: *u = (1 + z) / 8, *v = side; break;                         /* -x */
  case 1: *u = 0.5 + (1 - z) / 8, *v = side; break;                   /* +x */
  case 2: *u = 0.25 + (1 + x) / 8, *v = (1 + z) / 6; break;           /* -y */
  case 3: *u = 0.25 + (1 + x) / 8, *v = 2.0 / 3 + (1 - z) / 6; break; /* +y */
  case 4: *u = 0.75 + (1 - x) / 8, *v = side; break;                  /* -z */
  default: *u = 0.25 + (1 + x) / 8, *v = side; break;                 /* +z */
  }
  return true;
}

const shape_extras box_extras = {.uv = box_uv};

object *box_new(arena *a, vec3 c1, vec3 c2) {
  box *b = ARENA_NEW(a, box);
  b->lo = v3_min(c1, c2);
  b->hi = v3_max(c1, c2);
  return object_new(a, &box_ops, b);
}
