/* ovus { bottom_radius, top_radius }: an egg about the y axis.  A bottom
 * sphere (centre 0, radius Rb) and a top sphere (centre (0, Rb, 0),
 * radius Rt) are joined by a band of a spindle torus whose tube radius
 * Rc is twice the larger radius: the inner part ("lemon") of the torus
 * with core circle radius H at height V, between the heights where it
 * meets the spheres tangentially.  Shape and numbers as POV-Ray 3.7
 * defines them (its Parse_Ovus and Ovus); the evaluator turns an ovus
 * whose top radius is at least twice the bottom one into a sphere, as
 * POV-Ray does. */
#include <math.h>

#include "shapes/shape.h"
#include "shapes/solve.h"

/* Hits closer than this to the ray origin (object space, along the unit
 * direction) are dropped: POV-Ray uses EPSILON here, not the depth
 * tolerance it declares, and the tracer's own minimum depth does the
 * rest. */
#define OVUS_TOLERANCE 1e-10
/* A sphere's chord shorter than this (squared) is no hit, and the ray
 * must approach a sphere's centre by more than it: POV-Ray's EPSILON. */
#define OVUS_CHORD 1e-10
/* Origin root removal for the band's quartic, and how close (squared
 * distance to the tube's circle) a root of the whole torus must be to
 * the lemon to count as a hit on it: POV-Ray's ROOT_TOLERANCE. */
#define OVUS_ROOT_TOLERANCE 1e-4
/* A ray origin far from the ovus makes both the spheres' hits (half
 * chords from differences of squares of the distance) and the band's
 * quartic lose their digits: from 10,000 units POV-Ray, which does not
 * do this, loses the band altogether.  So, as for the torus, an origin
 * farther than OVUS_REACH times the ovus's size from its centre is first
 * moved along the ray to that distance, and the hits moved back (see
 * ovus_all_hits). */
#define OVUS_REACH 2
/* The band's default solver: a spindle torus's quartic, so the torus's
 * choice from bench/results/roots.txt holds (see TORUS_SOLVER in
 * torus.c): the closed form polished by Newton's method, as accurate as
 * Sturm sequences on the torus families at a quarter of the time (the
 * origin is moved near the ovus first, as the torus's is). */
#define OVUS_SOLVER ROOTS_AUTO

typedef struct ovus {
  double rb, rt; /* bottom and top radius */
  double rc;     /* tube radius of the band */
  double h, v;   /* the band's core circle: radius h at height v */
  double lo, hi; /* the band lies between these heights */
  bool sturm;
} ovus;

enum { OVUS_BOTTOM, OVUS_TOP, OVUS_BAND };

/* The two hits of the sphere (centre (0, cy, 0), radius rad) along
 * p + s d, as POV-Ray computes them; false when the ray passes outside
 * or, from outside, moves away. */
static bool sphere_pair(vec3 p, vec3 d, double cy, double rad, double s[2]) {
  vec3 oc = v3(-p.x, cy - p.y, -p.z);
  double oc2 = v3_dot(oc, oc), closest = v3_dot(oc, d);
  if (!(oc2 < rad * rad || closest > OVUS_CHORD)) return false;
  double half2 = rad * rad - oc2 + closest * closest;
  if (!(half2 > OVUS_CHORD)) return false;
  double half = sqrt(half2);
  s[0] = closest - half, s[1] = closest + half;
  return true;
}

typedef struct ovus_hits {
  int n;
  double s[8];
  int part[8];
} ovus_hits;

static void add(ovus_hits *q, double s, int part) {
  q->s[q->n] = s;
  q->part[q->n++] = part;
}

/* The band: roots of the whole spindle torus that lie on its lemon,
 * between the band's heights, solved by OVUS_SOLVER unless sturm is
 * given. */
static void band_hits(const ovus *o, vec3 p, vec3 d, ovus_hits *q) {
  vec3 pc = v3(p.x, p.y - o->v, p.z);
  double R2 = o->h * o->h, r2 = o->rc * o->rc;
  double k1 = v3_dot(pc, pc) - R2 - r2, k2 = v3_dot(pc, d);
  double c[5] = {1, 4 * k2, 2 * (k1 + 2 * (k2 * k2 + R2 * d.y * d.y)),
                 4 * (k2 * k1 + 2 * R2 * pc.y * d.y),
                 k1 * k1 + 4 * R2 * (pc.y * pc.y - r2)};
  double t[4];
  int n = shape_solve(c, 4, o->sturm ? ROOTS_STURM : OVUS_SOLVER,
                      OVUS_ROOT_TOLERANCE, 0, ROOTS_MAX_DISTANCE, t);
  for (int i = 0; i < n && q->n < 8; i++) {
    vec3 x = v3_madd(p, d, t[i]);
    if (!(x.y > o->lo && x.y < o->hi)) continue;
    double w = sqrt(x.x * x.x + x.z * x.z) + o->h, dy = x.y - o->v;
    if (fabs(w * w + dy * dy - r2) < OVUS_ROOT_TOLERANCE)
      add(q, t[i], OVUS_BAND);
  }
}

/* Every candidate hit along p + s d (d of unit length), in object units:
 * the bottom sphere below the band, the top sphere above it, the band;
 * when both hits of a sphere lie on its own part, nothing else can be
 * hit and POV-Ray looks no further. */
static void ovus_candidates(const ovus *o, vec3 p, vec3 d, ovus_hits *q) {
  double s[2];
  int own = 0;
  q->n = 0;
  if (sphere_pair(p, d, 0, o->rb, s))
    for (int i = 0; i < 2; i++)
      if (p.y + s[i] * d.y < o->lo) add(q, s[i], OVUS_BOTTOM), own++;
  if (own > 1) return;
  if (sphere_pair(p, d, o->rb, o->rt, s))
    for (int i = 0; i < 2; i++)
      if (p.y + s[i] * d.y > o->hi) add(q, s[i], OVUS_TOP), own++;
  if (own > 1) return;
  band_hits(o, p, d, q);
}

static int ovus_all_hits(const object *o, const ray *r, double tmin,
                         double tmax, hit *out, int max) {
  const ovus *s = o->shape;
  double len = v3_len(r->d), moved = 0;
  vec3 d = v3_scale(r->d, 1 / len), p = r->o;
  double size = OVUS_REACH * (s->rb + s->rt + s->rc), dist2 = v3_dot(p, p);
  if (dist2 > size * size) {
    moved = sqrt(dist2) - size;
    p = v3_madd(p, d, moved);
  }
  ovus_hits q;
  ovus_candidates(s, p, d, &q);
  hit cand[8];
  int m = 0;
  for (int i = 0; i < q.n; i++)
    if (q.s[i] + moved > OVUS_TOLERANCE)
      cand[m++] = (hit){.t = (q.s[i] + moved) / len, .part = q.part[i]};
  return shape_emit_hits(cand, m, tmin, tmax, out, max);
}

static bool ovus_intersect(const object *o, const ray *r, double tmin,
                           double tmax, hit *h) {
  hit first;
  if (ovus_all_hits(o, r, tmin, tmax, &first, 1) != 1) return false;
  h->t = first.t;
  h->part = first.part;
  return true;
}

static bool ovus_inside(const object *obj, vec3 p) {
  const ovus *o = obj->shape;
  if (v3_dot(p, p) < o->rb * o->rb) return true;
  vec3 top = v3(p.x, p.y - o->rb, p.z);
  if (v3_dot(top, top) < o->rt * o->rt) return true;
  if (!(p.y > o->lo && p.y < o->hi)) return false;
  double w = sqrt(p.x * p.x + p.z * p.z) + o->h, dy = p.y - o->v;
  return w * w + dy * dy < o->rc * o->rc;
}

/* A sphere's normal from its centre; the band's from the centre of the
 * tube circle on the far side of the axis. */
static vec3 ovus_normal(const object *obj, vec3 p, const hit *h) {
  const ovus *o = obj->shape;
  if (h->part == OVUS_BOTTOM) return p;
  if (h->part == OVUS_TOP) return v3(p.x, p.y - o->rb, p.z);
  double w = sqrt(p.x * p.x + p.z * p.z);
  if (w == 0) return v3(0, p.y - o->v, 0);
  return v3(p.x * (1 + o->h / w), p.y - o->v, p.z * (1 + o->h / w));
}

/* POV-Ray's box: the widest of the band and the spheres across, from
 * the bottom of the bottom sphere to the top of the top one. */
static bool ovus_bounds(const object *obj, bbox *b) {
  const ovus *o = obj->shape;
  double w = fmax(o->rc - o->h, fmax(o->rb, o->rt));
  b->lo = v3(-w, -o->rb, -w);
  b->hi = v3(w, o->rb + o->rt, w);
  return true;
}

static bool ovus_absorb(object *o, const xform *t) {
  (void)o, (void)t;
  return false;
}

static void *ovus_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(ovus));
}

const shape_ops ovus_ops = {SHAPE_OVUS,  ovus_intersect, ovus_all_hits,
                            ovus_inside, ovus_normal,    ovus_bounds,
                            ovus_absorb, ovus_copy};

/* The band's circle and heights, by POV-Ray's formulas: the tube radius
 * is twice the larger sphere's, and the band meets each sphere where the
 * line from the tube's circle through that sphere's centre crosses it. */
static void ovus_layout(ovus *o) {
  double rb = o->rb, rt = o->rt;
  if (rb > rt) {
    o->rc = 2 * rb;
    o->v = 2 * rt - rb - rt * rt / (2 * rb);
    o->h = sqrt(rb * rb - o->v * o->v);
    o->lo = -o->v;
    o->hi = (rb - o->v) * rt / (o->rc - rt) + rb;
  } else {
    o->rc = 2 * rt;
    o->v = -2 * rt + rb + 1.5 * rt * rt / rb;
    o->h = sqrt(rt * rt - (o->v - rb) * (o->v - rb));
    o->hi = 2 * rb - o->v;
    o->lo = -o->v * rb / (o->rc - rb);
  }
}

/* The caller has checked 0 <= top < 2 bottom (POV-Ray makes a sphere
 * otherwise). */
/* uv_mapping, as POV-Ray 3.7 maps an ovus (measured): a sphere's
 * longitude and latitude taken about the point half the top radius up
 * the y axis. */
static bool ovus_uv(const object *o, vec3 p, const hit *h, double *u,
                    double *v) {
  (void)h;
  const ovus *s = o->shape;
  vec3 d = v3(p.x, p.y - s->rt / 2, p.z);
  double len = v3_len(d);
  if (len == 0) return false;
  *v = 0.5 + asin(d.y / len) / M_PI;
  double a = atan2(d.z, d.x) / (2 * M_PI);
  *u = a < 0 ? a + 1 : a;
  return true;
}

const shape_extras ovus_extras = {.uv = ovus_uv};

object *ovus_new(arena *a, double bottom, double top) {
  ovus *o = ARENA_NEW(a, ovus);
  o->rb = bottom;
  o->rt = top;
  ovus_layout(o);
  return object_new(a, &ovus_ops, o);
}

bool ovus_set_sturm(object *obj, bool on) {
  if (obj->ops != &ovus_ops) return false;
  ((ovus *)obj->shape)->sturm = on;
  return true;
}
