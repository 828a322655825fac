/* Unit tests: vectors, transforms, bounding boxes, the quadratic solver,
 * and the arena's zeroed memory. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "math/bbox.h"
#include "math/roots.h"
#include "math/vec.h"
#include "math/xform.h"
#include "util/arena.h"

#define CLOSE 1e-12

static void assert_vec_near(vec3 a, vec3 b, double eps) {
  if (fabs(a.x - b.x) > eps || fabs(a.y - b.y) > eps || fabs(a.z - b.z) > eps)
    fail_msg("<%.15g, %.15g, %.15g> != <%.15g, %.15g, %.15g>", a.x, a.y, a.z,
             b.x, b.y, b.z);
}

static void vectors(void **state) {
  (void)state;
  vec3 a = v3(1, 2, 3), b = v3(-4, 5, 0.5);
  assert_true(v3_dot(a, b) == -4 + 10 + 1.5);
  assert_vec_near(v3_cross(v3(1, 0, 0), v3(0, 1, 0)), v3(0, 0, 1), 0);
  assert_vec_near(v3_cross(a, b),
                  v3(2 * 0.5 - 3 * 5, 3 * -4 - 1 * 0.5, 1 * 5 - 2 * -4), 0);
  assert_true(fabs(v3_len(v3_norm(b)) - 1) < CLOSE);
  /* the zero vector stays zero instead of becoming NaN */
  assert_vec_near(v3_norm(v3(0, 0, 0)), v3(0, 0, 0), 0);
}

/* Values printed by POV-Ray 3.7 for vrotate and vaxis_rotate. */
static void rotations_match_povray(void **state) {
  (void)state;
  assert_vec_near(vec_rotate(v3(0, 1, 0), v3(90, 0, 0)), v3(0, 0, 1), CLOSE);
  assert_vec_near(vec_rotate(v3(1, 0, 0), v3(0, 90, 0)), v3(0, 0, -1), CLOSE);
  assert_vec_near(vec_rotate(v3(1, 0, 0), v3(0, 0, 90)), v3(0, 1, 0), CLOSE);
  assert_vec_near(vec_rotate(v3(1, 2, 3), v3(10, 20, 30)),
                  v3(1.0674, 2.2891, 2.7606), 5e-5);
  assert_vec_near(vec_axis_rotate(v3(0, 1, 0), v3(1, 0, 0), 90), v3(0, 0, 1),
                  CLOSE);
  assert_vec_near(vec_axis_rotate(v3(1, 2, 3), v3(1, 1, 0), 30),
                  v3(2.1276, 0.8724, 2.9516), 5e-5);
}

static double rnd(void) {
  return (double)rand() / RAND_MAX * 2 - 1;
}

/* A transform followed by its inverse is the identity, for random
 * compositions of every elementary transform and for random matrices. */
static void inverses(void **state) {
  (void)state;
  unsigned seed = 12345;
  srand(seed);
  for (int k = 0; k < 1000; k++) {
    xform t, step;
    xform_identity(&t);
    xform_translate(&step, v3(rnd() * 10, rnd() * 10, rnd() * 10));
    xform_then(&t, &step);
    xform_rotate(&step, v3(rnd() * 180, rnd() * 180, rnd() * 180));
    xform_then(&t, &step);
    xform_scale(&step, v3(0.1 + fabs(rnd()) * 5, -0.2 - fabs(rnd()), 2));
    xform_then(&t, &step);
    double m[12];
    for (int i = 0; i < 12; i++) m[i] = rnd() + (i % 4 == 0 ? 2 : 0);
    assert_true(xform_from_matrix(&step, m));
    xform_then(&t, &step);
    vec3 p = v3(rnd() * 5, rnd() * 5, rnd() * 5);
    vec3 back = xform_inv_point(&t, xform_point(&t, p));
    if (v3_len(v3_sub(back, p)) > 1e-9)
      fail_msg("round trip %d (seed %u) off by %g", k, seed,
               v3_len(v3_sub(back, p)));
  }
}

static void singular_matrix_rejected(void **state) {
  (void)state;
  double m[12] = {1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 2, 3}; /* squashes z */
  xform t;
  assert_false(xform_from_matrix(&t, m));
}

/* Normals transformed by the inverse transpose stay perpendicular to the
 * surface: take two tangents of a surface, transform them as directions,
 * and check that the transformed normal is perpendicular to both. */
static void normals_stay_perpendicular(void **state) {
  (void)state;
  srand(777);
  for (int k = 0; k < 1000; k++) {
    xform t, step;
    xform_scale(&t, v3(0.2 + fabs(rnd()) * 4, 0.2 + fabs(rnd()) * 4,
                       0.2 + fabs(rnd()) * 4));
    double m[12] = {1, rnd(), rnd(), rnd(), 1, rnd(), 0, 0, 1, 0, 0, 0};
    assert_true(xform_from_matrix(&step, m));
    xform_then(&t, &step);
    xform_rotate(&step, v3(rnd() * 90, rnd() * 90, rnd() * 90));
    xform_then(&t, &step);
    vec3 n = v3_norm(v3(rnd(), rnd(), rnd()));
    vec3 a = v3_norm(v3_cross(n, v3(rnd(), rnd(), rnd())));
    vec3 b = v3_cross(n, a);
    vec3 nw = v3_norm(xform_normal(&t, n));
    vec3 aw = v3_norm(xform_dir(&t, a)), bw = v3_norm(xform_dir(&t, b));
    assert_true(fabs(v3_dot(nw, aw)) < 1e-9);
    assert_true(fabs(v3_dot(nw, bw)) < 1e-9);
  }
}

static void bbox_of_rotated_box(void **state) {
  (void)state;
  bbox b = {v3(-1, -1, -1), v3(1, 1, 1)};
  xform t;
  xform_rotate(&t, v3(0, 45, 0));
  bbox r = bbox_transform(&b, &t.fwd);
  double s = sqrt(2);
  assert_vec_near(r.lo, v3(-s, -1, -s), CLOSE);
  assert_vec_near(r.hi, v3(s, 1, s), CLOSE);
}

/* x^2 - 1e8 x + 1 = 0 has a root near 1e-8.  The textbook formula
 * (-b - sqrt(b^2 - 4ac)) / 2a subtracts nearly equal numbers and gets it
 * badly wrong; the stable form must get it to full precision. */
static void quadratic_is_stable(void **state) {
  (void)state;
  double a = 1, b = -1e8, c = 1, t[2];
  assert_int_equal(roots_quadratic(a, b, c, t), 2);
  double exact_small = 1.0000000000000000e-08; /* 1/(1e8 - 1e-8) */
  double naive = (-b - sqrt(b * b - 4 * a * c)) / (2 * a);
  assert_true(fabs(naive - exact_small) / exact_small > 1e-3);
  assert_true(fabs(t[0] - exact_small) / exact_small < 1e-15);
  assert_true(fabs(t[1] - 1e8) / 1e8 < 1e-15);
}

static void quadratic_cases(void **state) {
  (void)state;
  double t[2];
  assert_int_equal(roots_quadratic(1, 0, 1, t), 0);  /* no real roots */
  assert_int_equal(roots_quadratic(1, -2, 1, t), 1); /* double root */
  assert_true(t[0] == 1);
  assert_int_equal(roots_quadratic(0, 2, -4, t), 1); /* linear */
  assert_true(t[0] == 2);
  assert_int_equal(roots_quadratic(2, 0, -8, t), 2);
  assert_true(t[0] == -2 && t[1] == 2);
  assert_int_equal(roots_quadratic(0, 0, 1, t), 0);
}

/* ARENA_NEW's memory is zero however it was used before: in fresh huge
 * blocks (which the arena does not clear again), in a block given back by
 * a release and filled again, and in the spare block. */
static void arena_memory_is_zero(void **state) {
  (void)state;
  arena a = {0};
  for (int round = 0; round < 3; round++) {
    arena_mark m = arena_save(&a);
    /* past the first megabyte: huge-page blocks */
    for (int i = 0; i < 40000; i++) {
      unsigned char *p = ARENA_ARRAY(&a, unsigned char, 96);
      for (int k = 0; k < 96; k++)
        if (p[k])
          fail_msg("round %d, block %d: byte %d is %d", round, i, k, p[k]);
      /* dirty it, and some memory after it through a plain allocation */
      memset(p, 0xAB, 96);
      memset(arena_alloc(&a, 40), 0xCD, 40);
    }
    arena_release(&a, m);
  }
  arena_free(&a);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(vectors),
      cmocka_unit_test(rotations_match_povray),
      cmocka_unit_test(inverses),
      cmocka_unit_test(singular_matrix_rejected),
      cmocka_unit_test(normals_stay_perpendicular),
      cmocka_unit_test(bbox_of_rotated_box),
      cmocka_unit_test(quadratic_is_stable),
      cmocka_unit_test(quadratic_cases),
      cmocka_unit_test(arena_memory_is_zero),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
