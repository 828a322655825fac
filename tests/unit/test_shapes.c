/* Unit tests: rays against spheres, planes and boxes, including tangent
 * rays, rays starting inside, transformed objects, and the bounding
 * hierarchy against brute force. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

#include "accel/bvh.h"
#include "shapes/shape.h"

static arena mem;

static void near(double got, double want, double eps) {
  if (fabs(got - want) > eps)
    fail_msg("%.17g is not %.17g (+-%g)", got, want, eps);
}

static bool shoot(const object *o, vec3 from, vec3 dir, hit *h) {
  ray r = {from, v3_norm(dir)};
  return object_intersect(o, &r, 1e-4, 1e7, h);
}

static void sphere_hits(void **state) {
  (void)state;
  object *s = sphere_new(&mem, v3(0, 0, 5), 1);
  hit h;
  assert_true(shoot(s, v3(0, 0, 0), v3(0, 0, 1), &h));
  near(h.t, 4, 1e-12);
  vec3 n = object_normal(s, v3(0, 0, 4), &h);
  near(n.z, -1, 1e-12);
  /* a miss just past the silhouette */
  assert_false(shoot(s, v3(1.0000001, 0, 0), v3(0, 0, 1), &h));
}

/* A ray grazing the sphere's silhouette: a double root, found once. */
static void sphere_tangent(void **state) {
  (void)state;
  object *s = sphere_new(&mem, v3(0, 0, 5), 1);
  hit h;
  assert_true(shoot(s, v3(1, 0, 0), v3(0, 0, 1), &h));
  near(h.t, 5, 1e-6);
  assert_false(shoot(s, v3(1 + 1e-9, 0, 0), v3(0, 0, 1), &h));
}

/* From inside, the hit is the far wall, at distance radius from the
 * centre; from the surface, the surface itself is not hit again. */
static void sphere_from_inside(void **state) {
  (void)state;
  object *s = sphere_new(&mem, v3(0, 0, 0), 2);
  hit h;
  assert_true(shoot(s, v3(0, 0, 0), v3(1, 1, 0), &h));
  near(h.t, 2, 1e-12);
  assert_true(shoot(s, v3(0, 0, -2), v3(0, 0, 1), &h));
  near(h.t, 4, 1e-12);
  assert_true(object_inside(s, v3(0.5, 0.5, 0.5)));
  assert_false(object_inside(s, v3(2.5, 0, 0)));
}

static void plane_hits(void **state) {
  (void)state;
  object *p = plane_new(&mem, v3(0, 2, 0), 1); /* y = 1, normal normalised */
  hit h;
  assert_true(shoot(p, v3(0, 10, 0), v3(0, -1, 0), &h));
  near(h.t, 9, 1e-12);
  assert_false(shoot(p, v3(0, 10, 0), v3(1, 0, 0), &h)); /* parallel */
  assert_false(shoot(p, v3(0, 10, 0), v3(0, 1, 0), &h)); /* away */
  assert_true(object_inside(p, v3(0, 0, 0)));
  assert_false(object_inside(p, v3(0, 2, 0)));
  bbox b;
  assert_false(object_bounds(p, &b));
}

static void box_hits(void **state) {
  (void)state;
  object *b =
      box_new(&mem, v3(1, 1, 1), v3(-1, -2, -1)); /* corners in any order */
  hit h;
  assert_true(shoot(b, v3(0, 10, 0), v3(0, -1, 0), &h));
  near(h.t, 9, 1e-12);
  vec3 n = object_normal(b, v3(0, 1, 0), &h);
  near(n.y, 1, 0);
  assert_true(shoot(b, v3(0, -10, 0), v3(0, 1, 0), &h));
  near(h.t, 8, 1e-12);
  /* from inside: the exit face */
  assert_true(shoot(b, v3(0, 0, 0), v3(1, 0, 0), &h));
  near(h.t, 1, 1e-12);
  n = object_normal(b, v3(1, 0, 0), &h);
  near(n.x, 1, 0);
  /* along an edge plane: a ray in the plane of a face, outside */
  assert_false(shoot(b, v3(-5, 1.5, 0), v3(1, 0, 0), &h));
}

/* A sphere scaled <2,1,1> is an ellipsoid: hit distances and normals come
 * from the transformed shape. */
static void transformed_sphere(void **state) {
  (void)state;
  object *s = sphere_new(&mem, v3(0, 0, 0), 1);
  xform t;
  xform_scale(&t, v3(2, 1, 1));
  object_transform(&mem, s, &t);
  assert_non_null(s->trans); /* a non-uniform scale cannot fold in */
  hit h;
  assert_true(shoot(s, v3(10, 0, 0), v3(-1, 0, 0), &h));
  near(h.t, 8, 1e-12);
  /* normal of the ellipsoid x^2/4 + y^2 = 1 at (sqrt(2), 1/sqrt(2)) */
  vec3 p = v3(sqrt(2), 1 / sqrt(2), 0);
  vec3 n = object_normal(s, p, &h);
  vec3 want = v3_norm(v3(p.x / 4, p.y, 0));
  near(n.x, want.x, 1e-12);
  near(n.y, want.y, 1e-12);
  /* a uniform scale and a translation fold into the sphere itself */
  object *u = sphere_new(&mem, v3(1, 0, 0), 1);
  xform_scale(&t, v3(3, 3, 3));
  object_transform(&mem, u, &t);
  xform_translate(&t, v3(0, 1, 0));
  object_transform(&mem, u, &t);
  assert_null(u->trans);
  assert_true(shoot(u, v3(3, 1, -10), v3(0, 0, 1), &h));
  near(h.t, 7, 1e-12);
}

static void rotated_box_bounds(void **state) {
  (void)state;
  object *b = box_new(&mem, v3(-1, -1, -1), v3(1, 1, 1));
  xform t;
  xform_rotate(&t, v3(0, 0, 45));
  object_transform(&mem, b, &t);
  bbox bb;
  assert_true(object_bounds(b, &bb));
  near(bb.hi.x, sqrt(2), 1e-12);
  near(bb.hi.z, 1, 1e-12);
}

static double rnd(void) {
  return (double)rand() / RAND_MAX * 2 - 1;
}

/* The hierarchy returns the same nearest hit as testing every object. */
static void bvh_matches_brute_force(void **state) {
  (void)state;
  unsigned seed = 4242;
  srand(seed);
  enum { N = 2000, RAYS = 20000 };
  const object **objs = malloc(N * sizeof *objs);
  bbox *boxes = malloc(N * sizeof *boxes);
  for (int i = 0; i < N; i++) {
    vec3 c = v3(rnd() * 20, rnd() * 20, rnd() * 20);
    object *o =
        i % 3 ? sphere_new(&mem, c, 0.05 + fabs(rnd()) * 0.5)
              : box_new(&mem, c, v3_add(c, v3(fabs(rnd()), fabs(rnd()), 0.3)));
    objs[i] = o;
    assert_true(object_bounds(o, &boxes[i]));
  }
  bvh tree;
  bvh_build(&tree, objs, boxes, N);
  for (int k = 0; k < RAYS; k++) {
    ray r = {v3(rnd() * 25, rnd() * 25, rnd() * 25),
             v3_norm(v3(rnd(), rnd(), rnd()))};
    hit a, b = {0, NULL, 0};
    bool fa = bvh_intersect(&tree, &r, 1e-4, 1e7, 0, &a);
    bool fb = false;
    double best = 1e7;
    for (int i = 0; i < N; i++) {
      hit tmp;
      if (object_intersect(objs[i], &r, 1e-4, best, &tmp)) {
        b = tmp;
        best = tmp.t;
        fb = true;
      }
    }
    if (fa != fb || (fa && a.t != b.t))
      fail_msg("ray %d (seed %u): bvh %d %.17g, brute %d %.17g", k, seed, fa,
               fa ? a.t : 0, fb, fb ? b.t : 0);
  }
  bvh_free(&tree);
  free(objs);
  free(boxes);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(sphere_hits),
      cmocka_unit_test(sphere_tangent),
      cmocka_unit_test(sphere_from_inside),
      cmocka_unit_test(plane_hits),
      cmocka_unit_test(box_hits),
      cmocka_unit_test(transformed_sphere),
      cmocka_unit_test(rotated_box_bounds),
      cmocka_unit_test(bvh_matches_brute_force),
  };
  int rc = cmocka_run_group_tests(tests, NULL, NULL);
  arena_free(&mem);
  return rc;
}
