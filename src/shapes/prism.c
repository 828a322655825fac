/* prism { [SPLINE] [linear_sweep | conic_sweep] y1, y2, n, points }:
 * closed outlines in the x-z plane (several sub-outlines, holes by the
 * even-odd rule) swept along y from y1 to y2, either straight (linear) or
 * from the apex at the origin (conic: the outline at height y is scaled
 * by y).  The outline is made of segments P(s) = A s^3 + B s^2 + C s + D,
 * s in [0, 1], built from the points as POV-Ray does for each spline
 * (POVRAY-PARITY.md, prism); straight segments (linear_spline) are kept
 * apart and met without a polynomial.  A ray meets a curved wall where a
 * cubic in s vanishes: for a linear sweep the ray's x-z line crosses the
 * curve, for a conic one the plane through the apex and the ray contains
 * the direction (X(s), 1, Z(s)).  `open` takes the caps away. */
#include <math.h>
#include <stdlib.h>

#include "math/roots.h"
#include "shapes/shape.h"
#include "shapes/spline.h"

/* POV-Ray's DEPTH_TOLERANCE for prisms. */
#define PRISM_TOLERANCE 1e-4
/* A ray this close to parallel to a wall or cap never meets it. */
#define PRISM_PARALLEL 1e-10
/* Newton's search for a curve's parameter nearest a point stops when a
 * step moves the parameter (in [0, 1]) less than this: far below any
 * visible distance, a little above rounding. */
#define PRISM_PARAM_STEP 1e-14
/* Two spline points this close in x and in z are the same point, which
 * closes a sub-prism (POV-Ray's closing test). */
#define PRISM_SAME_POINT 1e-10

typedef struct edge {
  double ax, az, ex, ez; /* start and run (end - start) in the x-z plane */
  double nx, nz;         /* outward normal in the x-z plane (unit) */
} edge;

/* Curved segments (shapes/spline.h): x is coordinate 0, z 1; flip: the
 * normal (z', -x') points into the outline. */

typedef struct prism {
  double y1, y2; /* y1 < y2 */
  bool conic, open;
  uint32_t n;
  edge *e;
  uint32_t n_curves;
  curve *cv;
  double lo_x, lo_z, hi_x, hi_z; /* the outline's bounds */
} prism;

/* The roots s in [0, 1] of k3 s^3 + k2 s^2 + k1 s + k0. */
static int roots_01(double k3, double k2, double k1, double k0, double s[3]) {
  double c[4] = {k3, k2, k1, k0}, t[3];
  int n = roots_cubic(c, t), m = 0;
  for (int i = 0; i < n; i++)
    if (t[i] >= 0 && t[i] <= 1) s[m++] = t[i];
  return m;
}

/* Even-odd rule: does a ray from (x, z) towards +x cross the outline an
 * odd number of times? */
static bool outline_inside(const prism *p, double x, double z) {
  bool in = false;
  for (uint32_t i = 0; i < p->n; i++) {
    const edge *e = &p->e[i];
    double z0 = e->az, z1 = e->az + e->ez;
    if ((z0 > z) == (z1 > z)) continue;
    double s = (z - z0) / e->ez;
    if (e->ax + s * e->ex > x) in = !in;
  }
  for (uint32_t i = 0; i < p->n_curves; i++) {
    const curve *c = &p->cv[i];
    double s[3];
    int n = roots_01(c->a[1], c->b[1], c->c[1], c->d[1] - z, s);
    /* half-open in s, so that a joint between segments counts once */
    for (int k = 0; k < n; k++)
      if (s[k] < 1 && curve_at(c, 0, s[k]) > x) in = !in;
  }
  return in;
}

/* The outline point a point of the solid corresponds to: itself for a
 * linear sweep, scaled back to height 1 for a conic one. */
static bool to_outline(const prism *p, vec3 q, double *x, double *z) {
  if (!p->conic) {
    *x = q.x, *z = q.z;
    return true;
  }
  if (fabs(q.y) < PRISM_PARALLEL) return false;
  *x = q.x / q.y, *z = q.z / q.y;
  return true;
}

/* The crossings of the wall swept by curve i, added to out[n..max). */
static int curve_crossings(const object *o, uint32_t i, const ray *r, double lo,
                           double hi, hit *out, int n, int max) {
  const prism *p = o->shape;
  const curve *c = &p->cv[i];
  double s[3], k[4];
  if (!p->conic) {
    /* the ray's x-z line: d.x (z(s) - o.z) - d.z (x(s) - o.x) = 0 */
    if (fabs(r->d.x) < PRISM_PARALLEL && fabs(r->d.z) < PRISM_PARALLEL)
      return n;
    k[0] = r->d.x * c->a[1] - r->d.z * c->a[0];
    k[1] = r->d.x * c->b[1] - r->d.z * c->b[0];
    k[2] = r->d.x * c->c[1] - r->d.z * c->c[0];
    k[3] = r->d.x * (c->d[1] - r->o.z) - r->d.z * (c->d[0] - r->o.x);
  } else {
    /* the plane through the apex and the ray, normal o x d, holds the
       direction (x(s), 1, z(s)) of the wall's line through s */
    vec3 m = v3_cross(r->o, r->d);
    k[0] = m.x * c->a[0] + m.z * c->a[1];
    k[1] = m.x * c->b[0] + m.z * c->b[1];
    k[2] = m.x * c->c[0] + m.z * c->c[1];
    k[3] = m.x * c->d[0] + m.y + m.z * c->d[1];
  }
  int m = roots_01(k[0], k[1], k[2], k[3], s);
  for (int j = 0; j < m; j++) {
    double x = curve_at(c, 0, s[j]), z = curve_at(c, 1, s[j]), t;
    if (!p->conic) {
      t = fabs(r->d.x) > fabs(r->d.z) ? (x - r->o.x) / r->d.x
                                      : (z - r->o.z) / r->d.z;
    } else {
      /* o + t d = y (x, 1, z): from the better conditioned component */
      double den_x = r->d.x - r->d.y * x, den_z = r->d.z - r->d.y * z;
      if (fabs(den_x) < PRISM_PARALLEL && fabs(den_z) < PRISM_PARALLEL)
        continue;
      t = fabs(den_x) > fabs(den_z) ? (r->o.y * x - r->o.x) / den_x
                                    : (r->o.y * z - r->o.z) / den_z;
    }
    if (t <= lo || t >= hi) continue;
    double y = r->o.y + t * r->d.y;
    if (y < p->y1 || y > p->y2) continue;
    if (n < max) out[n++] = (hit){.t = t, .obj = o, .part = (int)(p->n + i)};
  }
  return n;
}

/* Every surface crossing in (lo, hi), at most max of them, unsorted. */
static int crossings(const object *o, const ray *r, double lo, double hi,
                     hit *out, int max) {
  const prism *p = o->shape;
  int n = 0;
  lo = fmax(lo, PRISM_TOLERANCE);
  /* the caps */
  for (int c = 0; c < 2 && !p->open; c++) {
    double h = c ? p->y2 : p->y1;
    if (fabs(r->d.y) < PRISM_PARALLEL) break;
    double t = (h - r->o.y) / r->d.y;
    if (t <= lo || t >= hi) continue;
    double x, z;
    vec3 q = v3_madd(r->o, r->d, t);
    q.y = h;
    if (!to_outline(p, q, &x, &z) || !outline_inside(p, x, z)) continue;
    if (n < max) out[n++] = (hit){.t = t, .obj = o, .part = -1 - c};
  }
  /* the walls */
  for (uint32_t i = 0; i < p->n; i++) {
    const edge *e = &p->e[i];
    double t, s;
    if (!p->conic) {
      /* o + t d meets a + s e in the x-z plane */
      double den = r->d.x * e->ez - r->d.z * e->ex;
      if (fabs(den) < PRISM_PARALLEL) continue;
      double wx = e->ax - r->o.x, wz = e->az - r->o.z;
      t = (wx * e->ez - wz * e->ex) / den;
      s = (wx * r->d.z - wz * r->d.x) / den;
    } else {
      /* the wall is the plane through the apex and the edge at y = 1 */
      vec3 a = v3(e->ax, 1, e->az), b = v3(e->ax + e->ex, 1, e->az + e->ez);
      vec3 nrm = v3_cross(a, b);
      double den = v3_dot(nrm, r->d);
      if (fabs(den) < PRISM_PARALLEL) continue;
      t = -v3_dot(nrm, r->o) / den;
      vec3 q = v3_madd(r->o, r->d, t);
      if (fabs(q.y) < PRISM_PARALLEL) continue;
      double ux = q.x / q.y - e->ax, uz = q.z / q.y - e->az;
      s = (ux * e->ex + uz * e->ez) / (e->ex * e->ex + e->ez * e->ez);
    }
    if (t <= lo || t >= hi || s < 0 || s > 1) continue;
    double y = r->o.y + t * r->d.y;
    if (y < p->y1 || y > p->y2) continue;
    if (n < max) out[n++] = (hit){.t = t, .obj = o, .part = (int)i};
  }
  for (uint32_t i = 0; i < p->n_curves; i++)
    n = curve_crossings(o, i, r, lo, hi, out, n, max);
  return n;
}

static bool prism_intersect(const object *o, const ray *r, double tmin,
                            double tmax, hit *h) {
  return shape_nearest_crossing(crossings, o, r, tmin, tmax, h);
}

static int prism_all_hits(const object *o, const ray *r, double tmin,
                          double tmax, hit *out, int max) {
  return shape_sorted_crossings(crossings, o, r, tmin, tmax, out, max);
}

static bool prism_inside(const object *o, vec3 q) {
  const prism *p = o->shape;
  double x, z;
  if (q.y < p->y1 || q.y > p->y2) return false;
  return to_outline(p, q, &x, &z) && outline_inside(p, x, z);
}

/* The curve's parameter nearest the outline point (x, z): the best of a
 * few samples, refined by Newton's method on (P(s) - u) . P'(s) = 0. */
static double nearest_s(const curve *c, double x, double z) {
  double best = 0, best_d = HUGE_VAL;
  for (int i = 0; i <= 16; i++) {
    double s = i / 16.0;
    double dx = curve_at(c, 0, s) - x, dz = curve_at(c, 1, s) - z;
    if (dx * dx + dz * dz < best_d) best_d = dx * dx + dz * dz, best = s;
  }
  double s = best;
  for (int it = 0; it < 12; it++) {
    double ex = curve_at(c, 0, s) - x, ez = curve_at(c, 1, s) - z;
    double tx = curve_slope(c, 0, s), tz = curve_slope(c, 1, s);
    double ax = 6 * c->a[0] * s + 2 * c->b[0],
           az = 6 * c->a[1] * s + 2 * c->b[1];
    double g = ex * tx + ez * tz, dg = tx * tx + tz * tz + ex * ax + ez * az;
    if (dg == 0) break;
    double next = fmin(1, fmax(0, s - g / dg));
    if (fabs(next - s) < PRISM_PARAM_STEP) break;
    s = next;
  }
  return s;
}

static vec3 curve_normal(const prism *p, uint32_t i, vec3 q) {
  const curve *c = &p->cv[i];
  double x, z;
  if (!to_outline(p, q, &x, &z)) return v3(0, 1, 0);
  double s = nearest_s(c, x, z);
  double tx = curve_slope(c, 0, s), tz = curve_slope(c, 1, s);
  double k = c->flip ? -1 : 1;
  if (!p->conic) return v3(k * tz, 0, -k * tx);
  /* the wall y (x(s), 1, z(s)): (x, 1, z) x (x', 0, z') */
  double cx = curve_at(c, 0, s), cz = curve_at(c, 1, s);
  return v3(k * tz, k * (cz * tx - cx * tz), -k * tx);
}

static vec3 prism_normal(const object *o, vec3 q, const hit *h) {
  const prism *p = o->shape;
  if (h->part == -1) return v3(0, -1, 0);
  if (h->part == -2) return v3(0, 1, 0);
  if ((uint32_t)h->part >= p->n) return curve_normal(p, h->part - p->n, q);
  const edge *e = &p->e[h->part];
  if (!p->conic) return v3(e->nx, 0, e->nz);
  /* conic: across the wall's plane, facing as the outline's normal */
  (void)q;
  vec3 a = v3(e->ax, 1, e->az), b = v3(e->ax + e->ex, 1, e->az + e->ez);
  vec3 nrm = v3_cross(a, b);
  return nrm.x * e->nx + nrm.z * e->nz < 0 ? v3_neg(nrm) : nrm;
}

static bool prism_bounds(const object *o, bbox *b) {
  const prism *p = o->shape;
  if (!p->conic) {
    b->lo = v3(p->lo_x, p->y1, p->lo_z);
    b->hi = v3(p->hi_x, p->y2, p->hi_z);
    return true;
  }
  /* the outline scaled by every height in [y1, y2]: its extremes are at
     the two ends */
  double xs[4] = {p->lo_x * p->y1, p->hi_x * p->y1, p->lo_x * p->y2,
                  p->hi_x * p->y2};
  double zs[4] = {p->lo_z * p->y1, p->hi_z * p->y1, p->lo_z * p->y2,
                  p->hi_z * p->y2};
  b->lo = v3(xs[0], p->y1, zs[0]);
  b->hi = b->lo;
  for (int i = 1; i < 4; i++) {
    b->lo.x = fmin(b->lo.x, xs[i]), b->hi.x = fmax(b->hi.x, xs[i]);
    b->lo.z = fmin(b->lo.z, zs[i]), b->hi.z = fmax(b->hi.z, zs[i]);
  }
  b->hi.y = p->y2;
  return true;
}

static bool prism_absorb(object *o, const xform *t) {
  (void)o, (void)t;
  return false;
}

static void *prism_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(prism));
}

const shape_ops prism_ops = {SHAPE_PRISM,  prism_intersect, prism_all_hits,
                             prism_inside, prism_normal,    prism_bounds,
                             prism_absorb, prism_copy};

bool prism_set_open(object *o) {
  if (o->ops != &prism_ops) return false;
  ((prism *)o->shape)->open = true;
  return true;
}

/* Turns each edge's and curve's normal outward: the point just off the
 * middle of the segment along the normal must be outside the outline. */
static void orient_segments(prism *p) {
  double size = fmax(p->hi_x - p->lo_x, p->hi_z - p->lo_z);
  double eps = OUTLINE_SIDE_PROBE * (size > 0 ? size : 1);
  for (uint32_t i = 0; i < p->n; i++) {
    edge *e = &p->e[i];
    double len = sqrt(e->ex * e->ex + e->ez * e->ez);
    e->nx = e->ez / len, e->nz = -e->ex / len;
    double mx = e->ax + e->ex / 2, mz = e->az + e->ez / 2;
    if (outline_inside(p, mx + eps * e->nx, mz + eps * e->nz))
      e->nx = -e->nx, e->nz = -e->nz;
  }
  for (uint32_t i = 0; i < p->n_curves; i++) {
    curve *c = &p->cv[i];
    double tx = curve_slope(c, 0, 0.5), tz = curve_slope(c, 1, 0.5);
    double len = sqrt(tx * tx + tz * tz);
    if (len == 0) continue;
    double mx = curve_at(c, 0, 0.5), mz = curve_at(c, 1, 0.5);
    c->flip = outline_inside(p, mx + eps * tz / len, mz - eps * tx / len);
  }
}

/* Widens the outline's bounds to a curve. */
static void bound_curve(prism *p, const curve *c) {
  double lo, hi;
  curve_range(c, 0, &lo, &hi);
  p->lo_x = fmin(p->lo_x, lo), p->hi_x = fmax(p->hi_x, hi);
  curve_range(c, 1, &lo, &hi);
  p->lo_z = fmin(p->lo_z, lo), p->hi_z = fmax(p->hi_z, hi);
}

/* POV-Ray's closing test: the same point to PRISM_SAME_POINT. */
static bool same_point(const double *xz, uint32_t i, uint32_t j) {
  return fabs(xz[2 * i] - xz[2 * j]) < PRISM_SAME_POINT &&
         fabs(xz[2 * i + 1] - xz[2 * j + 1]) < PRISM_SAME_POINT;
}

/* The curved segments of the spline through the points (POV-Ray's
 * rules, POVRAY-PARITY.md): quadratic and cubic segments run from point
 * i + 1 to i + 2 with points i (and i + 3) as controls, a sub-outline
 * ending where its first point (the second given) comes back; bezier
 * segments take four points each.  False when the points run out. */
static bool build_curves(arena *a, prism *p, spline_kind kind, const double *xz,
                         uint32_t n) {
  /* POV-Ray refuses a bezier outline whose points are not whole segments */
  if (kind == SPLINE_BEZIER && n % 4 != 0) return false;
  p->cv = ARENA_ARRAY(a, curve, n);
  uint32_t first = 1;
  for (uint32_t i = 0; i + 1 < n; i++) {
    uint32_t i2 = i + 2;
    if (i + (uint32_t)spline_reach(kind) >= n) return false;
    p->cv[p->n_curves++] = spline_segment(kind, xz + 2 * i);
    if (kind == SPLINE_BEZIER) {
      i += 3;
    } else if (same_point(xz, i2, first)) {
      i += kind == SPLINE_QUADRATIC ? 2 : 3;
      first = i + 2;
    }
  }
  return true;
}

object *prism_new(arena *a, double y1, double y2, bool conic, spline_kind kind,
                  const double *xz, uint32_t n_points, bool *unclosed) {
  prism *p = ARENA_NEW(a, prism);
  p->y1 = fmin(y1, y2);
  p->y2 = fmax(y1, y2);
  p->conic = conic;
  *unclosed = false;
  p->lo_x = p->hi_x = xz[0];
  p->lo_z = p->hi_z = xz[1];
  if (kind != SPLINE_LINEAR) {
    if (!build_curves(a, p, kind, xz, n_points)) return NULL;
    p->lo_x = p->hi_x = p->cv[0].d[0];
    p->lo_z = p->hi_z = p->cv[0].d[1];
    for (uint32_t i = 0; i < p->n_curves; i++) bound_curve(p, &p->cv[i]);
    orient_segments(p);
    return object_new(a, &prism_ops, p);
  }
  p->e = ARENA_ARRAY(a, edge, n_points + 1);
  for (uint32_t i = 1; i < n_points; i++) {
    p->lo_x = fmin(p->lo_x, xz[2 * i]), p->hi_x = fmax(p->hi_x, xz[2 * i]);
    p->lo_z = fmin(p->lo_z, xz[2 * i + 1]);
    p->hi_z = fmax(p->hi_z, xz[2 * i + 1]);
  }
  /* sub-polygons: each ends at the point that repeats its first; the
     next starts at the point after that */
  uint32_t first = 0;
  for (uint32_t i = first + 1; i < n_points; i++) {
    double x0 = xz[2 * i - 2], z0 = xz[2 * i - 1];
    double x1 = xz[2 * i], z1 = xz[2 * i + 1];
    if (x1 != x0 || z1 != z0)
      p->e[p->n++] = (edge){x0, z0, x1 - x0, z1 - z0, 0, 0};
    if (i > first + 1 && same_point(xz, i, first)) {
      first = i + 1;
      i++; /* no edge from the closing point to the next start */
    }
  }
  /* POV-Ray closes the last one when it is left open, and says so */
  *unclosed = first < n_points;
  if (*unclosed && n_points - first >= 2) {
    double x0 = xz[2 * (n_points - 1)], z0 = xz[2 * (n_points - 1) + 1];
    double x1 = xz[2 * first], z1 = xz[2 * first + 1];
    p->e[p->n++] = (edge){x0, z0, x1 - x0, z1 - z0, 0, 0};
  }
  orient_segments(p);
  return object_new(a, &prism_ops, p);
}
