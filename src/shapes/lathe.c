/* lathe { [SPLINE] n, <r, y>... [sturm] }: a curve in the (r, y) plane,
 * its segments built from the points as POV-Ray builds them
 * (shapes/spline.h), turned about the y axis.  A ray o + t d meets the
 * segment (R(s), Y(s)) where (o.x + t d.x)^2 + (o.z + t d.z)^2 = R(s)^2
 * and o.y + t d.y = Y(s): eliminating t leaves a polynomial in s of twice
 * the spline's degree (2, 4 or 6), solved on [0, 1]; a level ray fixes s
 * by Y(s) = o.y and t by a quadratic. */
#include <math.h>
#include <stdlib.h>

#include "math/roots.h"
#include "shapes/shape.h"
#include "shapes/spline.h"

/* POV-Ray's DEPTH_TOLERANCE for lathes. */
#define LATHE_TOLERANCE 1e-4
/* A ray with |d.y| below this (relative to |d|) is taken as level, as
 * POV-Ray does with its EPSILON. */
#define LATHE_LEVEL 1e-10
/* A point this close to the axis has no azimuth: its normal is taken
 * along the axis instead of dividing by its distance from it. */
#define LATHE_ON_AXIS 1e-12

typedef struct lathe {
  uint32_t n;
  curve *cv; /* coordinate 0: r, 1: y */
  double r_max, y_lo, y_hi;
  bool sturm;
} lathe;

/* p = q * r for polynomials given highest power first (degrees dq, dr). */
static void poly_mul(const double *q, int dq, const double *r, int dr,
                     double *p) {
  for (int i = 0; i <= dq + dr; i++) p[i] = 0;
  for (int i = 0; i <= dq; i++)
    for (int j = 0; j <= dr; j++) p[i + j] += q[i] * r[j];
}

/* The roots s in [0, 1] of segment c's equation for the ray. */
static int segment_roots(const lathe *l, const curve *c, const ray *r,
                         double *s) {
  double R[4] = {c->a[0], c->b[0], c->c[0], c->d[0]};
  double u[4] = {c->a[1], c->b[1], c->c[1], c->d[1] - r->o.y};
  double dy = r->d.y, rr = r->d.x * r->d.x + r->d.z * r->d.z;
  double m = r->d.x * r->o.x + r->d.z * r->o.z;
  double o2 = r->o.x * r->o.x + r->o.z * r->o.z;
  /* u^2 rr + 2 u dy m + dy^2 (o2 - R^2) = 0, from t = u / dy */
  double uu[7], RR[7], p[7];
  poly_mul(u, 3, u, 3, uu);
  poly_mul(R, 3, R, 3, RR);
  for (int i = 0; i < 7; i++) p[i] = uu[i] * rr - RR[i] * dy * dy;
  for (int i = 0; i < 4; i++) p[3 + i] += 2 * u[i] * dy * m;
  p[6] += dy * dy * o2;
  /* the degree of the spline, doubled: leading zeros are dropped */
  int lead = 0;
  while (lead < 6 && p[lead] == 0) lead++;
  return roots_solve(p + lead, 6 - lead, l->sturm ? ROOTS_STURM : ROOTS_AUTO, 0,
                     1, s);
}

static int crossings(const object *o, const ray *r, double lo, double hi,
                     hit *out, int max) {
  const lathe *l = o->shape;
  int n = 0;
  lo = fmax(lo, LATHE_TOLERANCE);
  double len = v3_len(r->d);
  bool level = fabs(r->d.y) <= LATHE_LEVEL * len;
  for (uint32_t i = 0; i < l->n; i++) {
    const curve *c = &l->cv[i];
    double s[7];
    int m;
    if (!level) {
      m = segment_roots(l, c, r, s);
    } else {
      double k[4] = {c->a[1], c->b[1], c->c[1], c->d[1] - r->o.y}, t3[3];
      int m3 = roots_cubic(k, t3);
      m = 0;
      for (int j = 0; j < m3; j++)
        if (t3[j] >= 0 && t3[j] <= 1) s[m++] = t3[j];
    }
    for (int j = 0; j < m; j++) {
      if (!level) {
        double t = (curve_at(c, 1, s[j]) - r->o.y) / r->d.y;
        if (t > lo && t < hi && n < max)
          out[n++] = (hit){.t = t, .obj = o, .part = (int)i};
        continue;
      }
      /* level: the circle of radius R(s) at this height */
      double rad = curve_at(c, 0, s[j]), t2[2];
      double a = r->d.x * r->d.x + r->d.z * r->d.z;
      double b = 2 * (r->d.x * r->o.x + r->d.z * r->o.z);
      double cc = r->o.x * r->o.x + r->o.z * r->o.z - rad * rad;
      int k = roots_quadratic(a, b, cc, t2);
      for (int q = 0; q < k; q++)
        if (t2[q] > lo && t2[q] < hi && n < max)
          out[n++] = (hit){.t = t2[q], .obj = o, .part = (int)i};
    }
  }
  return n;
}

static bool lathe_intersect(const object *o, const ray *r, double tmin,
                            double tmax, hit *h) {
  return shape_nearest_crossing(crossings, o, r, tmin, tmax, h);
}

static int lathe_all_hits(const object *o, const ray *r, double tmin,
                          double tmax, hit *out, int max) {
  return shape_sorted_crossings(crossings, o, r, tmin, tmax, out, max);
}

/* Even-odd rule in the (r, y) plane, as POV-Ray counts: the segments'
 * points at height y whose radius is at least the point's. */
static bool outline_inside(const lathe *l, double rho, double y) {
  if (y < l->y_lo || y > l->y_hi || rho > l->r_max) return false;
  int crossings = 0;
  for (uint32_t i = 0; i < l->n; i++) {
    const curve *c = &l->cv[i];
    double k[4] = {c->a[1], c->b[1], c->c[1], c->d[1] - y}, s[3];
    int m = roots_cubic(k, s);
    for (int j = 0; j < m; j++)
      if (s[j] >= 0 && s[j] <= 1 && curve_at(c, 0, s[j]) >= rho) crossings++;
  }
  return crossings & 1;
}

static bool lathe_inside(const object *o, vec3 p) {
  return outline_inside(o->shape, sqrt(p.x * p.x + p.z * p.z), p.y);
}

/* The segment's parameter at the point: the root of Y(s) = y whose
 * radius is nearest the point's. */
static double param_at(const curve *c, double rho, double y) {
  double k[4] = {c->a[1], c->b[1], c->c[1], c->d[1] - y}, s[3];
  int m = roots_cubic(k, s);
  double best = 0.5, best_d = HUGE_VAL;
  for (int j = 0; j < m; j++) {
    double sj = fmin(1, fmax(0, s[j]));
    double d = fabs(curve_at(c, 0, sj) - rho);
    if (d < best_d) best_d = d, best = sj;
  }
  return best;
}

static vec3 lathe_normal(const object *o, vec3 p, const hit *h) {
  const lathe *l = o->shape;
  const curve *c = &l->cv[h->part];
  double rho = sqrt(p.x * p.x + p.z * p.z);
  double s = param_at(c, rho, p.y);
  double dr = curve_slope(c, 0, s), dy = curve_slope(c, 1, s);
  double k = c->flip ? -1 : 1;
  if (rho < LATHE_ON_AXIS) return v3(0, k * -dr, 0);
  /* (dy, -dr) in the (r, y) plane, turned to the point's azimuth */
  return v3(k * dy * p.x / rho, -k * dr, k * dy * p.z / rho);
}

static bool lathe_bounds(const object *o, bbox *b) {
  const lathe *l = o->shape;
  b->lo = v3(-l->r_max, l->y_lo, -l->r_max);
  b->hi = v3(l->r_max, l->y_hi, l->r_max);
  return true;
}

static bool lathe_absorb(object *o, const xform *t) {
  (void)o, (void)t;
  return false;
}

static void *lathe_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(lathe));
}

const shape_ops lathe_ops = {SHAPE_LATHE,  lathe_intersect, lathe_all_hits,
                             lathe_inside, lathe_normal,    lathe_bounds,
                             lathe_absorb, lathe_copy};

bool lathe_set_sturm(object *o, bool on) {
  if (o->ops != &lathe_ops) return false;
  ((lathe *)o->shape)->sturm = on;
  return true;
}

object *lathe_new(arena *a, spline_kind kind, const double *ry,
                  uint32_t n_points) {
  uint32_t n_seg;
  switch (kind) {
  case SPLINE_LINEAR: n_seg = n_points >= 2 ? n_points - 1 : 0; break;
  case SPLINE_QUADRATIC: n_seg = n_points >= 3 ? n_points - 2 : 0; break;
  case SPLINE_CUBIC: n_seg = n_points >= 4 ? n_points - 3 : 0; break;
  default: n_seg = n_points % 4 == 0 ? n_points / 4 : 0; break;
  }
  if (n_seg == 0) return NULL;
  lathe *l = ARENA_NEW(a, lathe);
  l->cv = ARENA_ARRAY(a, curve, n_seg);
  l->y_lo = HUGE_VAL, l->y_hi = -HUGE_VAL;
  for (uint32_t i = 0; i < n_seg; i++) {
    uint32_t at = kind == SPLINE_BEZIER ? 4 * i : i;
    curve c = spline_segment(kind, ry + 2 * at);
    double lo, hi;
    curve_range(&c, 0, &lo, &hi);
    l->r_max = fmax(l->r_max, fmax(fabs(lo), fabs(hi)));
    curve_range(&c, 1, &lo, &hi);
    l->y_lo = fmin(l->y_lo, lo), l->y_hi = fmax(l->y_hi, hi);
    l->cv[l->n++] = c;
  }
  /* each segment's normal faces out of the solid: the point just off its
     middle along the normal is outside */
  double eps = OUTLINE_SIDE_PROBE * fmax(l->r_max, l->y_hi - l->y_lo);
  for (uint32_t i = 0; i < l->n; i++) {
    curve *c = &l->cv[i];
    double dr = curve_slope(c, 0, 0.5), dy = curve_slope(c, 1, 0.5);
    double len = sqrt(dr * dr + dy * dy);
    if (len == 0) continue;
    double rm = curve_at(c, 0, 0.5) + eps * dy / len;
    double ym = curve_at(c, 1, 0.5) - eps * dr / len;
    c->flip = outline_inside(l, fabs(rm), ym);
  }
  return object_new(a, &lathe_ops, l);
}
