/* Benchmark: what the cost model of src/accel/bound.c needs, the time of
 * one exact intersection test of each kind of object and of one test of
 * a bounding sphere and of an oriented box, for rays that have reached
 * the object's box (aimed at random points of a box 1.5 times its size,
 * from random points 10 sizes away; most miss, as rays in a leaf do).
 * Prints nanoseconds per test (the median of RUNS runs) and the ratio to
 * the bounding-sphere test, the unit of bound.c's costs.
 *
 *   bounds N RUNS SEED     (bench/bounds.sh builds and runs it)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "accel/bound.h"
#include "shapes/shape.h"
#include "util/arena.h"

static arena mem;

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static uint64_t rng;
static double uniform(void) {
  rng = rng * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(rng >> 11) / 9007199254740992.0;
}

static vec3 in_box(const bbox *b, double grow) {
  vec3 c = bbox_centre(b), h = v3_scale(v3_sub(b->hi, b->lo), grow / 2);
  return v3(c.x + (2 * uniform() - 1) * h.x, c.y + (2 * uniform() - 1) * h.y,
            c.z + (2 * uniform() - 1) * h.z);
}

/* rays at o's box, as a leaf sees them */
static ray *rays_at(const bbox *b, int n) {
  ray *r = malloc(n * sizeof *r);
  double size = v3_len(v3_sub(b->hi, b->lo));
  for (int i = 0; i < n; i++) {
    vec3 u;
    do u = v3(2 * uniform() - 1, 2 * uniform() - 1, 2 * uniform() - 1);
    while (v3_dot(u, u) > 1 || v3_dot(u, u) < 1e-3);
    vec3 o = v3_madd(bbox_centre(b), v3_norm(u), 10 * size);
    r[i].o = o;
    r[i].d = v3_norm(v3_sub(in_box(b, 1.5), o));
  }
  return r;
}

static int by_value(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

enum { EXACT, SPHERE, OBB };
static volatile int sink;

/* ns per test of what, the median of runs */
/* Rays are used in rounds of this many, so that they stay in the cache
 * and the test, not the memory, is timed. */
#define ROUND 1024

static double time_tests(const object *o, const bound_set *s, int what,
                         const ray *r, int n, int runs) {
  double t[runs];
  for (int k = 0; k < runs; k++) {
    int hits = 0;
    double t0 = now();
    for (int j = 0; j < n; j++) {
      int i = j % ROUND;
      hit h;
      if (what == EXACT)
        hits += object_intersect(o, &r[i], 1e-6, 1e7, &h);
      else if (what == SPHERE)
        hits += bound_sphere_meets(&s->sphere, &r[i], 1e-6, 1e7);
      else
        hits += bound_obb_meets(&s->obb, &r[i], 1e-6, 1e7);
    }
    t[k] = (now() - t0) / n * 1e9;
    sink += hits;
  }
  qsort(t, runs, sizeof *t, by_value);
  return t[runs / 2];
}

static object *transformed(object *o, vec3 scale, vec3 rot) {
  xform t, r;
  xform_scale(&t, scale);
  xform_rotate(&r, rot);
  xform_then(&t, &r);
  object_transform(&mem, o, &t);
  return o;
}

/* o with an identity transform it cannot fold in: what carrying the ray
 * into a transformed object costs, beside o alone */
static object *identity_moved(object *o) {
  o->trans = ARENA_NEW(&mem, xform);
  xform_identity(o->trans);
  return o;
}

int main(int argc, char **argv) {
  int n = argc > 1 ? atoi(argv[1]) : 200000;
  int runs = argc > 2 ? atoi(argv[2]) : 5;
  rng = argc > 3 ? strtoull(argv[3], NULL, 10) : 12345;
  vec3 one = v3(1, 1, 1), tilt = v3(30, 40, 10), none = v3(0, 0, 0);
  struct {
    const char *name;
    object *o;
  } cases[] = {
      {"sphere", sphere_new(&mem, v3(0, 0, 0), 1)},
      {"ellipsoid",
       transformed(sphere_new(&mem, v3(0, 0, 0), 1), v3(1, 0.7, 0.5), tilt)},
      {"box", box_new(&mem, v3(-1, -1, -1), v3(1, 1, 1))},
      {"box, identity",
       identity_moved(box_new(&mem, v3(-1, -1, -1), v3(1, 1, 1)))},
      {"rotated box",
       transformed(box_new(&mem, v3(-1, -1, -1), v3(1, 1, 1)), one, tilt)},
      {"cylinder", cone_new(&mem, v3(0, 0, 0), 0.2, v3(2, 1.5, 1), 0.2, true)},
      {"cone", cone_new(&mem, v3(0, 0, 0), 0.5, v3(2, 1.5, 1), 0.1, false)},
      {"torus", torus_new(&mem, 1, 0.25)},
      {"rotated torus", transformed(torus_new(&mem, 1, 0.25), one, tilt)},
      {"superellipsoid", superellipsoid_new(&mem, 0.5, 0.5)},
      {"triangle",
       triangle_new(&mem, (vec3[3]){{0, 0, 0}, {1, 0.2, 0}, {0.3, 1, 0.4}},
                    &(bool){false})},
  };
  (void)none;
  printf("%-16s %10s %10s %10s   (ns per test; cost = ns / sphere test)\n",
         "object", "exact ns", "cost", "area/box");
  double unit = 0, obb_ns = 0;
  for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
    object *o = cases[c].o;
    bbox b;
    object_bounds(o, &b);
    bound_set s;
    bound_candidates(o, &b, &s);
    ray *r = rays_at(&b, ROUND);
    double exact = time_tests(o, &s, EXACT, r, n, runs);
    if (c == 0) unit = time_tests(o, &s, SPHERE, r, n, runs);
    if (s.has[BOUND_OBB] && !obb_ns)
      obb_ns = time_tests(o, &s, OBB, r, n, runs);
    double best = s.area[BOUND_SPHERE];
    if (s.has[BOUND_OBB] && s.area[BOUND_OBB] < best) best = s.area[BOUND_OBB];
    printf("%-16s %10.2f %10.2f %10.2f\n", cases[c].name, exact, exact / unit,
           best / s.area[BOUND_AABB]);
    free(r);
  }
  printf("%-16s %10.2f %10.2f\n", "bounding sphere", unit, 1.0);
  printf("%-16s %10.2f %10.2f\n", "oriented box", obb_ns, obb_ns / unit);
  return 0;
}
