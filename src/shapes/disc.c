/* disc { centre, normal, radius [, hole] }: a flat ring with no
 * thickness.  Its inside is the half-space below its plane, as POV-Ray
 * defines it (not limited by the radius). */
#include <math.h>

#include "shapes/shape.h"

/* POV-Ray's DEPTH_TOLERANCE for discs, kept for parity. */
#define DISC_TOLERANCE 1e-6
/* A ray this close to parallel to the disc never meets it. */
#define DISC_PARALLEL 1e-10

typedef struct disc {
  vec3 c, n; /* n: unit */
  double r2, hole2;
} disc;

static bool disc_intersect(const object *o, const ray *r, double tmin,
                           double tmax, hit *h) {
  const disc *d = o->shape;
  double nd = v3_dot(d->n, r->d);
  if (fabs(nd) < DISC_PARALLEL) return false;
  double t = v3_dot(d->n, v3_sub(d->c, r->o)) / nd;
  if (t <= fmax(tmin, DISC_TOLERANCE) || t >= tmax) return false;
  vec3 q = v3_sub(v3_madd(r->o, r->d, t), d->c);
  double q2 = v3_dot(q, q);
  if (q2 > d->r2 || q2 < d->hole2) return false;
  h->t = t;
  h->part = 0;
  return true;
}

static bool disc_inside(const object *o, vec3 p) {
  const disc *d = o->shape;
  return v3_dot(d->n, v3_sub(p, d->c)) < 0;
}

static vec3 disc_normal(const object *o, vec3 p, const hit *h) {
  (void)p, (void)h;
  return ((const disc *)o->shape)->n;
}

static bool disc_bounds(const object *o, bbox *b) {
  const disc *d = o->shape;
  double r = sqrt(d->r2);
  vec3 e = v3(r * sqrt(fmax(0, 1 - d->n.x * d->n.x)),
              r * sqrt(fmax(0, 1 - d->n.y * d->n.y)),
              r * sqrt(fmax(0, 1 - d->n.z * d->n.z)));
  b->lo = v3_sub(d->c, e);
  b->hi = v3_add(d->c, e);
  return true;
}

static bool disc_absorb(object *o, const xform *t) {
  (void)o, (void)t;
  return false;
}

static void *disc_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(disc));
}

const shape_ops disc_ops = {SHAPE_DISC,  disc_intersect, shape_hits_by_stepping,
                            disc_inside, disc_normal,    disc_bounds,
                            disc_absorb, disc_copy};

/* The caller has checked that normal is not the zero vector. */
object *disc_new(arena *a, vec3 centre, vec3 normal, double radius,
                 double hole) {
  disc *d = ARENA_NEW(a, disc);
  d->c = centre;
  d->n = v3_norm(normal);
  d->r2 = radius * radius;
  d->hole2 = hole * hole;
  return object_new(a, &disc_ops, d);
}
