/* cone { base, r1, cap, r2 [open] } and cylinder { base, cap, r [open] }:
 * a cylinder is a cone with equal radii.  Intersections are computed in
 * the shape's own frame along its axis: the side is a quadratic in t, the
 * end caps are discs. */
#include <math.h>

#include "math/roots.h"
#include "shapes/shape.h"

/* Hits closer than this to the ray origin are the surface the ray starts
 * on: POV-Ray's tolerance for cones and cylinders, kept for parity. */
#define CONE_TOLERANCE 1e-9
/* Rays this close to parallel to the axis never meet a cap's plane from
 * the side, and rays this close to parallel to a cylinder's side never
 * meet it (the quadratic's leading coefficient vanishes). */
#define CONE_PARALLEL 1e-12
/* The inside test's margin, in the shape's canonical frame (radius and
 * length 1): POV-Ray's EPSILON there (see cone_inside). */
#define CONE_INSIDE 1e-10

typedef struct cone {
  vec3 base, top, axis; /* the end points; axis: unit, from base to top */
  double len, r1, r2;
  double base_d, cap_d; /* axis . base and axis . top: the caps' planes */
  bool open;
} cone;

enum { CONE_SIDE, CONE_BASE_CAP, CONE_TOP_CAP };

/* Up to 4 candidate hits: two on the side, one on each cap. */
static int candidates(const cone *c, const ray *r, hit cand[4]) {
  vec3 p0 = v3_sub(r->o, c->base);
  double h0 = v3_dot(p0, c->axis), hd = v3_dot(r->d, c->axis);
  vec3 v0 = v3_madd(p0, c->axis, -h0), vd = v3_madd(r->d, c->axis, -hd);
  double k = (c->r2 - c->r1) / c->len;
  double rad0 = c->r1 + k * h0; /* radius at the origin's height */
  int n = 0;
  /* side: |v0 + t vd|^2 = (rad0 + k hd t)^2 */
  double a = v3_dot(vd, vd) - k * k * hd * hd;
  double b = 2 * (v3_dot(v0, vd) - k * hd * rad0);
  double cc = v3_dot(v0, v0) - rad0 * rad0;
  double t[2];
  int m = fabs(a) > CONE_PARALLEL * v3_dot(r->d, r->d)
              ? roots_quadratic(a, b, cc, t)
              : roots_quadratic(0, b, cc, t);
  for (int i = 0; i < m; i++) {
    double h = h0 + t[i] * hd;
    if (h >= 0 && h <= c->len && c->r1 + k * h >= 0)
      cand[n++] = (hit){.t = t[i], .part = CONE_SIDE};
  }
  if (c->open || fabs(hd) < CONE_PARALLEL) return n;
  /* caps: the discs at heights 0 and len, met where the axis coordinate
   * of the ray reaches the cap's.  It is computed as plane.c computes a
   * plane's hit, (d - n.o) / (n.d), from the cap plane's offset along the
   * axis: a cap lying in a plane with the same normal then gets exactly
   * the plane's distance, so that which of the two coincident surfaces a
   * ray sees is decided by the tie rule, the same way at every pixel, not
   * by rounding (a cylinder standing on a floor, or sunk flush into it) */
  double ho = v3_dot(r->o, c->axis);
  for (int cap = 0; cap < 2; cap++) {
    double rc = cap ? c->r2 : c->r1;
    double tc = ((cap ? c->cap_d : c->base_d) - ho) / hd;
    vec3 v = v3_madd(v0, vd, tc);
    if (v3_dot(v, v) <= rc * rc)
      cand[n++] = (hit){.t = tc, .part = cap ? CONE_TOP_CAP : CONE_BASE_CAP};
  }
  return n;
}

static bool cone_intersect(const object *o, const ray *r, double tmin,
                           double tmax, hit *h) {
  hit cand[4];
  int n = candidates(o->shape, r, cand);
  double lo = fmax(tmin, CONE_TOLERANCE);
  bool found = false;
  for (int i = 0; i < n; i++) {
    if (cand[i].t > lo && cand[i].t < tmax) {
      tmax = cand[i].t;
      h->t = cand[i].t;
      h->part = cand[i].part;
      found = true;
    }
  }
  return found;
}

static int cone_all_hits(const object *o, const ray *r, double tmin,
                         double tmax, hit *out, int max) {
  hit cand[4];
  int n = candidates(o->shape, r, cand);
  return shape_emit_hits(cand, n, fmax(tmin, CONE_TOLERANCE), tmax, out, max);
}

/* The inside test in POV-Ray's canonical frame of the shape, where a
 * cylinder has radius 1 and length 1 and a cone is z^2 = x^2 + y^2
 * between z = (small radius / large radius) and z = 1: the solid grows by
 * CONE_INSIDE there when the shape is open and shrinks by it when it is
 * capped, as POV-Ray's does.  A point on a cap's plane or on the side
 * (a hit of another object there, in CSG) is then inside an open shape
 * and outside a capped one whatever the rounding, not one or the other
 * from pixel to pixel. */
static bool cone_inside(const object *o, vec3 p) {
  const cone *c = o->shape;
  double off = c->open ? CONE_INSIDE : -CONE_INSIDE;
  vec3 q = v3_sub(p, c->base);
  double h = v3_dot(q, c->axis);
  vec3 v = v3_madd(q, c->axis, -h);
  double big = fmax(fabs(c->r1), fabs(c->r2));
  if (big == 0) return false;
  double w2 = v3_dot(v, v) / (big * big);
  if (c->r1 == c->r2) {
    double z = h / c->len;
    return !(w2 > 1 + off || z < -off || z > 1 + off);
  }
  /* canonical z: the radius the side has at this height, over the large
   * radius (negative beyond the apex); the small end is at zs */
  double z = (c->r1 + (c->r2 - c->r1) * h / c->len) / big;
  double zs = fmin(fabs(c->r1), fabs(c->r2)) / big;
  return !(w2 > z * z + off || z < zs - off || z > 1 + off);
}

static vec3 cone_normal(const object *o, vec3 p, const hit *h) {
  const cone *c = o->shape;
  if (h->part == CONE_BASE_CAP) return v3_neg(c->axis);
  if (h->part == CONE_TOP_CAP) return c->axis;
  /* the side: radial direction tilted by the slope of the radius */
  vec3 q = v3_sub(p, c->base);
  double hh = v3_dot(q, c->axis);
  vec3 radial = v3_norm(v3_madd(q, c->axis, -hh));
  double slope = (c->r1 - c->r2) / c->len;
  return v3_madd(radial, c->axis, slope);
}

static bool cone_bounds(const object *o, bbox *b) {
  const cone *c = o->shape;
  vec3 cap = v3_madd(c->base, c->axis, c->len);
  /* each end disc reaches r * sqrt(1 - a_i^2) along axis i */
  double e[3] = {c->axis.x, c->axis.y, c->axis.z};
  double s[3];
  for (int i = 0; i < 3; i++) s[i] = sqrt(fmax(0, 1 - e[i] * e[i]));
  vec3 d1 = v3_scale(v3(s[0], s[1], s[2]), c->r1);
  vec3 d2 = v3_scale(v3(s[0], s[1], s[2]), c->r2);
  b->lo = v3_min(v3_sub(c->base, d1), v3_sub(cap, d2));
  b->hi = v3_max(v3_add(c->base, d1), v3_add(cap, d2));
  return true;
}

static void *cone_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(cone));
}

/* Translations fold into the base point. */
static bool cone_absorb(object *o, const xform *t) {
  const double(*m)[3] = t->fwd.m;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      if (m[i][j] != (i == j)) return false;
  cone *c = o->shape;
  c->base = mat_point(&t->fwd, c->base);
  c->top = mat_point(&t->fwd, c->top);
  c->base_d = v3_dot(c->axis, c->base);
  c->cap_d = v3_dot(c->axis, c->top);
  return true;
}

const shape_ops cone_ops = {SHAPE_CONE,  cone_intersect, cone_all_hits,
                            cone_inside, cone_normal,    cone_bounds,
                            cone_absorb, cone_copy};
const shape_ops cylinder_ops = {SHAPE_CYLINDER, cone_intersect, cone_all_hits,
                                cone_inside,    cone_normal,    cone_bounds,
                                cone_absorb,    cone_copy};

/* The ball around the middle of the axis that reaches the rims of both
 * ends. */
static void cone_sphere(const object *o, vec3 *centre, double *radius) {
  const cone *c = o->shape;
  double big = fmax(fabs(c->r1), fabs(c->r2)), half = c->len / 2;
  *centre = v3_madd(c->base, c->axis, half);
  *radius = sqrt(half * half + big * big);
}

/* The box along the axis, as wide as the wider end: for a cylinder on a
 * diagonal much tighter than its box in object space (which is world
 * space: cones keep their ends in world coordinates). */
static void cone_frame(const object *o, shape_frame *f) {
  const cone *c = o->shape;
  vec3 a = c->axis;
  /* a unit vector across the axis, from the axis's smallest component */
  vec3 e = fabs(a.x) <= fabs(a.y) && fabs(a.x) <= fabs(a.z) ? v3(1, 0, 0)
           : fabs(a.y) <= fabs(a.z)                         ? v3(0, 1, 0)
                                                            : v3(0, 0, 1);
  f->axis[0] = a;
  f->axis[1] = v3_norm(v3_cross(a, e));
  f->axis[2] = v3_cross(a, f->axis[1]);
  double big = fmax(fabs(c->r1), fabs(c->r2));
  for (int i = 0; i < 3; i++) {
    double m = v3_dot(f->axis[i], c->base);
    f->lo[i] = i ? m - big : m;
    f->hi[i] = i ? m + big : m + c->len;
  }
}

const shape_extras cone_extras = {.sphere = cone_sphere, .frame = cone_frame};

/* The caller has checked that base and cap differ. */
object *cone_new(arena *a, vec3 base, double r1, vec3 cap, double r2,
                 bool cylinder) {
  cone *c = ARENA_NEW(a, cone);
  vec3 d = v3_sub(cap, base);
  c->base = base;
  c->len = v3_len(d);
  c->axis = v3_scale(d, 1 / c->len);
  c->r1 = r1;
  c->r2 = r2;
  c->top = cap;
  c->base_d = v3_dot(c->axis, base);
  c->cap_d = v3_dot(c->axis, cap);
  return object_new(a, cylinder ? &cylinder_ops : &cone_ops, c);
}

bool shape_set_open(object *o) {
  if (prism_set_open(o) || sor_set_open(o)) return true;
  if (o->ops != &cone_ops && o->ops != &cylinder_ops) return false;
  ((cone *)o->shape)->open = true;
  return true;
}
