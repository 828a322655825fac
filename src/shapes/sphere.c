/* sphere { centre, radius } */
#include <math.h>

#include "math/roots.h"
#include "shapes/shape.h"

/* Roots closer than this to the ray origin are taken as the surface the
 * ray starts on.  POV-Ray's SPHERE_TOLERANCE, kept for pixel parity. */
#define SPHERE_TOLERANCE 1e-6

/* A transform folds into the centre and radius when it is a translation
 * and uniform scale: off-diagonal entries and unequal diagonal entries
 * must vanish to this relative precision. */
#define SIMILARITY_EPS 1e-12
/* Nearer a pole than this (squared distance from the axis of a unit
 * sphere) the longitude is taken as 0: POV-Ray's EPSILON. */
#define UV_POLE_EPSILON 1e-10

typedef struct sphere {
  vec3 c;
  double r;
} sphere;

static bool sphere_intersect(const object *o, const ray *r, double tmin,
                             double tmax, hit *h) {
  const sphere *s = o->shape;
  vec3 oc = v3_sub(r->o, s->c);
  double a = v3_dot(r->d, r->d);
  double half_b = v3_dot(oc, r->d);
  double c = v3_dot(oc, oc) - s->r * s->r;
  double t[2];
  int n = roots_quadratic(a, 2 * half_b, c, t);
  double lo = fmax(tmin, SPHERE_TOLERANCE);
  for (int i = 0; i < n; i++) {
    if (t[i] > lo && t[i] < tmax) {
      h->t = t[i];
      h->part = 0;
      return true;
    }
  }
  return false;
}

static int sphere_all_hits(const object *o, const ray *r, double tmin,
                           double tmax, hit *out, int max) {
  const sphere *s = o->shape;
  vec3 oc = v3_sub(r->o, s->c);
  double t[2];
  int n = roots_quadratic(v3_dot(r->d, r->d), 2 * v3_dot(oc, r->d),
                          v3_dot(oc, oc) - s->r * s->r, t);
  hit cand[2];
  for (int i = 0; i < n; i++) cand[i] = (hit){.t = t[i], .part = 0};
  return shape_emit_hits(cand, n, fmax(tmin, SPHERE_TOLERANCE), tmax, out, max);
}

static bool sphere_inside(const object *o, vec3 p) {
  const sphere *s = o->shape;
  vec3 d = v3_sub(p, s->c);
  return v3_dot(d, d) < s->r * s->r;
}

static vec3 sphere_normal(const object *o, vec3 p, const hit *h) {
  (void)h;
  const sphere *s = o->shape;
  return v3_sub(p, s->c);
}

static bool sphere_bounds(const object *o, bbox *b) {
  const sphere *s = o->shape;
  double r = fabs(s->r);
  b->lo = v3_sub(s->c, v3(r, r, r));
  b->hi = v3_add(s->c, v3(r, r, r));
  return true;
}

static bool sphere_absorb(object *o, const xform *t) {
  const double(*m)[3] = t->fwd.m;
  double k = m[0][0];
  double tol = SIMILARITY_EPS * fabs(k);
  if (k <= 0 || fabs(m[1][1] - k) > tol || fabs(m[2][2] - k) > tol)
    return false;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      if (i != j && fabs(m[i][j]) > tol) return false;
  sphere *s = o->shape;
  s->c = mat_point(&t->fwd, s->c);
  s->r *= k;
  return true;
}

static void *sphere_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(sphere));
}

/* uv_mapping (POV-Ray's sphere UVCoord): u the longitude from +x
 * towards +z, v the latitude from the south pole, both 0..1. */
static bool sphere_uv(const object *o, vec3 p, const hit *h, double *u,
                      double *v) {
  (void)h;
  const sphere *s = o->shape;
  vec3 d = v3_sub(p, s->c);
  double len = v3_len(d);
  if (len == 0) return false;
  d = v3_scale(d, 1 / len);
  *v = 0.5 + asin(d.y) / M_PI;
  double xz = d.x * d.x + d.z * d.z;
  double theta = 0;
  if (xz > UV_POLE_EPSILON) {
    xz = sqrt(xz);
    if (d.z == 0)
      theta = d.x > 0 ? 0 : M_PI;
    else {
      theta = acos(d.x / xz);
      if (d.z < 0) theta = 2 * M_PI - theta;
    }
    theta /= 2 * M_PI;
  }
  *u = theta;
  return true;
}

/* The sphere is its own bounding sphere. */
static void sphere_sphere(const object *o, vec3 *centre, double *radius) {
  const sphere *s = o->shape;
  *centre = s->c;
  *radius = fabs(s->r);
}

const shape_extras sphere_extras = {.uv = sphere_uv, .sphere = sphere_sphere};

const shape_ops sphere_ops = {SHAPE_SPHERE,  sphere_intersect, sphere_all_hits,
                              sphere_inside, sphere_normal,    sphere_bounds,
                              sphere_absorb, sphere_copy};

object *sphere_new(arena *a, vec3 centre, double radius) {
  sphere *s = ARENA_NEW(a, sphere);
  s->c = centre;
  s->r = radius;
  return object_new(a, &sphere_ops, s);
}
