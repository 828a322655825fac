/* plane { normal, distance }: the points p with n.p = d for the unit normal
 * n; the inside is the half-space n.p < d.  Unbounded. */
#include <math.h>

#include "shapes/shape.h"

/* POV-Ray's DEPTH_TOLERANCE for planes, kept for pixel parity. */
#define PLANE_TOLERANCE 1e-6
/* A ray this close to parallel (|n.d| below it) never meets the plane;
 * POV-Ray's EPSILON for the same test. */
#define PLANE_PARALLEL 1e-10

typedef struct plane {
  vec3 n; /* unit */
  double d;
} plane;

static bool plane_intersect(const object *o, const ray *r, double tmin,
                            double tmax, hit *h) {
  const plane *p = o->shape;
  double nd = v3_dot(p->n, r->d);
  if (fabs(nd) < PLANE_PARALLEL) return false;
  double t = (p->d - v3_dot(p->n, r->o)) / nd;
  if (t <= fmax(tmin, PLANE_TOLERANCE) || t >= tmax) return false;
  h->t = t;
  h->part = 0;
  return true;
}

static bool plane_inside(const object *o, vec3 q) {
  const plane *p = o->shape;
  return v3_dot(p->n, q) < p->d;
}

static vec3 plane_normal(const object *o, vec3 q, const hit *h) {
  (void)q, (void)h;
  const plane *p = o->shape;
  return p->n;
}

static bool plane_bounds(const object *o, bbox *b) {
  (void)o, (void)b;
  return false;
}

/* Any invertible affine map takes a plane to a plane: the normal goes by
 * the inverse transpose and a point on the plane by the map itself. */
static bool plane_absorb(object *o, const xform *t) {
  plane *p = o->shape;
  vec3 on = mat_point(&t->fwd, v3_scale(p->n, p->d));
  vec3 n = v3_norm(mat_normal_from_inv(&t->inv, p->n));
  p->n = n;
  p->d = v3_dot(n, on);
  return true;
}

static void *plane_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(plane));
}

const shape_ops plane_ops = {
    SHAPE_PLANE,  plane_intersect, shape_hits_by_stepping, plane_inside,
    plane_normal, plane_bounds,    plane_absorb,           plane_copy};

/* The caller has checked that normal is not the zero vector. */
object *plane_new(arena *a, vec3 normal, double distance) {
  plane *p = ARENA_NEW(a, plane);
  p->n = v3_norm(normal);
  p->d = distance;
  return object_new(a, &plane_ops, p);
}
