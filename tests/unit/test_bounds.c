/* Unit tests: the objects' own bounding volumes (src/accel/bound.c).
 * Every kind of volume must contain its object: the points where random
 * rays hit it and random points inside it lie in its sphere and its
 * oriented box, and no ray that hits the object in an interval is
 * rejected by either volume's test for that interval.  The volumes must
 * also be tight where they can be (the sphere of an ellipsoid has its
 * longest semi-axis as radius) and reject rays that pass them.  The
 * choice picks the expected kind for typical objects; and the hierarchy
 * gives the same nearest hits with the volumes as without them. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

#include "accel/bound.h"
#include "accel/bvh.h"
#include "shapes/shape.h"

static arena mem;

static uint64_t rng;
static unsigned seed;

static void reseed(unsigned s) {
  seed = s;
  rng = s;
}

/* Uniform in [-1, 1). */
static double rnd(void) {
  rng = rng * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(rng >> 11) / 4503599627370496.0 - 1;
}

static vec3 rnd_vec(void) {
  return v3(rnd(), rnd(), rnd());
}

/* o scaled, then rotated, then moved */
static object *moved(object *o, vec3 scale, vec3 rot, vec3 move) {
  xform t, r, m;
  xform_scale(&t, scale);
  xform_rotate(&r, rot);
  xform_translate(&m, move);
  xform_then(&t, &r);
  xform_then(&t, &m);
  object_transform(&mem, o, &t);
  return o;
}

static object *sheared(object *o) {
  static const double m[12] = {1, 0.4, 0, 0, 1, 0.7, 0.2, 0, 1, 3, -1, 2};
  xform t;
  assert_true(xform_from_matrix(&t, m));
  object_transform(&mem, o, &t);
  return o;
}

static const vec3 one = {1, 1, 1}, tilt = {30, 40, 10}, away = {2, -1, 3};

/* The objects every containment test runs over. */
static object *make(int k) {
  switch (k) {
  case 0: return sphere_new(&mem, v3(1, 2, 3), 1.5);
  case 1:
    return moved(sphere_new(&mem, v3(0, 0, 0), 1), v3(3, 1, 0.5), tilt, away);
  case 2: return box_new(&mem, v3(-1, -2, -3), v3(1, 2, 0));
  case 3:
    return moved(box_new(&mem, v3(-1, -1, -1), v3(1, 1, 1)), one, tilt, away);
  case 4: return sheared(box_new(&mem, v3(0, 0, 0), v3(1, 2, 0.5)));
  case 5: return cone_new(&mem, v3(0, 0, 0), 0.2, v3(2, 1.5, 1), 0.2, true);
  case 6:
    return moved(cone_new(&mem, v3(0, -1, 0), 0.3, v3(0, 1, 0), 0.3, true),
                 v3(1, 2, 1), tilt, away);
  case 7: return cone_new(&mem, v3(1, 0, 0), 0.5, v3(-1, 2, 1), 0.1, false);
  case 8: return torus_new(&mem, 1, 0.25);
  case 9: return moved(torus_new(&mem, 1, 0.25), v3(1, 1, 2), tilt, away);
  case 10:
    return moved(superellipsoid_new(&mem, 0.3, 0.6), v3(2, 1, 1), tilt, away);
  case 11: { /* a difference: a rotated box with a ball cut out */
    object *c = csg_new(&mem, &intersection_ops);
    csg_add(&mem, c,
            moved(box_new(&mem, v3(-1, -1, -1), v3(1, 1, 1)), one, tilt, away));
    object *cut = sphere_new(&mem, away, 1.2);
    cut->flags |= OBJ_INVERSE;
    csg_add(&mem, c, cut);
    csg_prepare(&mem, c);
    return c;
  }
  case 12: { /* a union of two spheres and a tilted cylinder */
    object *c = csg_new(&mem, &union_ops);
    csg_add(&mem, c, sphere_new(&mem, v3(-2, 0, 0), 0.5));
    csg_add(&mem, c, sphere_new(&mem, v3(2, 1, 0), 0.7));
    csg_add(&mem, c, cone_new(&mem, v3(-2, 0, 0), 0.1, v3(2, 1, 0), 0.1, true));
    csg_prepare(&mem, c);
    return c;
  }
  default: return NULL;
  }
}

static bool in_sphere(const bound_sphere *s, vec3 p) {
  vec3 d = v3_sub(p, s->c);
  return v3_dot(d, d) <= s->r2;
}

static bool in_obb(const bound_obb *b, vec3 p) {
  for (int i = 0; i < 3; i++) {
    const double *w = b->row[i];
    double u = w[0] * p.x + w[1] * p.y + w[2] * p.z + w[3];
    if (u < b->lo[i] || u > b->hi[i]) return false;
  }
  return true;
}

static void candidates(const object *o, bound_set *s) {
  bbox b;
  assert_true(object_bounds(o, &b));
  bound_candidates(o, &b, s);
}

/* A point of the volume's kind k does or does not hold. */
static bool holds(const bound_set *s, int k, vec3 p) {
  return k == BOUND_SPHERE ? in_sphere(&s->sphere, p) : in_obb(&s->obb, p);
}

/* Random rays from around the object's box towards points in it: every
 * hit point lies in each volume, and each volume's test passes the ray
 * for the interval the hit was found in (random, often just around the
 * hit, to try the tests' interval ends). */
static void hits_are_inside(void **state) {
  (void)state;
  reseed(777);
  for (int k = 0; make(k); k++) {
    object *o = make(k);
    bound_set s;
    candidates(o, &s);
    assert_true(s.has[BOUND_SPHERE]);
    vec3 c = bbox_centre(&s.box),
         half = v3_scale(v3_sub(s.box.hi, s.box.lo), 0.6);
    double size = v3_len(half);
    int hits = 0;
    for (int i = 0; i < 20000; i++) {
      vec3 at = v3_add(c, v3_mul(rnd_vec(), half));
      vec3 from = v3_add(c, v3_scale(rnd_vec(), 4 * size));
      if (i % 4 == 0) from = v3_add(c, v3_mul(rnd_vec(), half)); /* inside */
      ray r = {from, v3_sub(at, from)};
      if (i % 3 == 0) r.d = v3_scale(r.d, 0.01 + 5 * fabs(rnd()));
      double tmin = i % 2 ? 1e-6 : fabs(rnd()), tmax = 1e7;
      hit h;
      if (!object_intersect(o, &r, tmin, tmax, &h)) continue;
      hits++;
      vec3 p = v3_madd(r.o, r.d, h.t);
      /* the interval just around the hit, or from the hit on */
      double lo = i % 5 ? tmin : h.t * (1 - 1e-9);
      double hi = i % 7 ? nextafter(h.t, INFINITY) : tmax;
      for (int kind = BOUND_SPHERE; kind < BOUND_KIND_COUNT; kind++) {
        if (!s.has[kind]) continue;
        bool meets = kind == BOUND_SPHERE
                         ? bound_sphere_meets(&s.sphere, &r, lo, hi)
                         : bound_obb_meets(&s.obb, &r, lo, hi);
        if (!holds(&s, kind, p) || !meets)
          fail_msg("object %d, ray %d (seed %u): the %s %s the hit at t = "
                   "%.17g",
                   k, i, seed, bound_kind_names[kind],
                   meets ? "does not hold" : "rejects", h.t);
      }
    }
    if (hits < 1000) fail_msg("object %d: only %d hits", k, hits);
  }
}

/* Random points of the box that are inside the object lie in its
 * volumes. */
static void insides_are_inside(void **state) {
  (void)state;
  reseed(4711);
  for (int k = 0; make(k); k++) {
    object *o = make(k);
    bound_set s;
    candidates(o, &s);
    vec3 c = bbox_centre(&s.box),
         half = v3_scale(v3_sub(s.box.hi, s.box.lo), 0.5);
    int inside = 0;
    for (int i = 0; i < 20000; i++) {
      vec3 p = v3_add(c, v3_mul(rnd_vec(), half));
      if (!object_inside(o, p)) continue;
      inside++;
      for (int kind = BOUND_SPHERE; kind < BOUND_KIND_COUNT; kind++)
        if (s.has[kind] && !holds(&s, kind, p))
          fail_msg("object %d, point %d (seed %u): outside its %s", k, i, seed,
                   bound_kind_names[kind]);
    }
    if (inside < 100 && k != 4 && k != 11)
      fail_msg("object %d: only %d points inside", k, inside);
  }
}

/* An ellipsoid's sphere has its longest semi-axis for radius, however it
 * is turned; a rotated box's oriented box is the box. */
static void volumes_are_tight(void **state) {
  (void)state;
  bound_set s;
  candidates(make(1), &s);
  assert_true(s.has[BOUND_SPHERE]);
  assert_true(s.sphere.r2 >= 9 && s.sphere.r2 <= 9 * (1 + 1e-5));
  assert_true(v3_len(v3_sub(s.sphere.c, away)) < 1e-12);
  candidates(make(3), &s);
  assert_true(s.has[BOUND_OBB]);
  assert_true(fabs(s.area[BOUND_OBB] - 24) < 1e-4);
  assert_true(s.area[BOUND_OBB] < 0.7 * s.area[BOUND_AABB]);
  /* a cylinder on a diagonal: its box along its axis */
  candidates(make(5), &s);
  assert_true(s.has[BOUND_OBB]);
  double len = v3_len(v3(2, 1.5, 1)), w = 0.4;
  assert_true(fabs(s.area[BOUND_OBB] - 2 * (2 * len * w + w * w)) < 1e-4);
}

/* Rays that pass the volumes are rejected. */
static void volumes_reject(void **state) {
  (void)state;
  bound_set s;
  candidates(make(0), &s); /* centre <1, 2, 3>, radius 1.5 */
  ray past = {v3(1 + 1.5 * 1.001, 2, -10), v3(0, 0, 1)};
  ray through = {v3(1 + 1.5 * 0.999, 2, -10), v3(0, 0, 2)};
  assert_false(bound_sphere_meets(&s.sphere, &past, 1e-6, 1e7));
  assert_true(bound_sphere_meets(&s.sphere, &through, 1e-6, 1e7));
  /* through passes 0.999 radii from the centre: its chord is z = 3 +-
   * 0.067, t = 6.467 .. 6.534 (d of length 2) */
  assert_false(bound_sphere_meets(&s.sphere, &through, 6.6, 1e7));
  assert_false(bound_sphere_meets(&s.sphere, &through, 1e-6, 6.4));
  assert_true(bound_sphere_meets(&s.sphere, &through, 6.5, 6.51));
  assert_true(bound_sphere_meets(&s.sphere, &through, 6.52, 1e7));
  /* a rotated cube: its oriented box is the cube, so it rejects all but
   * a sliver (the padding) of the rays through its world box that miss
   * the cube; one through its centre it meets, but not before it */
  reseed(99);
  object *cube = make(3);
  candidates(cube, &s);
  vec3 c = bbox_centre(&s.box),
       half = v3_scale(v3_sub(s.box.hi, s.box.lo), 0.5);
  int missed = 0, rejected = 0;
  for (int i = 0; i < 10000; i++) {
    vec3 at = v3_add(c, v3_mul(rnd_vec(), half));
    ray r = {v3_add(at, v3_scale(rnd_vec(), 50)), v3(0, 0, 0)};
    r.d = v3_sub(at, r.o);
    hit h;
    if (object_intersect(cube, &r, 1e-6, 1e7, &h)) continue;
    missed++;
    rejected += !bound_obb_meets(&s.obb, &r, 1e-6, 1e7);
  }
  if (missed < 3000 || rejected < 0.999 * missed)
    fail_msg("the oriented box rejects %d of %d misses", rejected, missed);
  ray by_centre = {v3_sub(away, v3(0, 0, 100)), v3(0, 0, 1)};
  assert_true(bound_obb_meets(&s.obb, &by_centre, 1e-6, 1e7));
  assert_false(bound_obb_meets(&s.obb, &by_centre, 1e-6, 90));
}

/* The choice, for an object alone in a leaf (the node's area is its
 * box's: the least any volume can save). */
static bound_kind choice(const object *o) {
  bound_set s;
  candidates(o, &s);
  return bound_choose(o, &s, s.area[BOUND_AABB]);
}

static void choice_by_kind(void **state) {
  (void)state;
  assert_int_equal(choice(make(0)), BOUND_SPHERE); /* a sphere */
  assert_int_equal(choice(make(2)), BOUND_AABB);   /* a box along the axes */
  assert_int_equal(choice(make(3)), BOUND_OBB);    /* a rotated box */
  assert_int_equal(choice(make(4)), BOUND_OBB);    /* a sheared box */
  assert_int_equal(choice(make(5)), BOUND_OBB);    /* a diagonal cylinder */
  /* an ellipsoid: its sphere is the cheaper test, its box the tighter;
   * either beats the world box */
  assert_int_not_equal(choice(make(1)), BOUND_AABB);
  /* a torus lying flat fits its box better than a ball; turned, not */
  assert_int_equal(choice(make(8)), BOUND_AABB);
  assert_int_not_equal(choice(make(9)), BOUND_AABB);
  /* a union: the ball around its children is looser than its box */
  assert_int_equal(choice(make(12)), BOUND_AABB);
}

/* The hierarchy finds the same nearest hit, object and distance, with
 * the volumes as with boxes alone, over rotated boxes, ellipsoids and
 * cylinders, and some rays from inside them. */
static void bvh_same_with_volumes(void **state) {
  (void)state;
  reseed(2024);
  enum { N = 3000, RAYS = 30000 };
  const object **objs = malloc(N * sizeof *objs);
  bbox *boxes = malloc(N * sizeof *boxes);
  for (int i = 0; i < N; i++) {
    vec3 c = v3_scale(rnd_vec(), 15), rot = v3_scale(rnd_vec(), 180);
    double r = 0.2 + 0.3 * fabs(rnd());
    object *o;
    if (i % 3 == 0)
      o = moved(box_new(&mem, v3(-r, -r / 3, -r / 5), v3(r, r / 3, r / 5)), one,
                rot, c);
    else if (i % 3 == 1)
      o = moved(sphere_new(&mem, v3(0, 0, 0), 1), v3(r, r / 2, r / 4), rot, c);
    else
      o = cone_new(&mem, c, r / 5, v3_add(c, v3_scale(rnd_vec(), 3 * r)), r / 5,
                   true);
    o->id = (uint32_t)i;
    objs[i] = o;
    assert_true(object_bounds(o, &boxes[i]));
  }
  bvh with, without;
  bvh_build(&with, objs, boxes, N);
  bvh_build_boxes_only(&without, objs, boxes, N);
  assert_non_null(with.volume);
  assert_true(with.n_by_kind[BOUND_SPHERE] > 0 &&
              with.n_by_kind[BOUND_OBB] > 0);
  assert_null(without.volume);
  for (int k = 0; k < RAYS; k++) {
    ray r = {v3_scale(rnd_vec(), 20), rnd_vec()};
    hit a, b;
    bool fa = bvh_intersect(&with, &r, 1e-6, 1e7, 0, &a);
    bool fb = bvh_intersect(&without, &r, 1e-6, 1e7, 0, &b);
    if (fa != fb || (fa && (a.t != b.t || a.obj != b.obj)))
      fail_msg("ray %d (seed %u): with volumes %d %.17g, without %d %.17g", k,
               seed, fa, fa ? a.t : 0, fb, fb ? b.t : 0);
  }
  bvh_free(&with);
  bvh_free(&without);
  free(objs);
  free(boxes);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(hits_are_inside),
      cmocka_unit_test(insides_are_inside),
      cmocka_unit_test(volumes_are_tight),
      cmocka_unit_test(volumes_reject),
      cmocka_unit_test(choice_by_kind),
      cmocka_unit_test(bvh_same_with_volumes),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
