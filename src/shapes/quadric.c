/* quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }: the surface
 *   A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0,
 * inside where the left side is negative.  Unbounded: only bounded_by and
 * clipped_by (or CSG) limit it. */
#include <math.h>

#include "math/roots.h"
#include "shapes/shape.h"

/* POV-Ray's DEPTH_TOLERANCE for quadrics, kept for parity. */
#define QUADRIC_TOLERANCE 1e-6

typedef struct quadric {
  double a, b, c, d, e, f, g, h, i, j;
} quadric;

static double value_at(const quadric *q, vec3 p) {
  return q->a * p.x * p.x + q->b * p.y * p.y + q->c * p.z * p.z +
         q->d * p.x * p.y + q->e * p.x * p.z + q->f * p.y * p.z + q->g * p.x +
         q->h * p.y + q->i * p.z + q->j;
}

/* The quadratic in t of the surface along the ray. */
static int roots_along(const quadric *q, const ray *r, double t[2]) {
  vec3 o = r->o, d = r->d;
  double a = q->a * d.x * d.x + q->b * d.y * d.y + q->c * d.z * d.z +
             q->d * d.x * d.y + q->e * d.x * d.z + q->f * d.y * d.z;
  double b = 2 * (q->a * o.x * d.x + q->b * o.y * d.y + q->c * o.z * d.z) +
             q->d * (o.x * d.y + o.y * d.x) + q->e * (o.x * d.z + o.z * d.x) +
             q->f * (o.y * d.z + o.z * d.y) + q->g * d.x + q->h * d.y +
             q->i * d.z;
  return roots_quadratic(a, b, value_at(q, o), t);
}

static bool quadric_intersect(const object *o, const ray *r, double tmin,
                              double tmax, hit *h) {
  double t[2];
  int n = roots_along(o->shape, r, t);
  double lo = fmax(tmin, QUADRIC_TOLERANCE);
  for (int k = 0; k < n; k++) {
    if (t[k] > lo && t[k] < tmax) {
      h->t = t[k];
      h->part = 0;
      return true;
    }
  }
  return false;
}

static int quadric_all_hits(const object *o, const ray *r, double tmin,
                            double tmax, hit *out, int max) {
  double t[2];
  int n = roots_along(o->shape, r, t);
  hit cand[2];
  for (int k = 0; k < n; k++) cand[k] = (hit){.t = t[k], .part = 0};
  return shape_emit_hits(cand, n, fmax(tmin, QUADRIC_TOLERANCE), tmax, out,
                         max);
}

static bool quadric_inside(const object *o, vec3 p) {
  return value_at(o->shape, p) < 0;
}

static vec3 quadric_normal(const object *o, vec3 p, const hit *hh) {
  (void)hh;
  const quadric *q = o->shape;
  return v3(2 * q->a * p.x + q->d * p.y + q->e * p.z + q->g,
            2 * q->b * p.y + q->d * p.x + q->f * p.z + q->h,
            2 * q->c * p.z + q->e * p.x + q->f * p.y + q->i);
}

static bool quadric_bounds(const object *o, bbox *b) {
  (void)o, (void)b;
  return false;
}

static bool quadric_absorb(object *o, const xform *t) {
  (void)o, (void)t;
  return false;
}

static void *quadric_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(quadric));
}

const shape_ops quadric_ops = {
    SHAPE_QUADRIC,  quadric_intersect, quadric_all_hits, quadric_inside,
    quadric_normal, quadric_bounds,    quadric_absorb,   quadric_copy};

object *quadric_new(arena *a, const double coef[10]) {
  quadric *q = ARENA_NEW(a, quadric);
  *q = (quadric){coef[0], coef[1], coef[2], coef[3], coef[4],
                 coef[5], coef[6], coef[7], coef[8], coef[9]};
  return object_new(a, &quadric_ops, q);
}
