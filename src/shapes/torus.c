/* torus { R, r [sturm] }: the points at distance r from the circle of
 * radius R about the y axis in the x-z plane,
 *   (x^2 + y^2 + z^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2),
 * a quartic along a ray.  Inside where (|P_xz| - R)^2 + y^2 <= r^2. */
#include <math.h>

#include "shapes/shape.h"
#include "shapes/solve.h"

/* Hits closer than this (world distance) to the ray origin are the
 * surface the ray starts on: POV-Ray's DEPTH_TOLERANCE for tori. */
#define TORUS_TOLERANCE 1e-4
/* Origin root removal (shape_solve): a root within about this distance
 * (object space) of the ray origin is the surface the ray leaves, as
 * POV-Ray's ROOT_TOLERANCE for tori. */
#define TORUS_ROOT_TOLERANCE 1e-4
/* Closer than this to the axis, the point on the core circle nearest a
 * point is undefined and the normal is taken from the centre (POV-Ray's
 * EPSILON in the same test); only a spindle torus (R < r) gets there. */
#define TORUS_AXIS 1e-10
/* The bounding test widens the torus's box by this fraction of its size,
 * so that rounding in the slab arithmetic never drops a grazing hit the
 * quartic would find. */
#define TORUS_BOUND_SLACK 1e-9

/* The default solver, chosen from bench/results/roots.txt (100,000
 * torus quartics per family): the closed form polished by Newton's
 * method (roots_quartic, which ROOTS_AUTO picks).  On the torus families
 * it is as accurate as Sturm sequences (largest error 4.4e-9 against
 * 6.4e-9 on rays that hit, 9.8e-13 against 7.8e-12 from far away once
 * the origin is moved, no root missed) at a quarter of the time (568 ns
 * against 2397 ns per solve), and on grazing rays it misses half as many
 * touching roots as Sturm (52 against 108).  The unpolished closed form
 * is 3.7 times faster still and as good on those families, but it loses
 * roots when their sizes are spread apart (27405 missed, error 3e3, on
 * random-spread), as a secondary ray starting just off the surface makes
 * them: that is what the polishing is for.  `sturm` selects the Sturm
 * solver, as in POV-Ray. */
#define TORUS_SOLVER ROOTS_AUTO

typedef struct torus {
  double R, r; /* major and minor radius, not negative */
  bool sturm;
} torus;

/* A conservative first test: does the ray (unit direction d) pass
 * through the slab |y| <= r and the cylinder |P_xz| <= R + r in front of
 * its origin?  The quartic is only built for rays that do. */
static bool may_hit(const torus *s, vec3 p, vec3 d) {
  double h = s->r * (1 + TORUS_BOUND_SLACK);
  double w = (s->R + s->r) * (1 + TORUS_BOUND_SLACK);
  double t0 = 0, t1 = HUGE_VAL;
  if (d.y != 0) {
    double a = (-h - p.y) / d.y, b = (h - p.y) / d.y;
    t0 = fmax(t0, fmin(a, b));
    t1 = fmin(t1, fmax(a, b));
  } else if (fabs(p.y) > h) {
    return false;
  }
  double a = d.x * d.x + d.z * d.z, b = p.x * d.x + p.z * d.z;
  double c = p.x * p.x + p.z * p.z - w * w;
  if (a > 0) {
    double disc = b * b - a * c;
    if (disc < 0) return false;
    double q = sqrt(disc);
    t0 = fmax(t0, (-b - q) / a);
    t1 = fmin(t1, (-b + q) / a);
  } else if (c > 0) {
    return false;
  }
  return t0 <= t1;
}

/* The quartic along the ray p + s d (d of unit length), coefficients from
 * the highest power: with k1 = |p|^2 - R^2 - r^2 and k2 = p.d,
 *   s^4 + 4 k2 s^3 + 2 (k1 + 2 (k2^2 + R^2 d_y^2)) s^2
 *       + 4 (k2 k1 + 2 R^2 p_y d_y) s + k1^2 + 4 R^2 (p_y^2 - r^2). */
static void quartic_along(const torus *s, vec3 p, vec3 d, double c[5]) {
  double R2 = s->R * s->R, r2 = s->r * s->r;
  double k1 = v3_dot(p, p) - R2 - r2, k2 = v3_dot(p, d);
  c[0] = 1;
  c[1] = 4 * k2;
  c[2] = 2 * (k1 + 2 * (k2 * k2 + R2 * d.y * d.y));
  c[3] = 4 * (k2 * k1 + 2 * R2 * p.y * d.y);
  c[4] = k1 * k1 + 4 * R2 * (p.y * p.y - r2);
}

/* The ray's hits, as world distances (any sign, unfiltered); returns how
 * many.  A ray origin far from the torus makes the quartic's
 * coefficients huge and its roots inaccurate (bench: the torus-far
 * family misses a fifth of its roots), so, as POV-Ray does, an origin
 * farther than R + 2r from the centre is first moved along the ray to
 * that distance, and the roots moved back. */
static int torus_roots(const torus *s, const ray *r, double t[4]) {
  double len = v3_len(r->d);
  vec3 d = v3_scale(r->d, 1 / len), p = r->o;
  if (!may_hit(s, p, d)) return 0;
  double sphere = s->R + 2 * s->r, dist2 = v3_dot(p, p), moved = 0;
  if (dist2 > sphere * sphere) {
    moved = sqrt(dist2) - sphere;
    p = v3_madd(p, d, moved);
  }
  double c[5];
  quartic_along(s, p, d, c);
  int n = shape_solve(c, 4, s->sturm ? ROOTS_STURM : TORUS_SOLVER,
                      TORUS_ROOT_TOLERANCE, 0, ROOTS_MAX_DISTANCE, t);
  for (int i = 0; i < n; i++) t[i] = (t[i] + moved) / len;
  return n;
}

static int torus_all_hits(const object *o, const ray *r, double tmin,
                          double tmax, hit *out, int max) {
  double t[4];
  int n = torus_roots(o->shape, r, t);
  hit cand[4];
  for (int i = 0; i < n; i++) cand[i] = (hit){.t = t[i], .part = 0};
  return shape_emit_hits(cand, n, fmax(tmin, TORUS_TOLERANCE),
                         fmin(tmax, ROOTS_MAX_DISTANCE), out, max);
}

static bool torus_intersect(const object *o, const ray *r, double tmin,
                            double tmax, hit *h) {
  hit first;
  if (torus_all_hits(o, r, tmin, tmax, &first, 1) != 1) return false;
  h->t = first.t;
  h->part = first.part;
  return true;
}

static bool torus_inside(const object *o, vec3 p) {
  const torus *s = o->shape;
  double w = sqrt(p.x * p.x + p.z * p.z) - s->R;
  return w * w + p.y * p.y <= s->r * s->r;
}

/* The gradient's direction: from the nearest point of the core circle. */
static vec3 torus_normal(const object *o, vec3 p, const hit *h) {
  (void)h;
  const torus *s = o->shape;
  double w = sqrt(p.x * p.x + p.z * p.z);
  if (w <= TORUS_AXIS) return p;
  return v3(p.x - s->R * p.x / w, p.y, p.z - s->R * p.z / w);
}

static bool torus_bounds(const object *o, bbox *b) {
  const torus *s = o->shape;
  double w = s->R + s->r;
  b->lo = v3(-w, -s->r, -w);
  b->hi = v3(w, s->r, w);
  return true;
}

static bool torus_absorb(object *o, const xform *t) {
  (void)o, (void)t;
  return false;
}

static void *torus_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(torus));
}

const shape_ops torus_ops = {SHAPE_TORUS,  torus_intersect, torus_all_hits,
                             torus_inside, torus_normal,    torus_bounds,
                             torus_absorb, torus_copy};

/* uv_mapping: u the angle about y from -x towards +z, v the angle about
 * the tube from its outer equator (0.5), over the top (0.75), as POV-Ray
 * 3.7 maps them (measured). */
static bool torus_uv(const object *o, vec3 p, const hit *h, double *u,
                     double *v) {
  (void)h;
  const torus *s = o->shape;
  double a = atan2(p.z, -p.x) / (2 * M_PI);
  *u = a < 0 ? a + 1 : a;
  *v = 0.5 + atan2(p.y, sqrt(p.x * p.x + p.z * p.z) - s->R) / (2 * M_PI);
  return true;
}

/* The ball that holds the tube: 0.52 of the box's area for a thin
 * torus. */
static void torus_sphere(const object *o, vec3 *centre, double *radius) {
  const torus *s = o->shape;
  *centre = v3(0, 0, 0);
  *radius = s->R + s->r;
}

const shape_extras torus_extras = {.uv = torus_uv, .sphere = torus_sphere};

object *torus_new(arena *a, double major, double minor) {
  torus *s = ARENA_NEW(a, torus);
  s->R = fabs(major);
  s->r = fabs(minor);
  return object_new(a, &torus_ops, s);
}

bool torus_set_sturm(object *o, bool on) {
  if (o->ops != &torus_ops) return false;
  ((torus *)o->shape)->sturm = on;
  return true;
}
