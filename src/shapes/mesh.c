/* mesh and mesh2: the shape, its hierarchy and its building (mesh.h).
 *
 * Rays are carried into mesh space by the object; the mesh's own
 * hierarchy over its triangles (accel/bvh.c's core, leaves in triangle
 * order) finds the candidates, and the watertight test (triangle.h)
 * decides each, so that no ray slips between two triangles.  POV-Ray's
 * tolerances are measured along the unit direction in mesh space; the
 * direction given here is not of unit length, so they are scaled by it. */
#include "shapes/mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shapes/triangle.h"
#include "util/arena.h"
#include "util/pair.h"

/* Hits closer than this (along the unit direction in mesh space) are the
 * surface the ray starts on: POV-Ray's DEPTH_TOLERANCE for meshes. */
#define MESH_TOLERANCE 1e-6
/* Hits farther than this are dropped (POV-Ray's MAX_DISTANCE); the inside
 * test counts crossings up to it. */
#define MESH_MAX_DISTANCE 1e7
/* POV-Ray's EPSILON: vertex normals closer than this (squared
 * difference) make a flat triangle; an inside_vector with every
 * component below it is none. */
#define MESH_EPSILON 1e-10
/* mesh2 reserves at most this many items before it has seen them, so that
 * a wrong count cannot ask for all the memory at once. */
#define MESH_RESERVE_MAX (1u << 20)

/* The object's own part: the shared data and its textures (moved with
 * the object, so not shared once moved). */
typedef struct mesh {
  const mesh_data *d;
  texture **tex;
  /* hierarchy off: CSG sees every hit of a hollow mesh (see
     mesh_all_hits) */
  bool flat_list;
} mesh;

static inline vec3 vertex(const mesh_data *d, uint32_t i) {
  const float *p = d->v[i];
  return v3(p[0], p[1], p[2]);
}

static inline vec3 normal_at(const mesh_data *d, uint32_t i) {
  const float *p = d->n[i];
  return v3(p[0], p[1], p[2]);
}

/* ---- Tracing ---------------------------------------------------------- */

/* One ray's walk through a mesh's hierarchy. */
typedef struct mesh_walk {
  const mesh_data *d;
  const ray *r;
  tri_ray tr;
  double tmin;
  /* tr and tmin set up: on the first leaf (a ray that meets no leaf
     needs neither) */
  bool ready;
  hit *nearest; /* nearest hit: the best so far */
  hit *out;     /* every hit: kept up to max, the nearest ones */
  int n, max;
  unsigned crossings; /* the inside test */
} mesh_walk;

/* The smallest distance along r that counts, from POV-Ray's tolerance
 * along the unit direction. */
static double near_limit(const ray *r, double tmin) {
  return fmax(tmin, MESH_TOLERANCE / v3_len(r->d));
}

/* Sets up the walk's triangle test, tmin being the caller's. */
static inline void walk_ready(mesh_walk *w) {
  if (w->ready) return;
  w->tmin = near_limit(w->r, w->tmin);
  tri_ray_setup(&w->tr, w->r);
  w->ready = true;
}

static bool leaf_nearest(void *ctx, uint32_t first, uint32_t count,
                         double *tmax) {
  mesh_walk *w = ctx;
  walk_ready(w);
  const mesh_data *d = w->d;
  bool any = false;
  for (uint32_t i = first; i < first + count; i++) {
    const uint32_t *t = d->tri[i];
    tri_hit th;
    if (tri_hit_sheared(&w->tr, tri_shear_f(&w->tr, d->v[t[0]]),
                        tri_shear_f(&w->tr, d->v[t[1]]),
                        tri_shear_f(&w->tr, d->v[t[2]]), w->tmin, *tmax, &th)) {
      *tmax = th.t;
      w->nearest->t = th.t;
      w->nearest->part = (int)i;
      any = true;
    }
  }
  return any;
}

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define MESH_AVX 1

/* A corner of a leaf's four triangles (its lanes), sheared as tri_shear_f
 * does, in the same operations, so to the same bits. */
typedef struct lanes_sheared {
  __m256d x, y, z;
} lanes_sheared;

__attribute__((target("avx"))) static inline lanes_sheared
shear_lanes(const tri_ray *tr, const float *p0, const float *p1,
            const float *p2, const float *p3) {
  /* each load takes one float past the vertex (the array has room) */
  __m128 r[4] = {_mm_loadu_ps(p0), _mm_loadu_ps(p1), _mm_loadu_ps(p2),
                 _mm_loadu_ps(p3)};
  _MM_TRANSPOSE4_PS(r[0], r[1], r[2], r[3]);
  __m256d z =
      _mm256_sub_pd(_mm256_cvtps_pd(r[tr->kz]), _mm256_set1_pd(tr->o[2]));
  __m256d x = _mm256_sub_pd(
      _mm256_sub_pd(_mm256_cvtps_pd(r[tr->kx]), _mm256_set1_pd(tr->o[0])),
      _mm256_mul_pd(_mm256_set1_pd(tr->sx), z));
  __m256d y = _mm256_sub_pd(
      _mm256_sub_pd(_mm256_cvtps_pd(r[tr->ky]), _mm256_set1_pd(tr->o[1])),
      _mm256_mul_pd(_mm256_set1_pd(tr->sy), z));
  return (lanes_sheared){x, y, z};
}

/* tri_edge in four lanes, without its exact second look: *doubt gains
 * the lanes that would need it. */
__attribute__((target("avx"))) static inline __m256d
edge_lanes(lanes_sheared p, lanes_sheared q, __m256d *doubt) {
  const __m256d abs = _mm256_castsi256_pd(_mm256_set1_epi64x(INT64_MAX));
  __m256d ab = _mm256_mul_pd(q.x, p.y), cd = _mm256_mul_pd(q.y, p.x);
  __m256d f = _mm256_sub_pd(ab, cd);
  __m256d bound = _mm256_mul_pd(
      _mm256_set1_pd(TRI_EDGE_DOUBT),
      _mm256_add_pd(_mm256_and_pd(ab, abs), _mm256_and_pd(cd, abs)));
  *doubt = _mm256_or_pd(
      *doubt, _mm256_cmp_pd(_mm256_and_pd(f, abs), bound, _CMP_LE_OQ));
  return f;
}

/* leaf_nearest with the leaf's triangles (at most four) in four AVX
 * lanes: the same arithmetic on each lane as tri_hit_sheared's, so the
 * same distances, and of equal ones the first triangle's, as the loop
 * keeps.  A leaf where an edge function is too near zero for its plain
 * sign is left to leaf_nearest. */
__attribute__((target("avx"))) static bool
leaf_nearest_avx(void *ctx, uint32_t first, uint32_t count, double *tmax) {
  mesh_walk *w = ctx;
  walk_ready(w);
  const mesh_data *d = w->d;
  const uint32_t(*t)[3] = d->tri + first;
  /* lanes past count repeat the first triangle and are not looked at */
  uint32_t k1 = count > 1, k2 = count > 2 ? 2 : 0, k3 = count > 3 ? 3 : 0;
  lanes_sheared A = shear_lanes(&w->tr, d->v[t[0][0]], d->v[t[k1][0]],
                                d->v[t[k2][0]], d->v[t[k3][0]]);
  lanes_sheared B = shear_lanes(&w->tr, d->v[t[0][1]], d->v[t[k1][1]],
                                d->v[t[k2][1]], d->v[t[k3][1]]);
  lanes_sheared C = shear_lanes(&w->tr, d->v[t[0][2]], d->v[t[k1][2]],
                                d->v[t[k2][2]], d->v[t[k3][2]]);
  __m256d doubt = _mm256_setzero_pd();
  __m256d u = edge_lanes(B, C, &doubt), v = edge_lanes(C, A, &doubt),
          e = edge_lanes(A, B, &doubt);
  int lanes = (1 << count) - 1;
  if (_mm256_movemask_pd(doubt) & lanes)
    return leaf_nearest(ctx, first, count, tmax);
  const __m256d zero = _mm256_setzero_pd();
  __m256d below = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(u, zero, _CMP_LT_OQ),
                                            _mm256_cmp_pd(v, zero, _CMP_LT_OQ)),
                               _mm256_cmp_pd(e, zero, _CMP_LT_OQ));
  __m256d above = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(u, zero, _CMP_GT_OQ),
                                            _mm256_cmp_pd(v, zero, _CMP_GT_OQ)),
                               _mm256_cmp_pd(e, zero, _CMP_GT_OQ));
  __m256d det = _mm256_add_pd(_mm256_add_pd(u, v), e);
  __m256d out = _mm256_or_pd(_mm256_and_pd(below, above),
                             _mm256_cmp_pd(det, zero, _CMP_EQ_OQ));
  int in = ~_mm256_movemask_pd(out) & lanes;
  if (!in) return false;
  __m256d dist = _mm256_div_pd(
      _mm256_mul_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(u, A.z),
                                                _mm256_mul_pd(v, B.z)),
                                  _mm256_mul_pd(e, C.z)),
                    _mm256_set1_pd(w->tr.sz)),
      det);
  __m256d ok =
      _mm256_and_pd(_mm256_cmp_pd(dist, _mm256_set1_pd(w->tmin), _CMP_GT_OQ),
                    _mm256_cmp_pd(dist, _mm256_set1_pd(*tmax), _CMP_LT_OQ));
  in &= _mm256_movemask_pd(ok);
  if (!in) return false;
  double ts[4];
  _mm256_storeu_pd(ts, dist);
  int best = __builtin_ctz((unsigned)in);
  for (int k = best + 1; k < (int)count; k++)
    if ((in >> k & 1) && ts[k] < ts[best]) best = k;
  *tmax = ts[best];
  w->nearest->t = ts[best];
  w->nearest->part = (int)(first + (uint32_t)best);
  return true;
}
#endif

/* Keeps the max nearest hits (in no order). */
static void keep_hit(mesh_walk *w, double t, uint32_t tri) {
  if (w->n < w->max) {
    w->out[w->n++] = (hit){.t = t, .part = (int)tri};
    return;
  }
  int far = 0;
  for (int k = 1; k < w->n; k++)
    if (w->out[k].t > w->out[far].t) far = k;
  if (t < w->out[far].t) w->out[far] = (hit){.t = t, .part = (int)tri};
}

/* Every crossing, each counted once: a ray through a shared edge crosses
 * the surface once, not once per triangle. */
static bool leaf_crossings(void *ctx, uint32_t first, uint32_t count,
                           double *tmax) {
  mesh_walk *w = ctx;
  const mesh_data *d = w->d;
  for (uint32_t i = first; i < first + count; i++) {
    const uint32_t *t = d->tri[i];
    double th;
    if (!tri_cross_sheared(&w->tr, tri_shear_f(&w->tr, d->v[t[0]]),
                           tri_shear_f(&w->tr, d->v[t[1]]),
                           tri_shear_f(&w->tr, d->v[t[2]]), w->tmin, *tmax,
                           &th))
      continue;
    w->crossings++;
    if (w->out) keep_hit(w, th, i);
  }
  return false; /* *tmax stays: every leaf on the way counts */
}

static bool mesh_intersect(const object *o, const ray *r, double tmin,
                           double tmax, hit *h) {
  const mesh_data *d = ((const mesh *)o->shape)->d;
  if (!d->n_tris) return false;
  mesh_walk w = {.d = d, .r = r, .tmin = tmin, .nearest = h};
  if (d->wide) {
    bvh_leaf_fn leaf = leaf_nearest;
#ifdef MESH_AVX
    if (bvh4_avx()) leaf = leaf_nearest_avx;
#endif
    /* the boxes are met from the caller's tmin (the limit is not known
       before the first leaf) */
    return bvh4_traverse(d->wide, r, tmin, tmax, leaf, &w);
  }
  walk_ready(&w);
  return bvh_traverse(d->nodes, r, w.tmin, tmax, leaf_nearest, &w);
}

/* Is the hit at distance t along r (mesh space) kept by the object's
 * clipped_by objects, which are in world space? */
static bool clip_keeps(const object *o, const ray *r, double t) {
  vec3 p = v3_madd(r->o, r->d, t);
  if (o->trans) p = xform_point(o->trans, p);
  for (uint32_t i = 0; i < object_n_clip(o); i++)
    if (!object_inside(o->more->clip[i], p)) return false;
  return true;
}

/* POV-Ray gives CSG only the nearest hit of a mesh without inside_vector
 * whose hierarchy is on (the default): the nearest one its clipped_by
 * keeps; every hit when the mesh is solid or `hierarchy off` is given.
 * So a difference with a hollow mesh shows no back faces through its
 * holes, and a clipped one does. */
static int mesh_all_hits(const object *o, const ray *r, double tmin,
                         double tmax, hit *out, int max) {
  const mesh *m = o->shape;
  const mesh_data *d = m->d;
  if (!d->n_tris || max <= 0) return 0;
  bool nearest_only = !d->solid && !m->flat_list;
  if (nearest_only && !object_n_clip(o))
    return mesh_intersect(o, r, tmin, tmax, out);
  hit cand[SHAPE_MAX_HITS], all[SHAPE_MAX_HITS];
  mesh_walk w = {
      .d = d, .tmin = near_limit(r, tmin), .out = cand, .ready = true};
  w.max = nearest_only || max > SHAPE_MAX_HITS ? SHAPE_MAX_HITS : max;
  tri_ray_setup(&w.tr, r);
  bvh_traverse(d->nodes, r, w.tmin, tmax, leaf_crossings, &w);
  if (!nearest_only) return shape_emit_hits(cand, w.n, w.tmin, tmax, out, max);
  int n = shape_emit_hits(cand, w.n, w.tmin, tmax, all, SHAPE_MAX_HITS);
  for (int i = 0; i < n; i++)
    if (clip_keeps(o, r, all[i].t)) {
      out[0] = all[i];
      return 1;
    }
  return 0;
}

/* inside_vector: a point is inside when a ray from it along the vector
 * crosses the surface an odd number of times.  The vector is a world
 * direction, as in POV-Ray, so it is carried into mesh space here (the
 * one place a shape looks at its object's transform). */
static bool mesh_inside(const object *o, vec3 p) {
  const mesh_data *d = ((const mesh *)o->shape)->d;
  if (!d->solid || !d->n_tris) return false;
  ray r = {p, o->trans ? xform_inv_dir(o->trans, d->inside) : d->inside};
  mesh_walk w = {.d = d, .tmin = near_limit(&r, 0), .ready = true};
  tri_ray_setup(&w.tr, &r);
  bvh_traverse(d->nodes, &r, w.tmin, MESH_MAX_DISTANCE, leaf_crossings, &w);
  return w.crossings & 1;
}

/* Smooth when the triangle has vertex normals that differ (POV-Ray's
 * test); then the normals interpolated by the barycentric weights of p,
 * else the face normal. */
static vec3 mesh_normal(const object *o, vec3 p, const hit *h) {
  const mesh_data *d = ((const mesh *)o->shape)->d;
  uint32_t i = (uint32_t)h->part;
  const uint32_t *t = d->tri[i];
  vec3 a = vertex(d, t[0]), b = vertex(d, t[1]), c = vertex(d, t[2]);
  if (d->tri_n && d->tri_n[i][0] != MESH_NONE) {
    const uint32_t *k = d->tri_n[i];
    vec3 n0 = normal_at(d, k[0]), n1 = normal_at(d, k[1]),
         n2 = normal_at(d, k[2]);
    vec3 d1 = v3_sub(n0, n1), d2 = v3_sub(n0, n2);
    double w[3];
    if ((v3_dot(d1, d1) > MESH_EPSILON || v3_dot(d2, d2) > MESH_EPSILON) &&
        tri_weights(a, b, c, p, w))
      return v3_madd(v3_madd(v3_scale(n0, w[0]), n1, w[1]), n2, w[2]);
  }
  return v3_cross(v3_sub(c, a), v3_sub(b, a));
}

/* A triangle's three corner textures blend by POV-Ray's weights. */
static int mesh_textures(const object *o, vec3 p, const hit *h,
                         const texture **tex, double *weight) {
  const mesh *m = o->shape;
  const mesh_data *d = m->d;
  if (!d->tri_tex) return 0;
  uint32_t i = (uint32_t)h->part;
  const int32_t *k = d->tri_tex[i];
  if (k[0] < 0) return 0;
  if (k[1] < 0) {
    tex[0] = m->tex[k[0]];
    weight[0] = 1;
    return 1;
  }
  const uint32_t *t = d->tri[i];
  vec3 a = vertex(d, t[0]), b = vertex(d, t[1]), c = vertex(d, t[2]);
  double w[3] = {tri_texture_weight(p, a, b, c), tri_texture_weight(p, b, c, a),
                 tri_texture_weight(p, c, a, b)};
  double sum = w[0] + w[1] + w[2];
  for (int j = 0; j < 3; j++) {
    tex[j] = m->tex[k[j]];
    weight[j] = sum != 0 ? w[j] / sum : 1.0 / 3;
  }
  return 3;
}

static void mesh_move_textures(arena *a, object *o, const xform *t) {
  mesh *m = o->shape;
  uint32_t n = m->d->n_tex;
  texture **moved = NULL;
  for (uint32_t i = 0; i < n; i++) {
    texture *x = object_texture_moved(a, m->tex[i], t);
    if (x == m->tex[i] && !moved) continue;
    if (!moved) {
      moved = arena_alloc(a, n * sizeof *moved);
      memcpy(moved, m->tex, n * sizeof *moved);
    }
    moved[i] = x;
  }
  if (moved) m->tex = moved; /* the old list may be another copy's */
}

static void mesh_each_texture(const object *o,
                              void (*fn)(void *data, const texture *t),
                              void *data) {
  const mesh *m = o->shape;
  for (uint32_t i = 0; i < m->d->n_tex; i++) fn(data, m->tex[i]);
}

static bool mesh_bounds(const object *o, bbox *b) {
  *b = ((const mesh *)o->shape)->d->box;
  return true;
}

static bool mesh_absorb(object *o, const xform *t) {
  (void)o, (void)t;
  return false;
}

/* A copy shares the mesh data and, until it is moved, the textures. */
static void *mesh_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(mesh));
}

const shape_ops mesh_ops = {SHAPE_MESH,  mesh_intersect, mesh_all_hits,
                            mesh_inside, mesh_normal,    mesh_bounds,
                            mesh_absorb, mesh_copy};

/* uv_mapping: the corners' uv coordinates interpolated by barycentric
 * weights (POV-Ray's Mesh::UVCoord weighs by the same areas).  A triangle
 * without uv coordinates is <0, 0> everywhere, in a mesh as in a mesh2
 * (what POV-Ray 3.7 renders, whatever its parser's defaults suggest). */
static bool mesh_uv(const object *o, vec3 p, const hit *h, double *u,
                    double *v) {
  const mesh_data *d = ((const mesh *)o->shape)->d;
  uint32_t i = (uint32_t)h->part;
  if (!d->tri_uv || d->tri_uv[i][0] == MESH_NONE) {
    *u = *v = 0;
    return true;
  }
  const float *uv[3];
  for (int k = 0; k < 3; k++) uv[k] = d->uv[d->tri_uv[i][k]];
  const uint32_t *t = d->tri[i];
  double w[3];
  if (!tri_weights(vertex(d, t[0]), vertex(d, t[1]), vertex(d, t[2]), p, w))
    w[0] = 1, w[1] = w[2] = 0;
  *u = w[0] * uv[0][0] + w[1] * uv[1][0] + w[2] * uv[2][0];
  *v = w[0] * uv[0][1] + w[1] * uv[1][1] + w[2] * uv[2][1];
  return true;
}

const shape_extras mesh_extras = {.textures = mesh_textures,
                                  .move_textures = mesh_move_textures,
                                  .each_texture = mesh_each_texture,
                                  .uv = mesh_uv};

void mesh_set_hierarchy(object *o, bool on) {
  ((mesh *)o->shape)->flat_list = !on;
}

const mesh_data *mesh_data_of(const object *o) {
  return o->ops == &mesh_ops ? ((const mesh *)o->shape)->d : NULL;
}

/* ---- Sharing tables (mesh) ------------------------------------------- */

/* Open addressing over item indices + 1 (0: empty); the items themselves
 * are in the build's arrays. */
typedef struct mesh_hash {
  uint32_t *slot;
  uint32_t cap, n;
} mesh_hash;

static uint32_t mix(uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  return (uint32_t)h;
}

/* Floats as POV-Ray compares them (a difference below 1e-10 is equal):
 * equal values, with -0 the same as 0. */
static uint32_t hash_floats(const float *f, int k) {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int i = 0; i < k; i++) {
    float x = f[i] + 0.0f;
    uint32_t bits;
    memcpy(&bits, &x, sizeof bits);
    h = (h ^ bits) * 0x100000001b3ULL;
  }
  return mix(h);
}

static bool same_floats(const float *a, const float *b, int k) {
  for (int i = 0; i < k; i++)
    if (a[i] != b[i]) return false;
  return true;
}

static void hash_grow(mesh_hash *t, const float *items, int k) {
  uint32_t cap = t->cap ? t->cap * 2 : 1024;
  uint32_t *slot = xcalloc(cap, sizeof *slot);
  for (uint32_t i = 0; i < t->cap; i++) {
    if (!t->slot[i]) continue;
    uint32_t j = hash_floats(items + (size_t)(t->slot[i] - 1) * k, k);
    while (slot[j & (cap - 1)]) j++;
    slot[j & (cap - 1)] = t->slot[i];
  }
  free(t->slot);
  t->slot = slot;
  t->cap = cap;
}

/* The index of an item equal to key among items, or UINT32_MAX after
 * noting that the item about to be added at index next has that key. */
static uint32_t hash_find_or_add(mesh_hash **tp, const float *items,
                                 const float *key, int k, uint32_t next) {
  if (!*tp) *tp = xcalloc(1, sizeof **tp);
  mesh_hash *t = *tp;
  if (2 * (t->n + 1) > t->cap) hash_grow(t, items, k);
  uint32_t j = hash_floats(key, k);
  for (;; j++) {
    uint32_t s = t->slot[j & (t->cap - 1)];
    if (!s) break;
    if (same_floats(items + (size_t)(s - 1) * k, key, k)) return s - 1;
  }
  t->slot[j & (t->cap - 1)] = next + 1;
  t->n++;
  return UINT32_MAX;
}

static void hash_free(mesh_hash *t) {
  if (!t) return;
  free(t->slot);
  free(t);
}

/* ---- Building --------------------------------------------------------- */

mesh_build *mesh_build_new(void) {
  return xcalloc(1, sizeof(mesh_build));
}

void mesh_build_free(mesh_build *b) {
  if (!b) return;
  free(b->v);
  free(b->n);
  free(b->uv);
  free(b->f);
  if (!b->fn_is_f) free(b->fn);
  if (!b->fuv_is_f) free(b->fuv);
  free(b->ft);
  free(b->tex);
  hash_free(b->vh);
  hash_free(b->nh);
  hash_free(b->uvh);
  hash_free(b->th);
  free(b);
}

/* Room for k more items past the first n in an array of items of size
 * bytes, doubling its capacity as needed. */
static void *room(void *p, uint32_t *cap, uint32_t n, uint32_t k, size_t size) {
  if ((uint64_t)n + k <= *cap) return p;
  uint64_t want = (uint64_t)n + k, c = *cap ? *cap : 256;
  while (c < want) c *= 2;
  *cap = c < UINT32_MAX ? (uint32_t)c : UINT32_MAX;
  return xrealloc(p, (size_t)*cap * size);
}

static void *grow(void *p, uint32_t *cap, uint32_t n, size_t size) {
  return room(p, cap, n, 1, size);
}

static void *reserve(void *p, uint32_t *cap, uint32_t n, size_t size) {
  *cap = n < MESH_RESERVE_MAX ? n : MESH_RESERVE_MAX;
  return xrealloc(p, (size_t)(*cap ? *cap : 1) * size);
}

void mesh_build_reserve(mesh_build *b, uint32_t vertices, uint32_t normals,
                        uint32_t uvs, uint32_t faces) {
  if (vertices) b->v = reserve(b->v, &b->cap_v, vertices, sizeof *b->v);
  if (normals) b->n = reserve(b->n, &b->cap_n, normals, sizeof *b->n);
  if (uvs) b->uv = reserve(b->uv, &b->cap_uv, uvs, sizeof *b->uv);
  if (faces) b->f = reserve(b->f, &b->cap_f, faces, sizeof *b->f);
}

void mesh_build_room(mesh_build *b, uint32_t vertices, uint32_t normals,
                     uint32_t uvs, uint32_t faces) {
  b->v = room(b->v, &b->cap_v, b->n_v, vertices, sizeof *b->v);
  b->n = room(b->n, &b->cap_n, b->n_n, normals, sizeof *b->n);
  b->uv = room(b->uv, &b->cap_uv, b->n_uv, uvs, sizeof *b->uv);
  b->f = room(b->f, &b->cap_f, b->n_f, faces, sizeof *b->f);
}

void mesh_build_push_vertex(mesh_build *b, vec3 p) {
  b->v = grow(b->v, &b->cap_v, b->n_v, sizeof *b->v);
  float *f = b->v[b->n_v++];
  f[0] = (float)p.x, f[1] = (float)p.y, f[2] = (float)p.z;
}

void mesh_build_push_normal(mesh_build *b, vec3 n) {
  b->n = grow(b->n, &b->cap_n, b->n_n, sizeof *b->n);
  float *f = b->n[b->n_n++];
  f[0] = (float)n.x, f[1] = (float)n.y, f[2] = (float)n.z;
}

void mesh_build_push_uv(mesh_build *b, double u, double v) {
  b->uv = grow(b->uv, &b->cap_uv, b->n_uv, sizeof *b->uv);
  b->uv[b->n_uv][0] = (float)u;
  b->uv[b->n_uv++][1] = (float)v;
}

void mesh_build_push_face(mesh_build *b, const uint32_t v[3]) {
  b->f = grow(b->f, &b->cap_f, b->n_f, sizeof *b->f);
  memcpy(b->f[b->n_f++], v, sizeof *b->f);
}

void mesh_build_push_texture(mesh_build *b, texture *t) {
  b->tex = grow(b->tex, &b->cap_tex, b->n_tex, sizeof *b->tex);
  b->tex[b->n_tex++] = t;
}

uint32_t mesh_build_vertex(mesh_build *b, vec3 p) {
  float key[3] = {(float)p.x, (float)p.y, (float)p.z};
  uint32_t i = hash_find_or_add(&b->vh, (const float *)b->v, key, 3, b->n_v);
  if (i != UINT32_MAX) return i;
  b->v = grow(b->v, &b->cap_v, b->n_v, sizeof *b->v);
  memcpy(b->v[b->n_v], key, sizeof key);
  return b->n_v++;
}

uint32_t mesh_build_normal(mesh_build *b, vec3 n) {
  float key[3] = {(float)n.x, (float)n.y, (float)n.z};
  uint32_t i = hash_find_or_add(&b->nh, (const float *)b->n, key, 3, b->n_n);
  if (i != UINT32_MAX) return i;
  b->n = grow(b->n, &b->cap_n, b->n_n, sizeof *b->n);
  memcpy(b->n[b->n_n], key, sizeof key);
  return b->n_n++;
}

uint32_t mesh_build_uv(mesh_build *b, double u, double v) {
  float key[2] = {(float)u, (float)v};
  uint32_t i = hash_find_or_add(&b->uvh, (const float *)b->uv, key, 2, b->n_uv);
  if (i != UINT32_MAX) return i;
  b->uv = grow(b->uv, &b->cap_uv, b->n_uv, sizeof *b->uv);
  memcpy(b->uv[b->n_uv], key, sizeof key);
  return b->n_uv++;
}

/* Textures are interned, so equal ones are one pointer: the table keys
 * on it. */
static uint32_t hash_pointer(const void *p) {
  return mix((uint64_t)(uintptr_t)p);
}

uint32_t mesh_build_texture(mesh_build *b, texture *t) {
  if (!b->th) b->th = xcalloc(1, sizeof *b->th);
  mesh_hash *h = b->th;
  if (2 * (h->n + 1) > h->cap) {
    uint32_t cap = h->cap ? h->cap * 2 : 64;
    uint32_t *slot = xcalloc(cap, sizeof *slot);
    for (uint32_t i = 0; i < b->n_tex; i++) {
      uint32_t j = hash_pointer(b->tex[i]);
      while (slot[j & (cap - 1)]) j++;
      slot[j & (cap - 1)] = i + 1;
    }
    free(h->slot);
    h->slot = slot, h->cap = cap;
  }
  uint32_t j = hash_pointer(t);
  for (;; j++) {
    uint32_t s = h->slot[j & (h->cap - 1)];
    if (!s) break;
    if (b->tex[s - 1] == t) return s - 1;
  }
  b->tex = grow(b->tex, &b->cap_tex, b->n_tex, sizeof *b->tex);
  b->tex[b->n_tex] = t;
  h->slot[j & (h->cap - 1)] = b->n_tex + 1;
  h->n++;
  return b->n_tex++;
}

/* The parallel per-face arrays, created when the first face needs them
 * (earlier faces get "none"). */
static void face_extras(mesh_build *b, bool n, bool uv, bool tex) {
  uint32_t cap = b->cap_f;
  if (n && !b->fn) {
    b->fn = xmalloc((size_t)cap * sizeof *b->fn);
    for (uint32_t i = 0; i < b->n_f; i++) b->fn[i][0] = MESH_NONE;
  }
  if (uv && !b->fuv) {
    b->fuv = xmalloc((size_t)cap * sizeof *b->fuv);
    for (uint32_t i = 0; i < b->n_f; i++) b->fuv[i][0] = MESH_NONE;
  }
  if (tex && !b->ft) {
    b->ft = xmalloc((size_t)cap * sizeof *b->ft);
    for (uint32_t i = 0; i < b->n_f; i++)
      b->ft[i][0] = b->ft[i][1] = b->ft[i][2] = -1;
  }
}

void mesh_build_face(mesh_build *b, const uint32_t v[3], const uint32_t *n,
                     const uint32_t *uv, const int32_t tex[3]) {
  uint32_t old = b->cap_f;
  b->f = grow(b->f, &b->cap_f, b->n_f, sizeof *b->f);
  if (b->cap_f != old) {
    if (b->fn) b->fn = xrealloc(b->fn, (size_t)b->cap_f * sizeof *b->fn);
    if (b->fuv) b->fuv = xrealloc(b->fuv, (size_t)b->cap_f * sizeof *b->fuv);
    if (b->ft) b->ft = xrealloc(b->ft, (size_t)b->cap_f * sizeof *b->ft);
  }
  face_extras(b, n != NULL, uv != NULL, tex[0] >= 0);
  uint32_t i = b->n_f++;
  memcpy(b->f[i], v, sizeof b->f[i]);
  if (b->fn) {
    if (n)
      memcpy(b->fn[i], n, sizeof b->fn[i]);
    else
      b->fn[i][0] = b->fn[i][1] = b->fn[i][2] = MESH_NONE;
  }
  if (b->fuv) {
    if (uv)
      memcpy(b->fuv[i], uv, sizeof b->fuv[i]);
    else
      b->fuv[i][0] = b->fuv[i][1] = b->fuv[i][2] = MESH_NONE;
  }
  if (b->ft) memcpy(b->ft[i], tex, sizeof b->ft[i]);
}

/* ---- Finishing -------------------------------------------------------- */

/* ---- The hierarchy over the triangles --------------------------------

   One pass over the faces drops the degenerate ones (zero area: POV-Ray
   never hits them), makes a box item for each other one, carrying the
   face's index, and finds the mesh's box; a big mesh takes it on two
   threads, each over half of the faces.  The hierarchy is built over the
   items, and then the per-face arrays are gathered in its leaf order,
   which also leaves the dropped faces out. */

/* Meshes of at least this many faces make their items on two threads. */
#define MESH_PARALLEL_MIN 65536

typedef struct item_part {
  const mesh_build *b;
  bvh_item *items;   /* this part's first item */
  uint32_t from, to; /* its faces */
  uint32_t n;        /* items made */
  float lo[3], hi[3];
} item_part;

static void make_items(item_part *p) {
  const mesh_build *b = p->b;
  float lo[3] = {INFINITY, INFINITY, INFINITY},
        hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  uint32_t n = 0;
  for (uint32_t i = p->from; i < p->to; i++) {
    const uint32_t *f = b->f[i];
    const float *c[3] = {b->v[f[0]], b->v[f[1]], b->v[f[2]]};
    vec3 q[3];
    for (int k = 0; k < 3; k++) q[k] = v3(c[k][0], c[k][1], c[k][2]);
    if (tri_degenerate(q[0], q[1], q[2])) continue;
    bvh_item *it = &p->items[n++];
    for (int a = 0; a < 3; a++) {
      float x = c[0][a], y = c[1][a], z = c[2][a];
      float l = x < y ? x : y, h = x < y ? y : x;
      l = z < l ? z : l;
      h = z > h ? z : h;
      it->lo[a] = l;
      it->hi[a] = h;
      lo[a] = l < lo[a] ? l : lo[a];
      hi[a] = h > hi[a] ? h : hi[a];
    }
    it->id = i;
    it->pad = 0;
  }
  p->n = n;
  memcpy(p->lo, lo, sizeof lo);
  memcpy(p->hi, hi, sizeof hi);
}

static void *make_items_thread(void *arg) {
  make_items(arg);
  return NULL;
}

/* The items of the faces that are not degenerate, in face order, into
 * items (room for all); returns their number and sets the mesh's box
 * (a point when there are none). */
static uint32_t mesh_items(const mesh_build *b, bvh_item *items, bbox *box) {
  uint32_t n = b->n_f, half = n >= MESH_PARALLEL_MIN ? n / 2 : n;
  item_part part[2] = {{b, items, 0, half, 0, {0}, {0}},
                       {b, items + half, half, n, 0, {0}, {0}}};
  run_pair(make_items_thread, &part[0], &part[1], half < n);
  uint32_t kept = part[0].n + part[1].n;
  if (part[0].n < half && part[1].n)
    memmove(items + part[0].n, items + half, part[1].n * sizeof *items);
  for (int a = 0; a < 3; a++) {
    float l = part[0].lo[a], h = part[0].hi[a];
    l = part[1].lo[a] < l ? part[1].lo[a] : l;
    h = part[1].hi[a] > h ? part[1].hi[a] : h;
    part[0].lo[a] = l, part[0].hi[a] = h;
  }
  const float *lo = part[0].lo, *hi = part[0].hi;
  if (kept)
    *box = (bbox){v3(lo[0], lo[1], lo[2]), v3(hi[0], hi[1], hi[2])};
  else
    box->lo = box->hi = v3(0, 0, 0);
  return kept;
}

/* Puts the items of an array into leaf order: new[i] = old[order[i]],
 * into `into` or else a new array (the old one is freed): reading in the
 * permutation's order and writing in sequence is faster than following
 * its cycles. */
static void *gather(void *base, size_t size, const uint32_t *order, uint32_t n,
                    void *into) {
  unsigned char *out = into ? into : xmalloc((size_t)n * size);
  const unsigned char *in = base;
  if (size == 12)
    for (uint32_t i = 0; i < n; i++)
      memcpy(out + (size_t)i * 12, in + (size_t)order[i] * 12, 12);
  else
    for (uint32_t i = 0; i < n; i++)
      memcpy(out + (size_t)i * size, in + (size_t)order[i] * size, size);
  free(base);
  return out;
}

/* The items' ids in leaf order, moved into the last 4 n bytes of the
 * items' own memory, which leaves the rest free for the faces.  Going
 * from the last item down, each id lands past every id still to be read
 * (item k's ends at byte 32 k + 16, the id of item i > k goes to 28 n +
 * 4 i), so none is overwritten before it is read. */
static uint32_t *ids_to_tail(bvh_item *items, uint32_t n) {
  _Static_assert(sizeof *items == 32, "the ids' places above hold");
  uint32_t *ids = (uint32_t *)((char *)items + (size_t)n * 28);
  for (uint32_t i = n; i-- > 0;) ids[i] = items[i].id;
  return ids;
}

/* Drops the degenerate faces (returns how many) and builds the
 * hierarchy over the others; the per-face arrays follow its leaf order.
 * The faces move into the build's items (shrunk to them when the mesh
 * keeps them), so the peak is the mesh plus 32 bytes a triangle. */
static uint32_t build_hierarchy(mesh_data *d, mesh_build *b) {
  uint32_t n_all = b->n_f;
  bvh_item *items = xmalloc((size_t)(n_all ? n_all : 1) * sizeof *items);
  uint32_t n = mesh_items(b, items, &d->box);
  b->n_f = n;
  if (n == 0) {
    free(items);
    return n_all;
  }
  d->nodes = bvh_build_items(items, n, &d->n_nodes);
  const uint32_t *order = ids_to_tail(items, n);
  /* the faces go into the items' memory, which is already in use (new
     memory costs a page fault and the clearing of every page); the
     gathers also leave the degenerate faces out */
  _Static_assert(28 >= sizeof *b->f, "faces fit below the ids");
  uint32_t(*faces)[3] = b->f;
  b->f = gather(faces, sizeof *b->f, order, n, items);
  if (b->fn && !b->fn_is_f)
    b->fn = gather(b->fn, sizeof *b->fn, order, n, NULL);
  if (b->fuv && !b->fuv_is_f)
    b->fuv = gather(b->fuv, sizeof *b->fuv, order, n, NULL);
  if (b->ft) b->ft = gather(b->ft, sizeof *b->ft, order, n, NULL);
  return n_all - n;
}

/* Hands an array to the arena (to be freed with the scene), shrunk to
 * its size. */
static void *keep(arena *a, void *p, size_t size) {
  if (!p) return NULL;
  return arena_own(a, xrealloc(p, size ? size : 1));
}

static void take_arrays(arena *a, mesh_data *d, mesh_build *b) {
  d->n_verts = b->n_v, d->n_normals = b->n_n, d->n_uv = b->n_uv;
  d->n_tris = b->n_f, d->n_tex = b->n_tex;
  /* one float more: the four-lane leaf test loads a vertex as four */
  d->v = keep(a, b->v, (size_t)b->n_v * sizeof *b->v + sizeof(float));
  if (d->v) d->v[b->n_v][0] = 0;
  d->n = keep(a, b->n, (size_t)b->n_n * sizeof *b->n);
  d->uv = keep(a, b->uv, (size_t)b->n_uv * sizeof *b->uv);
  d->tri = keep(a, b->f, (size_t)b->n_f * sizeof *b->f);
  d->tri_n =
      b->fn_is_f ? d->tri : keep(a, b->fn, (size_t)b->n_f * sizeof *b->fn);
  d->tri_uv =
      b->fuv_is_f ? d->tri : keep(a, b->fuv, (size_t)b->n_f * sizeof *b->fuv);
  d->tri_tex = keep(a, b->ft, (size_t)b->n_f * sizeof *b->ft);
  if (d->nodes) arena_own(a, d->nodes);
  if (d->nodes && getenv("SCRY_BINARY_BVH") == NULL) {
    uint32_t n_wide;
    d->wide = bvh4_collapse(d->nodes, d->n_nodes, &n_wide);
    if (d->wide) arena_own(a, d->wide);
  }
  b->v = NULL, b->n = NULL, b->uv = NULL, b->f = NULL, b->fn = NULL;
  b->fuv = NULL, b->ft = NULL;
  b->fn_is_f = b->fuv_is_f = false;
}

object *mesh_finish(arena *a, mesh_build *b, uint32_t *degenerate) {
  mesh_data *d = ARENA_NEW(a, mesh_data);
  /* an empty mesh (every triangle degenerate) bounds a point */
  *degenerate = build_hierarchy(d, b);
  vec3 in = b->inside;
  d->solid = fabs(in.x) >= MESH_EPSILON || fabs(in.y) >= MESH_EPSILON ||
             fabs(in.z) >= MESH_EPSILON;
  if (d->solid) d->inside = v3_norm(in);
  take_arrays(a, d, b);
  mesh *m = ARENA_NEW(a, mesh);
  m->d = d;
  if (b->n_tex) m->tex = arena_dup(a, b->tex, b->n_tex * sizeof *b->tex);
  return object_new(a, &mesh_ops, m);
}
