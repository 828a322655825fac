/* Unit tests: the three ray/triangle methods on interiors, edges,
 * vertices and degenerate triangles; the watertight test's tie rule; a
 * million rays that must not leak out of a closed mesh; the inside test;
 * each mesh hierarchy and the scene hierarchy against brute force; the
 * point-in-polygon tests; smooth normals and texture weights of meshes.
 * Random cases print their seed on failure. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "accel/bvh.h"
#include "accel/grid.h"
#include "accel/hitbuf.h"
#include "meshgen.h"
#include "shapes/mesh.h"
#include "shapes/polygon.h"
#include "shapes/shape.h"
#include "shapes/triangle.h"

static arena mem;

static void near(double got, double want, double eps) {
  if (fabs(got - want) > eps)
    fail_msg("%.17g is not %.17g (+-%g)", got, want, eps);
}

/* ---- The three methods behind one signature ------------------------- */

typedef bool (*tri_method)(const ray *r, vec3 a, vec3 b, vec3 c, double tmin,
                           double tmax, tri_hit *h);

static bool watertight(const ray *r, vec3 a, vec3 b, vec3 c, double tmin,
                       double tmax, tri_hit *h) {
  tri_ray tr;
  tri_ray_setup(&tr, r);
  return tri_hit_watertight(&tr, a, b, c, tmin, tmax, h);
}

static const tri_method methods[] = {tri_hit_projection, tri_hit_moller,
                                     watertight};
static const char *const method_names[] = {"projection", "moller",
                                           "watertight"};
#define N_METHODS 3

static void methods_hit_the_inside(void **state) {
  (void)state;
  vec3 a = v3(0, 0, 5), b = v3(1, 0, 5), c = v3(0, 1, 5);
  for (int m = 0; m < N_METHODS; m++) {
    tri_hit h;
    ray r = {v3(0.25, 0.25, 0), v3(0, 0, 2)}; /* not of unit length */
    if (!methods[m](&r, a, b, c, 1e-6, 1e7, &h))
      fail_msg("%s misses the inside", method_names[m]);
    near(h.t, 2.5, 1e-12);
    near(h.w[0], 0.5, 1e-12);
    near(h.w[1], 0.25, 1e-12);
    near(h.w[2], 0.25, 1e-12);
    /* from the back, and beyond tmax */
    ray back = {v3(0.25, 0.25, 10), v3(0, 0, -1)};
    assert_true(methods[m](&back, a, b, c, 1e-6, 1e7, &h));
    near(h.t, 5, 1e-12);
    assert_false(methods[m](&back, a, b, c, 1e-6, 4.9, &h));
    /* just outside the hypotenuse */
    ray out = {v3(0.5 + 1e-9, 0.5, 0), v3(0, 0, 1)};
    assert_false(methods[m](&out, a, b, c, 1e-6, 1e7, &h));
  }
}

/* Random triangles hit at random interior points: every method finds the
 * same distance and weights. */
static void methods_agree_inside(void **state) {
  (void)state;
  unsigned seed = 20240601;
  rng_seed(seed);
  for (int k = 0; k < 10000; k++) {
    vec3 a = v3_scale(rng_direction(), 3), b = v3_scale(rng_direction(), 3),
         c = v3_scale(rng_direction(), 3);
    double w1 = 0.05 + 0.6 * rng_unit(), w2 = 0.05 + (0.9 - w1) * rng_unit();
    vec3 p = v3_add(v3_add(v3_scale(a, 1 - w1 - w2), v3_scale(b, w1)),
                    v3_scale(c, w2));
    vec3 o = v3_scale(rng_direction(), 10);
    ray r = {o, v3_sub(p, o)};
    vec3 n = v3_cross(v3_sub(b, a), v3_sub(c, a));
    if (fabs(v3_dot(v3_norm(n), v3_norm(r.d))) < 0.05) continue; /* grazing */
    for (int m = 0; m < N_METHODS; m++) {
      tri_hit h;
      if (!methods[m](&r, a, b, c, 1e-6, 1e7, &h))
        fail_msg("case %d (seed %u): %s misses", k, seed, method_names[m]);
      near(h.t, 1, 1e-9);
      near(h.w[1], w1, 1e-8);
      near(h.w[2], w2, 1e-8);
    }
  }
}

/* Points exactly on an edge or at a vertex are inside, for every method
 * (a ray there must not fall between two triangles). */
static void methods_include_edges_and_vertices(void **state) {
  (void)state;
  vec3 a = v3(0, 0, 1), b = v3(2, 0, 1), c = v3(0, 2, 1);
  vec3 on[] = {v3(1, 0, 0), v3(0, 1, 0), v3(1, 1, 0),
               v3(0, 0, 0), v3(2, 0, 0), v3(0, 2, 0)};
  for (int m = 0; m < N_METHODS; m++)
    for (unsigned i = 0; i < sizeof on / sizeof on[0]; i++) {
      tri_hit h;
      ray r = {on[i], v3(0, 0, 1)};
      if (!methods[m](&r, a, b, c, 1e-6, 1e7, &h))
        fail_msg("%s misses edge point %u", method_names[m], i);
      near(h.t, 1, 1e-12);
    }
}

/* Zero-area triangles are never hit, and nothing comes out NaN. */
static void methods_skip_degenerate(void **state) {
  (void)state;
  vec3 tris[][3] = {{v3(0, 0, 1), v3(1, 1, 1), v3(2, 2, 1)},
                    {v3(0, 0, 1), v3(0, 0, 1), v3(1, 0, 1)},
                    {v3(0.5, 0.5, 1), v3(0.5, 0.5, 1), v3(0.5, 0.5, 1)},
                    {v3(0, 0, 0), v3(0, 0, 1), v3(0, 0, 2)}};
  vec3 from[] = {v3(0.5, 0.5, 0), v3(1, 1, 0), v3(0, 0, -1), v3(0.2, 0, 0)};
  vec3 dirs[] = {v3(0, 0, 1), v3(1, 1, 0), v3(0.3, 0.1, 1)};
  for (int m = 0; m < N_METHODS; m++)
    for (int t = 0; t < 4; t++) {
      assert_true(tri_degenerate(tris[t][0], tris[t][1], tris[t][2]));
      for (int f = 0; f < 4; f++)
        for (int d = 0; d < 3; d++) {
          tri_hit h;
          ray r = {from[f], dirs[d]};
          if (methods[m](&r, tris[t][0], tris[t][1], tris[t][2], 1e-6, 1e7, &h))
            fail_msg("%s hits degenerate triangle %d (t %g)", method_names[m],
                     t, h.t);
        }
    }
  double w[3];
  assert_false(tri_weights(tris[0][0], tris[0][1], tris[0][2], v3(0, 0, 1), w));
}

static void methods_miss_parallel_rays(void **state) {
  (void)state;
  vec3 a = v3(0, 0, 1), b = v3(1, 0, 1), c = v3(0, 1, 1);
  ray in_plane = {v3(-1, 0.2, 1), v3(1, 0, 0)};
  ray above = {v3(-1, 0.2, 1.5), v3(1, 0, 0)};
  for (int m = 0; m < N_METHODS; m++) {
    tri_hit h;
    assert_false(methods[m](&in_plane, a, b, c, 1e-6, 1e7, &h));
    assert_false(methods[m](&above, a, b, c, 1e-6, 1e7, &h));
  }
}

/* ---- The tie rule ------------------------------------------------------ */

/* A fan of n triangles around centre, in the plane through it across
 * the z axis, tilted by a rotation so that no coordinate is exact. */
static void fan(vec3 centre, int n, double tilt, vec3 *rim) {
  xform t;
  xform_identity(&t);
  xform_rotate(&t, v3(tilt, tilt * 0.7, tilt * 0.3));
  for (int i = 0; i < n; i++) {
    double th = 2 * M_PI * (i + 0.37) / n;
    rim[i] = v3_add(centre, xform_dir(&t, v3(cos(th), sin(th), 0)));
  }
}

static int claims(const ray *r, vec3 centre, const vec3 *rim, int n,
                  int *hits) {
  tri_ray tr;
  tri_ray_setup(&tr, r);
  int c = 0;
  *hits = 0;
  for (int i = 0; i < n; i++) {
    double t;
    tri_hit h;
    vec3 a = centre, b = rim[i], d = rim[(i + 1) % n];
    c += tri_cross_watertight(&tr, a, b, d, 1e-9, 1e7, &t);
    *hits += tri_hit_watertight(&tr, a, b, d, 1e-9, 1e7, &h);
  }
  return c;
}

/* Through a shared vertex or a shared edge, exactly one triangle of a
 * fan claims the crossing (so the inside test counts it once), and the
 * inclusive test hits at least one (so nothing leaks). */
static void watertight_tie_rule_claims_once(void **state) {
  (void)state;
  unsigned seed = 777;
  rng_seed(seed);
  for (int k = 0; k < 20000; k++) {
    int n = 3 + k % 9;
    vec3 rim[12], centre = v3(rng_signed(), rng_signed(), 5 + rng_signed());
    fan(centre, n, k % 4 ? 90 * rng_signed() : 0, rim);
    vec3 target = centre;
    if (k % 2) /* a point on a spoke */
      target = v3_add(centre, v3_scale(v3_sub(rim[k % n], centre), rng_unit()));
    vec3 o = v3_add(target, v3_scale(rng_direction(), 4));
    if (k % 5 == 0) o = v3(target.x, target.y, target.z - 3); /* along z */
    ray r = {o, v3_sub(target, o)};
    int hits, c = claims(&r, centre, rim, n, &hits);
    if (c != 1 || hits < 1)
      fail_msg("case %d (seed %u): %d triangles claim, %d hit", k, seed, c,
               hits);
  }
}

/* ---- A closed mesh: no leaks, the inside test ------------------------ */

/* From inside a closed mesh every ray leaves through it.  Of a million
 * rays from random points inside, a third go in random directions, a
 * third at random points of random edges and a third at vertices
 * (computed in floating point, so on the edge or vertex to rounding). */
static void sphere_has_no_leaks(void) {
  test_mesh s = uv_sphere(48, 24);
  object *o = test_mesh_object(&mem, &s, false);
  xform t;
  xform_identity(&t);
  xform_rotate(&t, v3(21, 34, 55));
  xform_translate(&t, v3(0.3, -2, 7));
  object_transform(&mem, o, &t);
  unsigned seed = 1234567;
  rng_seed(seed);
  int leaks = 0;
  for (int k = 0; k < 1000000; k++) {
    vec3 from = rng_in_ball(0.6), to;
    uint32_t tri = (uint32_t)(rng_unit() * s.nt);
    vec3 a = test_vertex(&s, s.t[tri][0]), b = test_vertex(&s, s.t[tri][1]);
    switch (k % 3) {
    case 0: to = v3_add(from, rng_direction()); break;
    case 1: to = v3_add(a, v3_scale(v3_sub(b, a), rng_unit())); break;
    default: to = a; break;
    }
    ray r = {xform_point(&t, from), v3_norm(xform_dir(&t, v3_sub(to, from)))};
    hit h;
    if (!object_intersect(o, &r, 1e-9, 1e7, &h)) leaks++;
  }
  if (leaks) fail_msg("%d of 1000000 rays leaked (seed %u)", leaks, seed);
  test_mesh_free(&s);
}

/* Both ways of testing a leaf (one triangle at a time; four in AVX
 * lanes, where the processor has it) leak nowhere. */
static void closed_mesh_has_no_leaks(void **state) {
  (void)state;
  for (int avx = 0; avx <= 1; avx++)
    if (bvh4_set_avx(avx)) sphere_has_no_leaks();
  bvh4_set_avx(-1);
}

/* The same on a cube whose faces are grids in the coordinate planes,
 * untransformed: half the rays run exactly along an axis through grid
 * vertices or along grid lines (so slab tests divide by zero and edge
 * functions are exactly zero), the rest go from random points inside to
 * exact vertices and edge points. */
static void grid_cube_has_no_leaks(void) {
  const int n = 8;
  test_mesh s = grid_cube(n);
  object *o = test_mesh_object(&mem, &s, false);
  unsigned seed = 271828;
  rng_seed(seed);
  int leaks = 0;
  for (int k = 0; k < 1000000; k++) {
    ray r;
    if (k % 2) {
      /* along +-axis a, through a grid point or along a grid line */
      int a = k % 3;
      double g[2] = {2.0 * (int)(rng_unit() * (n + 1)) / n - 1,
                     2.0 * (int)(rng_unit() * (n + 1)) / n - 1};
      if (k % 4 == 1) g[1] = 2 * rng_unit() - 1; /* on a grid line only */
      double p[3], d[3] = {0, 0, 0};
      p[a] = 0.9 * rng_signed();
      p[(a + 1) % 3] = fmin(fmax(g[0], -0.999), 0.999);
      p[(a + 2) % 3] = fmin(fmax(g[1], -0.999), 0.999);
      d[a] = k % 8 < 4 ? 1 : -1;
      r = (ray){v3(p[0], p[1], p[2]), v3(d[0], d[1], d[2])};
    } else {
      vec3 from =
          v3(0.95 * rng_signed(), 0.95 * rng_signed(), 0.95 * rng_signed());
      uint32_t tri = (uint32_t)(rng_unit() * s.nt);
      vec3 a = test_vertex(&s, s.t[tri][0]), b = test_vertex(&s, s.t[tri][1]);
      vec3 to = k % 4 ? a : v3_add(a, v3_scale(v3_sub(b, a), 0.5));
      r = (ray){from, v3_norm(v3_sub(to, from))};
    }
    hit h;
    if (!object_intersect(o, &r, 1e-9, 1e7, &h)) {
      if (!leaks)
        print_message("first leak: ray %d from %.17g %.17g %.17g dir %.17g "
                      "%.17g %.17g\n",
                      k, r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z);
      leaks++;
    }
  }
  if (leaks) fail_msg("%d of 1000000 rays leaked (seed %u)", leaks, seed);
  test_mesh_free(&s);
}

static void axis_aligned_mesh_has_no_leaks(void **state) {
  (void)state;
  for (int avx = 0; avx <= 1; avx++)
    if (bvh4_set_avx(avx)) grid_cube_has_no_leaks();
  bvh4_set_avx(-1);
}

/* inside_vector: points well inside are inside, points well outside are
 * not, and a point is never both because of a shared edge. */
static void closed_mesh_inside_test(void **state) {
  (void)state;
  test_mesh s = uv_sphere(32, 16);
  object *solid = test_mesh_object(&mem, &s, true);
  object *patch = test_mesh_object(&mem, &s, false);
  unsigned seed = 99;
  rng_seed(seed);
  for (int k = 0; k < 100000; k++) {
    vec3 in = rng_in_ball(0.9);
    vec3 out = v3_scale(rng_direction(), 1.05 + rng_unit());
    if (!object_inside(solid, in) || object_inside(solid, out))
      fail_msg("case %d (seed %u)", k, seed);
    assert_false(object_inside(patch, in));
  }
  /* on the axis of the poles, where a ray along y meets vertices */
  assert_true(object_inside(solid, v3(0, 0, 0)));
  test_mesh_free(&s);
}

/* ---- Hierarchies against brute force --------------------------------- */

/* n random triangles of about the given size in a cube of side 20, and
 * rays from random points in random directions. */
static void soup_matches_brute_force(int n, int rays, double size,
                                     unsigned seed) {
  rng_seed(seed);
  mesh_build *b = mesh_build_new();
  for (int i = 0; i < 3 * n; i++) {
    vec3 c = v3(10 * rng_signed(), 10 * rng_signed(), 10 * rng_signed());
    mesh_build_push_vertex(b, i % 3 ? v3_add(c, v3_scale(rng_direction(), size))
                                    : c);
  }
  for (int i = 0; i < n; i++) {
    uint32_t f[3] = {3 * i, 3 * i + 1, 3 * i + 2};
    mesh_build_push_face(b, f);
  }
  uint32_t degenerate;
  object *o = mesh_finish(&mem, b, &degenerate);
  mesh_build_free(b);
  const mesh_data *d = mesh_data_of(o);
  assert_int_equal(d->n_tris, n);
  for (int k = 0; k < rays; k++) {
    ray r = {v3(12 * rng_signed(), 12 * rng_signed(), 12 * rng_signed()),
             rng_direction()};
    hit h;
    bool found = object_intersect(o, &r, 1e-4, 1e7, &h);
    tri_ray tr;
    tri_ray_setup(&tr, &r);
    double best = 1e7;
    bool brute = false;
    for (uint32_t i = 0; i < d->n_tris; i++) {
      vec3 p[3];
      for (int j = 0; j < 3; j++) {
        const float *v = d->v[d->tri[i][j]];
        p[j] = v3(v[0], v[1], v[2]);
      }
      tri_hit th;
      if (tri_hit_watertight(&tr, p[0], p[1], p[2], 1e-4, best, &th)) {
        best = th.t;
        brute = true;
      }
    }
    if (found != brute || (found && h.t != best))
      fail_msg("ray %d (seed %u): hierarchy %d %.17g, brute force %d %.17g", k,
               seed, found, found ? h.t : 0, brute, best);
  }
}

/* A soup of random triangles: the mesh's hierarchy finds the same
 * nearest hit as testing every triangle; the large soup's upper nodes
 * are split along one axis only (SAH_ONE_AXIS_MIN), the small one's
 * along the best of three. */
static void mesh_hierarchy_matches_brute_force(void **state) {
  (void)state;
  /* the wide walk's two ways of testing four boxes (SSE2 pairs, AVX),
     each with its way of testing a leaf's triangles */
  for (int avx = 0; avx <= 1; avx++) {
    if (!bvh4_set_avx(avx)) continue; /* no AVX here */
    soup_matches_brute_force(400, 100000, 1.5, 4242);
    soup_matches_brute_force(20000, 2500, 0.3, 4343);
  }
  bvh4_set_avx(-1);
}

/* Random scenes of spheres, boxes, triangles, polygons and small meshes:
 * the scene hierarchy and the uniform grid give the nearest hit and, on
 * ties, the object the tie rule picks. */
static void scene_hierarchy_matches_brute_force(void **state) {
  (void)state;
  unsigned seed = 31337;
  rng_seed(seed);
  test_mesh s = uv_sphere(8, 5);
  for (int scene = 0; scene < 4; scene++) {
    enum { N = 150 };
    const object *objs[N];
    bbox boxes[N];
    for (int i = 0; i < N; i++) {
      vec3 c = v3(20 * rng_unit(), 20 * rng_unit(), 20 * rng_unit());
      object *o;
      vec3 p[3] = {c, v3_add(c, rng_direction()), v3_add(c, rng_direction())};
      bool degenerate;
      switch (i % 5) {
      case 0: o = sphere_new(&mem, c, 0.1 + rng_unit()); break;
      case 1:
        o = box_new(&mem, c, v3_add(c, v3(rng_unit(), rng_unit(), 0.4)));
        break;
      case 2: o = triangle_new(&mem, p, &degenerate); break;
      case 3: {
        vec3 q[5] = {c, v3_add(c, v3(1, 0, 0.2)), v3_add(c, v3(1, 1, 0.4)),
                     v3_add(c, v3(0, 1, 0.2)), c};
        o = polygon_new(&mem, q, 5, &degenerate);
        break;
      }
      default: {
        o = test_mesh_object(&mem, &s, false);
        xform t;
        xform_identity(&t);
        xform_scale(&t, v3(0.5 + rng_unit(), 0.5, 1));
        xform_translate(&t, c);
        object_transform(&mem, o, &t);
        break;
      }
      }
      o->id = (uint32_t)i;
      objs[i] = o;
      assert_true(object_bounds(o, &boxes[i]));
    }
    bvh tree;
    bvh_build(&tree, objs, boxes, N);
    grid cells;
    grid_build(&cells, objs, boxes, N);
    for (int k = 0; k < 25000; k++) {
      ray r = {
          v3(25 * rng_unit() - 2, 25 * rng_unit() - 2, 25 * rng_unit() - 2),
          rng_direction()};
      hit a, best = {0};
      bool fa = bvh_intersect(&tree, &r, 1e-4, 1e7, 0, &a);
      bool fb = false;
      for (int i = 0; i < N; i++) {
        hit tmp;
        double limit = fb ? nextafter(best.t, INFINITY) : 1e7;
        if (object_intersect(objs[i], &r, 1e-4, limit, &tmp) &&
            hit_before(&tmp, objs[i], fb ? &best : NULL)) {
          tmp.top_id = objs[i]->id;
          best = tmp;
          fb = true;
        }
      }
      if (fa != fb || (fa && (a.t != best.t || a.top_id != best.top_id)))
        fail_msg("scene %d ray %d (seed %u): bvh %d %.17g #%u, brute %d "
                 "%.17g #%u",
                 scene, k, seed, fa, fa ? a.t : 0, fa ? a.top_id : 0, fb,
                 fb ? best.t : 0, fb ? best.top_id : 0);
      hit g;
      bool fg = grid_intersect(&cells, &r, 1e-4, 1e7, 0, &g);
      if (fg != fb || (fg && (g.t != best.t || g.top_id != best.top_id)))
        fail_msg("scene %d ray %d (seed %u): grid %d %.17g #%u, brute %d "
                 "%.17g #%u",
                 scene, k, seed, fg, fg ? g.t : 0, fg ? g.top_id : 0, fb,
                 fb ? best.t : 0, fb ? best.top_id : 0);
    }
    bvh_free(&tree);
    grid_free(&cells);
  }
  test_mesh_free(&s);
}

/* The grid on the hard cases of a walk: a flat scene (one axis has a
 * single cell of zero size), rays along the axes and through cell
 * corners, coincident objects (ties), rays starting inside the grid and
 * objects much larger than a cell; against testing every object. */
static void grid_matches_brute_force(void **state) {
  (void)state;
  unsigned seed = 1618;
  rng_seed(seed);
  enum { N = 400 };
  const object *objs[N];
  bbox boxes[N];
  for (int flat = 0; flat < 2; flat++) {
    for (int i = 0; i < N; i++) {
      /* on a lattice of whole numbers, so boxes share faces and corners */
      vec3 c = v3((int)(10 * rng_unit()), flat ? 0 : (int)(10 * rng_unit()),
                  (int)(10 * rng_unit()));
      object *o;
      bool degenerate;
      if (i % 4 == 0) {
        vec3 p[3] = {c, v3_add(c, v3(1, 0, 0)), v3_add(c, v3(0, 0, 1))};
        o = triangle_new(&mem, p, &degenerate);
      } else if (i % 4 == 1 && !flat) {
        o = box_new(&mem, c, v3_add(c, v3(1, 1, 1)));
      } else if (i % 4 == 2 && i % 40 == 2 && !flat) {
        o = sphere_new(&mem, c, 4); /* large */
      } else {
        vec3 q[5] = {c, v3_add(c, v3(1, 0, 0)), v3_add(c, v3(1, 0, 1)),
                     v3_add(c, v3(0, 0, 1)), c};
        o = polygon_new(&mem, q, 5, &degenerate);
      }
      o->id = (uint32_t)i;
      objs[i] = o;
      assert_true(object_bounds(o, &boxes[i]));
    }
    grid cells;
    grid_build(&cells, objs, boxes, N);
    for (int k = 0; k < 20000; k++) {
      ray r;
      if (k % 2) {
        /* along an axis, from a lattice point or the middle of a cell */
        double off = k % 4 == 1 ? 0 : 0.5;
        vec3 o = v3((int)(12 * rng_unit()) - 1 + off,
                    flat ? 2 - 4 * (k % 8 < 4) : (int)(12 * rng_unit()) - 1,
                    (int)(12 * rng_unit()) - 1 + off);
        int a = flat ? 1 : k % 3;
        double d[3] = {0, 0, 0};
        d[a] = k % 8 < 4 ? -1 : 1;
        r = (ray){o, v3(d[0], d[1], d[2])};
      } else {
        r = (ray){
            v3(14 * rng_unit() - 2, 14 * rng_unit() - 2, 14 * rng_unit() - 2),
            rng_direction()};
      }
      hit g, best = {0};
      bool fg = grid_intersect(&cells, &r, 1e-4, 1e7, 0, &g);
      bool fb = false;
      for (int i = 0; i < N; i++) {
        hit tmp;
        double limit = fb ? nextafter(best.t, INFINITY) : 1e7;
        if (object_intersect(objs[i], &r, 1e-4, limit, &tmp) &&
            hit_before(&tmp, objs[i], fb ? &best : NULL)) {
          tmp.top_id = objs[i]->id;
          best = tmp;
          fb = true;
        }
      }
      if (fg != fb || (fg && (g.t != best.t || g.top_id != best.top_id)))
        fail_msg("flat %d ray %d (seed %u): grid %d %.17g #%u, brute %d "
                 "%.17g #%u",
                 flat, k, seed, fg, fg ? g.t : 0, fg ? g.top_id : 0, fb,
                 fb ? best.t : 0, fb ? best.top_id : 0);
    }
    grid_free(&cells);
  }
}

/* The first-hit buffer: rays from the camera's location, through random
 * points of its window, through tile corners (where a ray's tile is
 * decided by rounding) and outside it, in scenes with objects around and
 * behind the camera and across its plane; every ray it answers gets the
 * nearest hit and tie winner that testing every object gives, and the
 * rays outside the window are left to the hierarchy. */
static void first_hit_buffer_matches_brute_force(void **state) {
  (void)state;
  unsigned seed = 4711;
  rng_seed(seed);
  enum { N = 300, W = 64, H = 48, TILE = 8 };
  const object *objs[N];
  bbox boxes[N];
  vec3 loc = v3(0.5, 1, -6), right = v3(4.0 / 3, 0, 0.2), up = v3(0, 1, 0.1),
       dir = v3(0.1, -0.1, 1.5);
  for (int i = 0; i < N; i++) {
    vec3 c = v3(16 * rng_unit() - 8, 16 * rng_unit() - 8, 20 * rng_unit() - 9);
    object *o;
    bool degenerate;
    vec3 p[3] = {c, v3_add(c, rng_direction()), v3_add(c, rng_direction())};
    switch (i % 37 == 0 ? 3 : i % 3) {
    case 0: o = sphere_new(&mem, c, 0.2 + rng_unit()); break;
    case 1: o = triangle_new(&mem, p, &degenerate); break;
    case 2: o = box_new(&mem, c, v3_add(c, v3(1, 0.5, 1))); break;
    default: { /* from behind the camera to far in front: always tested */
      vec3 q[3] = {v3_add(loc, v3(rng_signed(), rng_signed(), -1)),
                   v3_add(loc, v3(3 * rng_signed(), 2 * rng_signed(), 8)),
                   v3_add(loc, v3(3 * rng_signed(), 2 * rng_signed(), 8))};
      o = triangle_new(&mem, q, &degenerate);
      break;
    }
    }
    o->id = (uint32_t)i;
    objs[i] = o;
    assert_true(object_bounds(o, &boxes[i]));
  }
  hitbuf hb;
  hitbuf_build(&hb, objs, boxes, N, loc, right, up, dir, W, H, TILE);
  int answered = 0;
  for (int k = 0; k < 60000; k++) {
    double x, y;
    if (k % 3 == 0) { /* a tile corner */
      x = (int)(rng_unit() * (W / TILE + 1)) / (double)(W / TILE) - 0.5;
      y = (int)(rng_unit() * (H / TILE + 1)) / (double)(H / TILE) - 0.5;
    } else {
      x = 1.4 * rng_unit() - 0.7, y = 1.4 * rng_unit() - 0.7;
    }
    vec3 d = v3_add(dir, v3_add(v3_scale(right, x), v3_scale(up, y)));
    if (k % 11 == 0) d = v3_scale(d, -1); /* behind: never answered */
    ray r = {loc, k % 2 ? v3_norm(d) : d};
    hit a, best = {0};
    bool fa;
    if (!hitbuf_intersect(&hb, &r, 1e-4, 1e7, 0, &a, &fa)) {
      if (fabs(x) < 0.5 - 1e-9 && fabs(y) < 0.5 - 1e-9 && k % 11)
        fail_msg("ray %d (seed %u) in the window was not answered", k, seed);
      continue;
    }
    answered++;
    bool fb = false;
    for (int i = 0; i < N; i++) {
      hit tmp;
      double limit = fb ? nextafter(best.t, INFINITY) : 1e7;
      if (object_intersect(objs[i], &r, 1e-4, limit, &tmp) &&
          hit_before(&tmp, objs[i], fb ? &best : NULL)) {
        tmp.top_id = objs[i]->id;
        best = tmp;
        fb = true;
      }
    }
    if (fa != fb || (fa && (a.t != best.t || a.top_id != best.top_id)))
      fail_msg("ray %d (seed %u): buffer %d %.17g #%u, brute %d %.17g #%u", k,
               seed, fa, fa ? a.t : 0, fa ? a.top_id : 0, fb, fb ? best.t : 0,
               fb ? best.top_id : 0);
  }
  assert_true(answered > 30000);
  ray off = {v3_add(loc, v3(1e-9, 0, 0)), dir}; /* not from the camera */
  hit h;
  bool f;
  assert_false(hitbuf_intersect(&hb, &off, 1e-4, 1e7, 0, &h, &f));
  hitbuf_free(&hb);
}

/* ---- Polygons --------------------------------------------------------- */

typedef bool (*poly_test)(const polygon2d *p, double x, double y);

static polygon2d outline(const double (*pt)[2], uint32_t n) {
  polygon2d p;
  polygon2d_build(&mem, pt, n, &p);
  return p;
}

/* A square with a square hole (two loops), an L (concave) and a
 * pentagram (self-crossing: its centre is outside by the even-odd rule):
 * the general tests agree with each other off the edges, the half-plane
 * test only where every loop is convex. */
static void polygon_tests_agree(void **state) {
  (void)state;
  static const double holed[][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0},
                                    {1, 1}, {3, 1}, {3, 3}, {1, 3}, {1, 1}};
  static const double ell[][2] = {{0, 0}, {4, 0}, {4, 1}, {1, 1},
                                  {1, 4}, {0, 4}, {0, 0}};
  double star[6][2];
  for (int i = 0; i < 5; i++) {
    double th = M_PI / 2 + 4 * M_PI * i / 5;
    star[i][0] = 2 + 2 * cos(th), star[i][1] = 2 + 2 * sin(th);
  }
  star[5][0] = star[0][0], star[5][1] = star[0][1];
  polygon2d p[3] = {outline(holed, 10), outline(ell, 7), outline(star, 6)};
  assert_int_equal(p[0].n_loops, 2);
  assert_int_equal(p[1].n_loops, 1);
  /* known answers */
  assert_true(polygon_in_crossings(&p[0], 0.5, 0.5));
  assert_false(polygon_in_crossings(&p[0], 2, 2));  /* in the hole */
  assert_false(polygon_in_crossings(&p[1], 2, 2));  /* in the L's notch */
  assert_false(polygon_in_crossings(&p[2], 2, 2));  /* the star's centre */
  assert_true(polygon_in_crossings(&p[2], 2, 3.6)); /* a point of it */
  const poly_test general[] = {polygon_in_crossings, polygon_in_anglesum,
                               polygon_in_raycast};
  unsigned seed = 5150;
  rng_seed(seed);
  int halfplane_wrong[3] = {0, 0, 0};
  for (int k = 0; k < 30000; k++) {
    double x = 5 * rng_unit() - 0.5, y = 5 * rng_unit() - 0.5;
    for (int q = 0; q < 3; q++) {
      bool want = polygon_in_crossings(&p[q], x, y);
      for (int g = 1; g < 3; g++)
        if (general[g](&p[q], x, y) != want)
          fail_msg("polygon %d, point %g %g (seed %u): test %d disagrees", q, x,
                   y, seed, g);
      halfplane_wrong[q] += polygon_in_halfplanes(&p[q], x, y) != want;
    }
  }
  assert_int_equal(halfplane_wrong[0], 0); /* convex loops */
  assert_true(halfplane_wrong[1] > 0);     /* the L is not convex */
  assert_true(halfplane_wrong[2] > 0);
}

/* Four squares around a point: a point on an edge two of them share, or
 * on the vertex all four share, is in at least one, so nothing shows
 * through between adjacent polygons.  (POV-Ray's crossings test counts a
 * point on a vertical edge as in both squares beside it, and one on a
 * level edge in one.) */
static void polygon_shared_edges_belong_to_one(void **state) {
  (void)state;
  double sq[4][5][2];
  for (int s = 0; s < 4; s++) {
    double x0 = s % 2, y0 = s / 2;
    double c[5][2] = {
        {x0, y0}, {x0 + 1, y0}, {x0 + 1, y0 + 1}, {x0, y0 + 1}, {x0, y0}};
    memcpy(sq[s], c, sizeof c);
  }
  double pts[][2] = {{1, 0.5}, {0.5, 1}, {1, 1.5}, {1.5, 1}, {1, 1}};
  for (unsigned i = 0; i < sizeof pts / sizeof pts[0]; i++) {
    int n = 0;
    for (int s = 0; s < 4; s++) {
      polygon2d p = outline((const double(*)[2])sq[s], 5);
      n += polygon_in_crossings(&p, pts[i][0], pts[i][1]);
    }
    if (n < 1) fail_msg("point %u is in no square", i);
  }
}

/* POV-Ray's closing rule and the shape: the unclosed list gets its first
 * point appended; a ray through the hole misses, one through the ring
 * hits; collinear points make a polygon that is never hit. */
static void polygon_shape(void **state) {
  (void)state;
  vec3 pts[11] = {v3(0, 0, 0), v3(4, 0, 0), v3(4, 4, 0),
                  v3(0, 4, 0), v3(0, 0, 0), v3(1, 1, 0),
                  v3(3, 1, 0), v3(3, 3, 0), v3(1, 3, 0)};
  uint32_t n = 9;
  assert_true(polygon_close(pts, &n));
  assert_int_equal(n, 10);
  near(pts[9].x, 1, 0), near(pts[9].y, 1, 0);
  bool degenerate;
  object *o = polygon_new(&mem, pts, n, &degenerate);
  assert_false(degenerate);
  hit h;
  ray ring = {v3(0.5, 0.5, -2), v3(0, 0, 1)};
  ray hole = {v3(2, 2, -2), v3(0, 0, 1)};
  assert_true(object_intersect(o, &ring, 1e-4, 1e7, &h));
  near(h.t, 2, 1e-12);
  assert_false(object_intersect(o, &hole, 1e-4, 1e7, &h));
  vec3 nn = object_normal(o, v3(0.5, 0.5, 0), &h);
  near(fabs(nn.z), 1, 1e-12);
  vec3 line[4] = {v3(0, 0, 0), v3(1, 1, 1), v3(2, 2, 2), v3(0, 0, 0)};
  object *bad = polygon_new(&mem, line, 4, &degenerate);
  assert_true(degenerate);
  ray any = {v3(1, 1, -1), v3(0, 0, 1)};
  assert_false(object_intersect(bad, &any, 1e-4, 1e7, &h));
}

/* ---- Smooth normals and texture weights ------------------------------ */

/* POV-Ray's texture weight of a corner is the barycentric weight on a
 * triangle of ordinary size; on a very small one its determinants fall
 * below its EPSILON and the weight is 1. */
static void texture_weights(void **state) {
  (void)state;
  unsigned seed = 8;
  rng_seed(seed);
  for (int k = 0; k < 10000; k++) {
    vec3 a = rng_direction(), b = rng_direction(), c = rng_direction();
    double w[3];
    vec3 p =
        v3_add(v3_scale(a, 0.2), v3_add(v3_scale(b, 0.3), v3_scale(c, 0.5)));
    if (!tri_weights(a, b, c, p, w)) continue;
    if (v3_len(v3_cross(v3_sub(b, a), v3_sub(c, a))) < 0.3) continue;
    near(tri_texture_weight(p, a, b, c), 0.2, 1e-9);
    near(tri_texture_weight(p, b, c, a), 0.3, 1e-9);
    near(tri_texture_weight(p, c, a, b), 0.5, 1e-9);
  }
  vec3 a = v3(0, 0, 0), b = v3(1e-6, 0, 0), c = v3(0, 1e-6, 0);
  near(tri_texture_weight(v3(2e-7, 2e-7, 0), a, b, c), 1, 0);
}

static void mesh_normals_and_textures(void **state) {
  (void)state;
  mesh_build *b = mesh_build_new();
  texture t[3];
  memset(t, 0, sizeof t);
  vec3 p[3] = {v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0)};
  vec3 n[3] = {v3(0, 0, 1), v3(1, 0, 1), v3(0, 1, 1)};
  uint32_t vi[3], ni[3];
  int32_t ti[3];
  for (int k = 0; k < 3; k++) {
    vi[k] = mesh_build_vertex(b, p[k]);
    ni[k] = mesh_build_normal(b, v3_norm(n[k]));
    ti[k] = (int32_t)mesh_build_texture(b, &t[k]);
  }
  assert_int_equal(mesh_build_vertex(b, v3(1, 0, 0)), vi[1]); /* shared */
  mesh_build_face(b, vi, ni, NULL, ti);
  uint32_t degenerate;
  object *o = mesh_finish(&mem, b, &degenerate);
  mesh_build_free(b);
  hit h;
  ray r = {v3(0.999999, 1e-7, 1), v3(0, 0, -1)};
  assert_true(object_intersect(o, &r, 1e-4, 1e7, &h));
  vec3 at_b = object_normal(o, v3(0.999999, 1e-7, 0), &h);
  near(at_b.x, v3_norm(n[1]).x, 1e-5);
  vec3 mid = object_normal(o, v3(1.0 / 3, 1.0 / 3, 0), &h);
  vec3 want =
      v3_norm(v3_add(v3_add(v3_norm(n[0]), v3_norm(n[1])), v3_norm(n[2])));
  near(mid.x, want.x, 1e-6), near(mid.y, want.y, 1e-6);
  const texture *tex[SHAPE_MAX_TEXTURES];
  double w[SHAPE_MAX_TEXTURES];
  assert_int_equal(object_textures(o, v3(0.2, 0.3, 0), &h, tex, w), 3);
  assert_ptr_equal(tex[0], &t[0]);
  near(w[0], 0.5, 1e-9), near(w[1], 0.2, 1e-9), near(w[2], 0.3, 1e-9);
}

/* Copies of a mesh share its data (a mesh instanced a thousand times is
 * stored once); a moved copy is hit where it was moved to, and the
 * original stays where it was. */
static void mesh_copies_share_data(void **state) {
  (void)state;
  test_mesh s = uv_sphere(16, 8);
  object *o = test_mesh_object(&mem, &s, false);
  object *c = object_copy(&mem, o);
  xform t;
  xform_identity(&t);
  xform_translate(&t, v3(10, 0, 0));
  object_transform(&mem, c, &t);
  assert_ptr_equal(mesh_data_of(c), mesh_data_of(o));
  hit h;
  ray at_copy = {v3(10, 0, -5), v3(0, 0, 1)};
  assert_true(object_intersect(c, &at_copy, 1e-4, 1e7, &h));
  near(h.t, 4, 2e-2); /* the tessellated sphere is inside the unit one */
  assert_false(object_intersect(o, &at_copy, 1e-4, 1e7, &h));
  ray at_orig = {v3(0, 0, -5), v3(0, 0, 1)};
  assert_true(object_intersect(o, &at_orig, 1e-4, 1e7, &h));
  assert_false(object_intersect(c, &at_orig, 1e-4, 1e7, &h));
  test_mesh_free(&s);
}

/* What CSG sees of a mesh, as in POV-Ray: every hit of a solid mesh
 * (inside_vector) or of one with hierarchy off, only the nearest of a
 * hollow mesh with its hierarchy on. */
static void mesh_hits_for_csg(void **state) {
  (void)state;
  test_mesh s = uv_sphere(16, 8);
  object *hollow = test_mesh_object(&mem, &s, false);
  object *solid = test_mesh_object(&mem, &s, true);
  object *flat = test_mesh_object(&mem, &s, false);
  mesh_set_hierarchy(flat, false);
  ray r = {v3(0.01, 0.02, -5), v3(0, 0, 1)};
  hit out[SHAPE_MAX_HITS];
  assert_int_equal(object_all_hits(hollow, &r, 1e-4, 1e7, out, 8), 1);
  near(out[0].t, 4, 2e-2);
  assert_int_equal(object_all_hits(solid, &r, 1e-4, 1e7, out, 8), 2);
  assert_true(out[0].t < out[1].t);
  near(out[1].t, 6, 2e-2);
  assert_int_equal(object_all_hits(flat, &r, 1e-4, 1e7, out, 8), 2);
  test_mesh_free(&s);
}

/* uv_mapping on a mesh with uv coordinates: the corners' uv interpolated
 * by the barycentric weights of the point; a triangle without them is
 * <0, 0> everywhere (in a mesh too, as POV-Ray renders it). */
static void mesh_uv_coordinates(void **state) {
  (void)state;
  vec3 p[3] = {v3(0, 0, 0), v3(2, 0, 0), v3(0, 2, 0)};
  for (int kind = 0; kind < 2; kind++) {
    mesh_build *b = mesh_build_new();
    for (int k = 0; k < 3; k++) mesh_build_push_vertex(b, p[k]);
    uint32_t f[3] = {0, 1, 2};
    if (kind == 0) {
      mesh_build_push_uv(b, 0.25, 0.5);
      mesh_build_push_uv(b, 0.75, 0.5);
      mesh_build_push_uv(b, 0.25, 1);
      b->fuv = b->f; /* indexed like the vertices */
      b->fuv_is_f = true;
    }
    mesh_build_push_face(b, f);
    if (kind == 0) b->fuv = b->f;
    uint32_t degenerate;
    object *o = mesh_finish(&mem, b, &degenerate);
    mesh_build_free(b);
    hit h;
    ray r = {v3(0.5, 0.5, -1), v3(0, 0, 1)};
    assert_true(object_intersect(o, &r, 1e-4, 1e7, &h));
    double u, v;
    assert_true(object_uv(o, v3(0.5, 0.5, 0), &h, &u, &v));
    /* weights of the corners at (0.5, 0.5): 0.5, 0.25, 0.25 */
    static const double want[2][2] = {{0.375, 0.625}, {0, 0}};
    near(u, want[kind][0], 1e-7);
    near(v, want[kind][1], 1e-7);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(methods_hit_the_inside),
      cmocka_unit_test(methods_agree_inside),
      cmocka_unit_test(methods_include_edges_and_vertices),
      cmocka_unit_test(methods_skip_degenerate),
      cmocka_unit_test(methods_miss_parallel_rays),
      cmocka_unit_test(watertight_tie_rule_claims_once),
      cmocka_unit_test(closed_mesh_has_no_leaks),
      cmocka_unit_test(axis_aligned_mesh_has_no_leaks),
      cmocka_unit_test(closed_mesh_inside_test),
      cmocka_unit_test(mesh_hierarchy_matches_brute_force),
      cmocka_unit_test(scene_hierarchy_matches_brute_force),
      cmocka_unit_test(grid_matches_brute_force),
      cmocka_unit_test(first_hit_buffer_matches_brute_force),
      cmocka_unit_test(polygon_tests_agree),
      cmocka_unit_test(polygon_shared_edges_belong_to_one),
      cmocka_unit_test(polygon_shape),
      cmocka_unit_test(texture_weights),
      cmocka_unit_test(mesh_normals_and_textures),
      cmocka_unit_test(mesh_copies_share_data),
      cmocka_unit_test(mesh_hits_for_csg),
      cmocka_unit_test(mesh_uv_coordinates),
  };
  int rc = cmocka_run_group_tests(tests, NULL, NULL);
  arena_free(&mem);
  return rc;
}
