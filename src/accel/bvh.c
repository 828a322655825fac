#include "accel/bvh.h"

#include <float.h>
#include <math.h>
#include <stdalign.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "render/stats.h"
#include "util/arena.h"
#include "util/pair.h"

/* Centroids are binned into this many slots per axis for the SAH (a node
 * of fewer items uses as many bins as it has items: the bins' setup and
 * their cost sweeps, not the items, are most of a small node's time, and
 * the tree has a million small nodes for a million triangles). */
#define SAH_BINS 16
/* The smallest node area the SAH divides by: a node of points (zero
 * area, all children in one spot) would otherwise give 1/0. */
#define SAH_MIN_AREA 1e-300
/* Cost of visiting an inner node relative to intersecting one object. */
#define SAH_TRAVERSAL_COST 0.5
/* Traversal stack.  Below BVH_SAH_DEPTH levels the build halves instead
 * of using the SAH, so a tree is at most BVH_SAH_DEPTH + log2(n) deep,
 * well inside the stack. */
#define BVH_STACK     128
#define BVH_SAH_DEPTH 64

_Static_assert(sizeof(bvh_item) == 32, "an item is two four-lane loads");

bvh_box bvh_box_of(const bbox *b) {
  double lo[3] = {b->lo.x, b->lo.y, b->lo.z},
         hi[3] = {b->hi.x, b->hi.y, b->hi.z};
  bvh_box out;
  for (int i = 0; i < 3; i++) {
    float l = (float)lo[i], h = (float)hi[i];
    if ((double)l > lo[i]) l = nextafterf(l, -INFINITY);
    if ((double)h < hi[i]) h = nextafterf(h, INFINITY);
    out.lo[i] = l;
    out.hi[i] = h;
  }
  return out;
}

/* ---- Four lanes at once ------------------------------------------------ */

/* The build's boxes are grown four floats at a time (x, y, z and a lane
 * that is ignored): SSE where there is one, plain floats elsewhere.  The
 * minimum and maximum are by comparison (boxes hold no NaN), keeping the
 * accumulated value on ties, so both give the same boxes. */
#if defined(__SSE2__)
typedef __m128 v4;
/* p aligned to 16 bytes (bounds), or not (items: loads of unaligned
   data cost the same when it happens to be aligned) */
static inline v4 v4_load(const float *p) {
  return _mm_load_ps(p);
}
static inline v4 v4_loadu(const float *p) {
  return _mm_loadu_ps(p);
}
static inline void v4_store(float *p, v4 a) {
  _mm_store_ps(p, a);
}
/* minps(x, y) is x < y ? x : y */
static inline v4 v4_lower(v4 acc, v4 x) {
  return _mm_min_ps(x, acc);
}
static inline v4 v4_raise(v4 acc, v4 x) {
  return _mm_max_ps(x, acc);
}
/* lo + hi in lanes 0-2 and 0 in lane 3, which holds an item's index (as
 * a float, a denormal, which some processors add slowly) */
static inline v4 v4_centre2(v4 lo, v4 hi) {
  const v4 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
  return _mm_add_ps(_mm_and_ps(lo, xyz), _mm_and_ps(hi, xyz));
}
#else
typedef struct v4 {
  float f[4];
} v4;
static inline v4 v4_load(const float *p) {
  v4 a;
  memcpy(a.f, p, sizeof a.f);
  return a;
}
static inline v4 v4_loadu(const float *p) {
  return v4_load(p);
}
static inline void v4_store(float *p, v4 a) {
  memcpy(p, a.f, sizeof a.f);
}
static inline v4 v4_lower(v4 acc, v4 x) {
  for (int i = 0; i < 4; i++) acc.f[i] = x.f[i] < acc.f[i] ? x.f[i] : acc.f[i];
  return acc;
}
static inline v4 v4_raise(v4 acc, v4 x) {
  for (int i = 0; i < 4; i++) acc.f[i] = x.f[i] > acc.f[i] ? x.f[i] : acc.f[i];
  return acc;
}
static inline v4 v4_centre2(v4 lo, v4 hi) {
  for (int i = 0; i < 3; i++) lo.f[i] += hi.f[i];
  lo.f[3] = 0;
  return lo;
}
#endif

/* ---- Bounds of items --------------------------------------------------- */

/* The bounds of a set of items: their box (lo, hi) and the box of their
 * centroids (clo, chi, in centre2 units), lanes 0-2 of each. */
typedef struct bounds {
  alignas(16) float lo[4];
  alignas(16) float hi[4];
  alignas(16) float clo[4];
  alignas(16) float chi[4];
} bounds;

static const bounds empty_bounds = {{FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX},
                                    {-FLT_MAX, -FLT_MAX, -FLT_MAX, -FLT_MAX},
                                    {FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX},
                                    {-FLT_MAX, -FLT_MAX, -FLT_MAX, -FLT_MAX}};

/* Twice the centre of an item along an axis: what items are sorted by
 * (lane a of v4_centre2). */
static inline float centre2(const bvh_item *it, int a) {
  return it->lo[a] + it->hi[a];
}

static inline void bounds_add(bounds *b, const bvh_item *it) {
  v4 lo = v4_loadu(it->lo), hi = v4_loadu(it->hi), c = v4_centre2(lo, hi);
  v4_store(b->lo, v4_lower(v4_load(b->lo), lo));
  v4_store(b->hi, v4_raise(v4_load(b->hi), hi));
  v4_store(b->clo, v4_lower(v4_load(b->clo), c));
  v4_store(b->chi, v4_raise(v4_load(b->chi), c));
}

static inline void bounds_merge(bounds *acc, const bounds *b) {
  v4_store(acc->lo, v4_lower(v4_load(acc->lo), v4_load(b->lo)));
  v4_store(acc->hi, v4_raise(v4_load(acc->hi), v4_load(b->hi)));
  v4_store(acc->clo, v4_lower(v4_load(acc->clo), v4_load(b->clo)));
  v4_store(acc->chi, v4_raise(v4_load(acc->chi), v4_load(b->chi)));
}

static inline void box_merge(bounds *acc, const bounds *b) {
  v4_store(acc->lo, v4_lower(v4_load(acc->lo), v4_load(b->lo)));
  v4_store(acc->hi, v4_raise(v4_load(acc->hi), v4_load(b->hi)));
}

static double area_of(const float lo[], const float hi[]) {
  double dx = (double)hi[0] - lo[0], dy = (double)hi[1] - lo[1],
         dz = (double)hi[2] - lo[2];
  if (dx < 0 || dy < 0 || dz < 0) return 0;
  return 2 * (dx * dy + dy * dz + dz * dx);
}

static double box_area(const bvh_box *b) {
  return area_of(b->lo, b->hi);
}

/* ---- Binned SAH (Wald 2007) -------------------------------------------- */

/* A bin: its items' bounds (so that the children of a split need no pass
 * of their own to find theirs) and their number. */
typedef struct bin {
  bounds b;
  uint32_t count;
} bin;

/* The binning of the centroids of one node along one axis: bin k holds
 * the items whose centre2 is in [lo + k / scale, lo + (k + 1) / scale). */
typedef struct binning {
  float lo, scale;
  int n; /* bins in use, at most SAH_BINS */
  int axis;
} binning;

static inline int bin_of(const binning *g, float c) {
  int k = (int)((c - g->lo) * g->scale);
  return k < 0 ? 0 : k >= g->n ? g->n - 1 : k;
}

/* The binned items of one node, filled by the pass that makes the node
 * (the partition of its parent) or by one of its own: valid when ready. */
typedef struct node_bins {
  bool ready;
  binning g;
  bin bins[SAH_BINS];
} node_bins;

/* The binning of n items with bounds bn along the longest axis of their
 * centroids, as Wald (2007) does, with empty bins; false when the
 * centroids coincide.  Binning all three axes finds a slightly better
 * tree (2% fewer box tests on bench/mesh2.sh's mesh) in half again the
 * build time, most of a large mesh's build. */
static bool bins_init(node_bins *nb, uint32_t n, const bounds *bn) {
  binning *g = &nb->g;
  float longest = -1;
  g->axis = 0;
  for (int a = 0; a < 3; a++) {
    float extent = bn->chi[a] - bn->clo[a];
    if (extent > longest) longest = extent, g->axis = a;
  }
  g->lo = bn->clo[g->axis];
  g->n = n < SAH_BINS ? (int)n : SAH_BINS;
  nb->ready = longest > 0;
  if (!nb->ready) return false;
  g->scale = g->n / longest;
  for (int k = 0; k < g->n; k++)
    nb->bins[k].b = empty_bounds, nb->bins[k].count = 0;
  return true;
}

static inline void bins_add(node_bins *nb, const bvh_item *it) {
  bin *k = &nb->bins[bin_of(&nb->g, centre2(it, nb->g.axis))];
  bounds_add(&k->b, it);
  k->count++;
}

/* A split of a node: the items in bins [0, bin] of the binning go left. */
typedef struct split {
  int bin;
  binning g;
  bounds left, right; /* of the items either side */
} split;

/* The cheapest SAH split of one axis's bins, when cheaper than *best. */
static bool best_in_axis(const bin bins[SAH_BINS], int nb, double inv_area,
                         double *best, int *bin_out) {
  double right_area[SAH_BINS];
  uint32_t right_count[SAH_BINS];
  bounds acc = empty_bounds;
  uint32_t cnt = 0;
  for (int i = nb - 1; i > 0; i--) {
    box_merge(&acc, &bins[i].b);
    cnt += bins[i].count;
    right_area[i] = area_of(acc.lo, acc.hi);
    right_count[i] = cnt;
  }
  acc = empty_bounds;
  cnt = 0;
  bool found = false;
  for (int i = 0; i < nb - 1; i++) {
    box_merge(&acc, &bins[i].b);
    cnt += bins[i].count;
    if (cnt == 0 || right_count[i + 1] == 0) continue;
    double cost =
        SAH_TRAVERSAL_COST + (area_of(acc.lo, acc.hi) * cnt +
                              right_area[i + 1] * right_count[i + 1]) *
                                 inv_area;
    if (cost < *best) {
      *best = cost;
      *bin_out = i;
      found = true;
    }
  }
  return found;
}

typedef struct build {
  bvh_item *items; /* reordered in place as items move */
  bvh_node *nodes;
  uint32_t n_nodes;
} build;

/* Two consecutive nodes, for a node's children.  The array is allocated
 * once for the most nodes a tree of its items can have, so it never moves
 * (and the pages it does not use are never touched). */
static uint32_t new_pair(build *bd) {
  uint32_t id = bd->n_nodes;
  bd->n_nodes += 2;
  return id;
}

static bounds bounds_of(const build *bd, uint32_t first, uint32_t n) {
  bounds b = empty_bounds;
  for (uint32_t i = first; i < first + n; i++) bounds_add(&b, &bd->items[i]);
  return b;
}

/* Best SAH split of [first, first + n) with bounds bn, from its bins in
 * *nb when they are ready, else binned here; false when no split is
 * cheaper than a leaf or the centroids coincide. */
static bool find_split(build *bd, uint32_t first, uint32_t n, const bounds *bn,
                       node_bins *nb, split *out) {
  if (!nb->ready) {
    if (!bins_init(nb, n, bn)) return false;
    for (uint32_t i = first; i < first + n; i++) bins_add(nb, &bd->items[i]);
  }
  double best = (double)n; /* cost of a leaf, in units of one test */
  double inv_area = 1 / fmax(area_of(bn->lo, bn->hi), SAH_MIN_AREA);
  int k;
  if (!best_in_axis(nb->bins, nb->g.n, inv_area, &best, &k)) return false;
  out->bin = k, out->g = nb->g;
  out->left = out->right = empty_bounds;
  for (int i = 0; i < nb->g.n; i++)
    bounds_merge(i <= k ? &out->left : &out->right, &nb->bins[i].b);
  return true;
}

static inline void swap_items(build *bd, uint32_t i, uint32_t j) {
  bvh_item t = bd->items[i];
  bd->items[i] = bd->items[j];
  bd->items[j] = t;
}

/* The children's bins, to be filled by the partition that makes them:
 * for a child that will be split by the SAH (more than a leaf's items,
 * not too deep) and whose centroids do not coincide. */
static void child_bins(const split *s, uint32_t n_left, uint32_t n, int depth,
                       node_bins kid[2]) {
  uint32_t count[2] = {n_left, n - n_left};
  const bounds *b[2] = {&s->left, &s->right};
  for (int c = 0; c < 2; c++) {
    kid[c].ready = false;
    if (count[c] > BVH_LEAF_MAX && depth + 1 < BVH_SAH_DEPTH)
      bins_init(&kid[c], count[c], b[c]);
  }
}

/* Puts the items of bins [0, s->bin] first and returns their number
 * (n_left, from the bins); each item is binned for the child it goes to
 * on the way, so that the children need no pass of their own (one pass
 * over the items a level instead of two). */
static void partition(build *bd, uint32_t first, uint32_t n, const split *s,
                      node_bins kid[2]) {
  uint32_t i = first, j = first + n;
  /* bin_of(c) <= bin exactly when (c - lo) * scale < bin + 1 (bin + 1 is
     below the last bin, so the clamps do not matter) */
  const float lo = s->g.lo, scale = s->g.scale, below = (float)(s->bin + 1);
  const int axis = s->g.axis;
  while (i < j) {
    const bvh_item *it = &bd->items[i];
    if ((centre2(it, axis) - lo) * scale < below) {
      if (kid[0].ready) bins_add(&kid[0], it);
      i++;
    } else {
      swap_items(bd, i, --j);
      if (kid[1].ready) bins_add(&kid[1], &bd->items[j]);
    }
  }
}

/* The number of items in bins [0, k] of a node's bins. */
static uint32_t count_left(const node_bins *nb, int k) {
  uint32_t n = 0;
  for (int i = 0; i <= k; i++) n += nb->bins[i].count;
  return n;
}

/* Quickselect with a three-way partition (equal keys in the middle, so
 * coincident items cost linear time): afterwards the item of rank k by
 * centroid along axis is at first + k, smaller ones before it. */
static void select_kth(build *bd, uint32_t first, uint32_t n, uint32_t k,
                       int axis) {
  uint32_t lo = first, hi = first + n, want = first + k; /* [lo, hi) */
  while (hi - lo > 1) {
    float pivot = centre2(&bd->items[lo + (hi - lo) / 2], axis);
    uint32_t lt = lo, i = lo, gt = hi;
    while (i < gt) {
      float c = centre2(&bd->items[i], axis);
      if (c < pivot)
        swap_items(bd, lt++, i++);
      else if (c > pivot)
        swap_items(bd, i, --gt);
      else
        i++;
    }
    if (want < lt)
      hi = lt;
    else if (want >= gt)
      lo = gt;
    else
      return;
  }
}

/* Splits [first, first + n), whose bins are in *nb (or not ready), in
 * two; returns the size of the left part, the axis the children are
 * ordered along, their bounds and their bins. */
static uint32_t split_items(build *bd, uint32_t first, uint32_t n, int depth,
                            const bounds *bn, node_bins *nb, int *axis,
                            bounds child[2], node_bins kid[2]) {
  split s;
  if (depth < BVH_SAH_DEPTH && find_split(bd, first, n, bn, nb, &s)) {
    uint32_t left = count_left(nb, s.bin);
    child_bins(&s, left, n, depth, kid);
    partition(bd, first, n, &s, kid);
    child[0] = s.left;
    child[1] = s.right;
    *axis = s.g.axis;
    return left; /* 0 < left < n: best_in_axis splits between items */
  }
  /* no cheaper split, or too deep for the SAH: split at the median item
   * along the longest axis, which bounds the depth by log2(n) */
  float d[3];
  for (int a = 0; a < 3; a++) d[a] = bn->chi[a] - bn->clo[a];
  *axis = d[1] > d[0] && d[1] >= d[2] ? 1 : d[2] > d[0] && d[2] > d[1] ? 2 : 0;
  uint32_t left = n / 2;
  select_kth(bd, first, n, left, *axis);
  child[0] = bounds_of(bd, first, left);
  child[1] = bounds_of(bd, first + left, n - left);
  kid[0].ready = kid[1].ready = false;
  return left;
}

static void make_leaf(bvh_node *node, uint32_t first, uint32_t n) {
  node->first = first;
  node->count = (uint16_t)n;
  node->axis = 0;
}

static void make_inner(bvh_node *node, uint32_t right, int axis) {
  node->first = right;
  node->count = 0;
  node->axis = (uint16_t)axis;
}

static void set_box(bvh_node *node, const bounds *bn) {
  memcpy(node->lo, bn->lo, sizeof node->lo);
  memcpy(node->hi, bn->hi, sizeof node->hi);
}

/* Makes node id (already allocated, its box set) a leaf or an inner node
 * over [first, first + n), with its subtree; *nb holds its bins when
 * they are ready. */
static void build_node(build *bd, uint32_t id, uint32_t first, uint32_t n,
                       int depth, const bounds *bn, node_bins *nb) {
  if (n <= BVH_LEAF_MAX) {
    make_leaf(&bd->nodes[id], first, n);
    return;
  }
  int axis;
  bounds child[2];
  node_bins kid[2];
  uint32_t left = split_items(bd, first, n, depth, bn, nb, &axis, child, kid);
  uint32_t pair = new_pair(bd);
  make_inner(&bd->nodes[id], pair, axis);
  set_box(&bd->nodes[pair], &child[0]);
  set_box(&bd->nodes[pair + 1], &child[1]);
  build_node(bd, pair, first, left, depth + 1, &child[0], &kid[0]);
  build_node(bd, pair + 1, first + left, n - left, depth + 1, &child[1],
             &kid[1]);
}

/* ---- Building the two halves at once ------------------------------- */

/* Hierarchies of at least this many items build their two halves on two
 * threads; below it a thread costs more than it saves. */
#define BVH_PARALLEL_MIN 65536

/* A half: its root is one of the root's children (node 2 or 3); its
 * subtree goes into its own range of the node array, which is enough for
 * any tree of its items, so the halves never meet. */
typedef struct half {
  build bd;
  uint32_t root, first, n;
  bounds bn;
  node_bins *bins;
} half;

static void *build_half(void *arg) {
  half *h = arg;
  build_node(&h->bd, h->root, h->first, h->n, 1, &h->bn, h->bins);
  return NULL;
}

/* The root split, then the left half on a thread of its own while this
 * one builds the right half.  A subtree of m items takes at most 2m - 2
 * nodes besides its root (a pair per inner node, at most m - 1 of them). */
static void build_root(build *bd, uint32_t n, const bounds *bn) {
  node_bins root = {.ready = false};
  new_pair(bd); /* the root and the unused node 1 */
  set_box(&bd->nodes[0], bn);
  if (n < BVH_PARALLEL_MIN) {
    build_node(bd, 0, 0, n, 0, bn, &root);
    return;
  }
  int axis;
  bounds child[2];
  node_bins kid[2];
  uint32_t left = split_items(bd, 0, n, 0, bn, &root, &axis, child, kid);
  uint32_t pair = new_pair(bd);
  make_inner(&bd->nodes[0], pair, axis);
  half h[2] = {{*bd, pair, 0, left, child[0], &kid[0]},
               {*bd, pair + 1, left, n - left, child[1], &kid[1]}};
  h[1].bd.n_nodes = bd->n_nodes + 2 * left;
  for (int k = 0; k < 2; k++) set_box(&bd->nodes[pair + k], &child[k]);
  run_pair(build_half, &h[1], &h[0], true);
  bd->n_nodes = h[1].bd.n_nodes; /* the left half's unused range stays */
}

/* Nodes are read in pairs of 32 bytes: the array is aligned to a line
 * (xmalloc_lines). */
bvh_node *bvh_build_items(bvh_item *items, uint32_t n, uint32_t *n_nodes) {
  size_t bytes = ((size_t)2 * n + 2) * sizeof(bvh_node);
  bvh_node *nodes = xmalloc_lines(bytes);
  build bd = {items, nodes, 0};
  bounds bn = bounds_of(&bd, 0, n);
  build_root(&bd, n, &bn);
  *n_nodes = bd.n_nodes;
  return bd.nodes;
}

void bvh_item_set(bvh_item *it, const bvh_box *b, uint32_t id) {
  memcpy(it->lo, b->lo, sizeof it->lo);
  memcpy(it->hi, b->hi, sizeof it->hi);
  it->id = id;
  it->pad = 0;
}

/* The volumes of the objects of one leaf, chosen against the leaf's
 * area (bound_choose), appended to the arrays of b. */
static void choose_leaf(bvh *b, const bvh_node *leaf, const bbox *boxes,
                        const uint32_t *order, uint32_t *cap_s, uint32_t *cap_o,
                        uint32_t *n_s, uint32_t *n_o) {
  bvh_box nb;
  memcpy(nb.lo, leaf->lo, sizeof nb.lo);
  memcpy(nb.hi, leaf->hi, sizeof nb.hi);
  double area = box_area(&nb);
  for (uint32_t i = leaf->first; i < leaf->first + leaf->count; i++) {
    bound_set s;
    const object *o = b->objs[i];
    bound_candidates(o, &boxes[order[i]], &s);
    bound_kind k = bound_choose(o, &s, area);
    b->n_by_kind[k]++;
    if (k == BOUND_SPHERE) {
      if (*n_s == *cap_s)
        *cap_s = *cap_s ? 2 * *cap_s : 64,
        b->spheres = xrealloc(b->spheres, *cap_s * sizeof *b->spheres);
      b->spheres[*n_s] = s.sphere;
      b->volume[i] = (*n_s)++ << 2 | BOUND_SPHERE;
    } else if (k == BOUND_OBB) {
      if (*n_o == *cap_o)
        *cap_o = *cap_o ? 2 * *cap_o : 64,
        b->obbs = xrealloc(b->obbs, *cap_o * sizeof *b->obbs);
      b->obbs[*n_o] = s.obb;
      b->volume[i] = (*n_o)++ << 2 | BOUND_OBB;
    } else {
      b->volume[i] = BOUND_AABB;
    }
  }
}

/* Every leaf's volumes, walking down from the root (the node array has
 * unused stretches, bvh_build_boxes); none at all when no object gets
 * one. */
static void choose_volumes(bvh *b, const bbox *boxes, const uint32_t *order) {
  uint32_t cap_s = 0, cap_o = 0, n_s = 0, n_o = 0;
  uint32_t stack[BVH_STACK], sp = 0;
  b->volume = xmalloc(b->n_objs * sizeof *b->volume);
  stack[sp++] = 0;
  while (sp) {
    const bvh_node *node = &b->nodes[stack[--sp]];
    if (node->count) {
      choose_leaf(b, node, boxes, order, &cap_s, &cap_o, &n_s, &n_o);
      continue;
    }
    stack[sp++] = node->first;
    stack[sp++] = node->first + 1;
  }
  if (n_s + n_o == 0) free(b->volume), b->volume = NULL;
}

static void build_objects(bvh *b, const object *const *objs, const bbox *boxes,
                          uint32_t n, bool volumes) {
  memset(b, 0, sizeof *b);
  if (n == 0) return;
  bvh_item *items = xmalloc(n * sizeof *items);
  uint32_t *order = xmalloc(n * sizeof *order);
  for (uint32_t i = 0; i < n; i++) {
    bvh_box fb = bvh_box_of(&boxes[i]);
    bvh_item_set(&items[i], &fb, i);
  }
  b->nodes = bvh_build_items(items, n, &b->n_nodes);
  for (uint32_t i = 0; i < n; i++) order[i] = items[i].id;
  free(items);
  b->objs = xmalloc(n * sizeof *b->objs);
  for (uint32_t i = 0; i < n; i++) b->objs[i] = objs[order[i]];
  b->n_objs = n;
  if (volumes)
    choose_volumes(b, boxes, order);
  else
    b->n_by_kind[BOUND_AABB] = n;
  free(order);
}

void bvh_build(bvh *b, const object *const *objs, const bbox *boxes,
               uint32_t n) {
  build_objects(b, objs, boxes, n, true);
}

void bvh_build_boxes_only(bvh *b, const object *const *objs, const bbox *boxes,
                          uint32_t n) {
  build_objects(b, objs, boxes, n, false);
}

void bvh_free(bvh *b) {
  free(b->nodes);
  free(b->objs);
  free(b->volume);
  free(b->spheres);
  free(b->obbs);
  memset(b, 0, sizeof *b);
}

/* The far slab distance is stretched by 1 + 2 gamma(3) (Ize 2013,
 * "Robust BVH ray traversal"): the rounding of (bound - origin) / d can
 * otherwise put a point exactly on a box face outside it, and a ray aimed
 * at a vertex of a mesh then misses the leaves that hold the vertex. */
#define BOX_FAR_ROUNDING                                                       \
  (1 + 2 * (3 * DBL_EPSILON / 2) / (1 - 3 * DBL_EPSILON / 2))

static inline void count_box_tests(uint64_t n) {
  if (stats_current) stats_current->bbox_tests += n;
}

/* A ray as the slab tests read it: for each axis, which of a node's
 * bounds (as byte offsets into the node) it enters by and which it leaves
 * by, from the sign of its direction, so that no test orders the two. */
typedef struct slab_ray {
  double o[3], inv[3];
  size_t near[3], far[3];
} slab_ray;

static inline double bound_at(const bvh_node *n, size_t off) {
  float f;
  memcpy(&f, (const char *)n + off, sizeof f);
  return f;
}

/* Slab test of a float box; returns the entry distance or INFINITY.
 * The same answers as ordering the two distances of each axis: where an
 * axis's distance is NaN (0 * inf: the origin on a slab plane, the
 * direction parallel to it) the comparisons keep the old bound, which is
 * the conservative answer. */
static inline double box_entry(const bvh_node *n, const slab_ray *s,
                               double tmin, double tmax) {
  for (int a = 0; a < 3; a++) {
    double t0 = (bound_at(n, s->near[a]) - s->o[a]) * s->inv[a];
    double t1 =
        (bound_at(n, s->far[a]) - s->o[a]) * s->inv[a] * BOX_FAR_ROUNDING;
    tmin = t0 > tmin ? t0 : tmin;
    tmax = t1 < tmax ? t1 : tmax;
  }
  return tmin > tmax ? INFINITY : tmin;
}

/* box_entry of the two children of an inner node (nodes pair and
 * pair + 1) at once: with SSE2 the same operations in two lanes, so the
 * results are those of box_entry, bit for bit. */
static inline void pair_entry(const bvh_node *pair, const slab_ray *s,
                              double tmin, double tmax, double out[2]) {
#ifdef __SSE2__
  __m128d lo = _mm_set1_pd(tmin), hi = _mm_set1_pd(tmax);
  const __m128d round = _mm_set1_pd(BOX_FAR_ROUNDING);
  for (int a = 0; a < 3; a++) {
    __m128d o = _mm_set1_pd(s->o[a]), inv = _mm_set1_pd(s->inv[a]);
    __m128d nb = _mm_set_pd(bound_at(&pair[1], s->near[a]),
                            bound_at(&pair[0], s->near[a]));
    __m128d fb = _mm_set_pd(bound_at(&pair[1], s->far[a]),
                            bound_at(&pair[0], s->far[a]));
    __m128d t0 = _mm_mul_pd(_mm_sub_pd(nb, o), inv);
    __m128d t1 = _mm_mul_pd(_mm_mul_pd(_mm_sub_pd(fb, o), inv), round);
    /* t0 > lo ? t0 : lo and t1 < hi ? t1 : hi, NaN keeping the bound */
    lo = _mm_max_pd(t0, lo);
    hi = _mm_min_pd(t1, hi);
  }
  __m128d miss = _mm_cmpgt_pd(lo, hi);
  __m128d r = _mm_or_pd(_mm_and_pd(miss, _mm_set1_pd(INFINITY)),
                        _mm_andnot_pd(miss, lo));
  _mm_storeu_pd(out, r);
#else
  out[0] = box_entry(&pair[0], s, tmin, tmax);
  out[1] = box_entry(&pair[1], s, tmin, tmax);
#endif
}

bool bvh_traverse(const bvh_node *nodes, const ray *r, double tmin, double tmax,
                  bvh_leaf_fn leaf, void *ctx) {
  slab_ray s = {{r->o.x, r->o.y, r->o.z}, {0}, {0}, {0}};
  double d[3] = {r->d.x, r->d.y, r->d.z};
  for (int a = 0; a < 3; a++) {
    s.inv[a] = 1.0 / d[a];
    size_t lo = offsetof(bvh_node, lo) + a * sizeof(float),
           hi = offsetof(bvh_node, hi) + a * sizeof(float);
    bool neg = signbit(s.inv[a]);
    s.near[a] = neg ? hi : lo;
    s.far[a] = neg ? lo : hi;
  }
  uint32_t stack[BVH_STACK];
  int sp = 0;
  bool found = false;
  uint32_t node = 0;
  /* box tests, counted here and added to the statistics once */
  uint64_t tests = 1;
  if (box_entry(&nodes[0], &s, tmin, tmax) == INFINITY) {
    count_box_tests(tests);
    return false;
  }
  for (;;) {
    const bvh_node *n = &nodes[node];
    if (n->count) {
      if (leaf(ctx, n->first, n->count, &tmax)) found = true;
    } else {
      /* both children, in one line: nearer (along the split axis) first */
      uint32_t near = n->first, far = n->first + 1;
      if (d[n->axis] < 0) near = far, far = n->first;
      tests += 2;
      double t2[2];
      pair_entry(&nodes[n->first], &s, tmin, tmax, t2);
      double tn = t2[near - n->first], tf = t2[far - n->first];
      if (tn != INFINITY && tf != INFINITY) {
        if (tf < tn) {
          uint32_t t = near;
          near = far;
          far = t;
        }
        if (sp < BVH_STACK) stack[sp++] = far;
        node = near;
        continue;
      }
      if (tn != INFINITY) {
        node = near;
        continue;
      }
      if (tf != INFINITY) {
        node = far;
        continue;
      }
    }
    /* pop, skipping nodes that are now beyond the nearest hit */
    for (;;) {
      if (sp == 0) {
        count_box_tests(tests);
        return found;
      }
      node = stack[--sp];
      if (!found) break;
      if (box_entry(&nodes[node], &s, tmin, tmax) != INFINITY) break;
    }
  }
}

/* ---- The wide form ------------------------------------------------- */

/* The children of binary node i as wide children: its own two, each
 * replaced by its two when it is an inner node (up to four in all). */
static int gather(const bvh_node *nodes, uint32_t i, uint32_t out[4]) {
  int n = 0;
  for (uint32_t k = 0; k < 2; k++) {
    uint32_t c = nodes[i].first + k;
    if (nodes[c].count) {
      out[n++] = c;
    } else {
      out[n++] = nodes[c].first;
      out[n++] = nodes[c].first + 1;
    }
  }
  return n;
}

typedef struct wide_build {
  const bvh_node *nodes;
  bvh4_node *out;
  uint32_t n, cap;
} wide_build;

/* The wide node of binary inner node i, its subtree after it; returns
 * its index. */
static uint32_t fold(wide_build *w, uint32_t i) {
  if (w->n == w->cap) {
    w->cap = w->cap ? 2 * w->cap : 64;
    w->out = xrealloc(w->out, (size_t)w->cap * sizeof *w->out);
  }
  uint32_t me = w->n++;
  uint32_t kids[4];
  int n = gather(w->nodes, i, kids);
  bvh4_node node;
  memset(&node, 0, sizeof node);
  node.n = (uint32_t)n;
  for (int k = 0; k < 4; k++) {
    /* an empty slot: a box no ray meets (lo > hi) */
    for (int a = 0; a < 3; a++)
      node.lo[a][k] = INFINITY, node.hi[a][k] = -INFINITY;
  }
  for (int k = 0; k < n; k++) {
    const bvh_node *c = &w->nodes[kids[k]];
    for (int a = 0; a < 3; a++)
      node.lo[a][k] = c->lo[a], node.hi[a][k] = c->hi[a];
    node.count[k] = c->count;
    node.child[k] = c->count ? c->first : 0;
  }
  for (int k = 0; k < n; k++)
    if (!node.count[k]) node.child[k] = fold(w, kids[k]);
  w->out[me] = node;
  return me;
}

bvh4_node *bvh4_collapse(const bvh_node *nodes, uint32_t n_nodes,
                         uint32_t *n_out) {
  *n_out = 0;
  if (!nodes || nodes[0].count) return NULL;
  /* a wide node per binary inner node at most: half the nodes */
  wide_build w = {nodes, NULL, 0, n_nodes / 2 + 1};
  w.out = xmalloc((size_t)w.cap * sizeof *w.out);
  fold(&w, 0);
  *n_out = w.n;
  return w.out;
}

/* box_entry of child k of a wide node: the same operations in the same
 * order as box_entry's, so the same answer. */
static inline double wide_entry(const bvh4_node *n, int k, const slab_ray *s,
                                const int neg[3], double tmin, double tmax) {
  for (int a = 0; a < 3; a++) {
    double near = neg[a] ? n->hi[a][k] : n->lo[a][k];
    double far = neg[a] ? n->lo[a][k] : n->hi[a][k];
    double t0 = (near - s->o[a]) * s->inv[a];
    double t1 = (far - s->o[a]) * s->inv[a] * BOX_FAR_ROUNDING;
    tmin = t0 > tmin ? t0 : tmin;
    tmax = t1 < tmax ? t1 : tmax;
  }
  return tmin > tmax ? INFINITY : tmin;
}

/* wide_entry of the four children (empty slots give INFINITY), in two
 * pairs of SSE2 lanes where there are. */
static inline void wide_entries(const bvh4_node *n, const slab_ray *s,
                                const int neg[3], double tmin, double tmax,
                                double t[4]) {
#ifdef __SSE2__
  const __m128d round = _mm_set1_pd(BOX_FAR_ROUNDING);
  for (int h = 0; h < 4; h += 2) {
    __m128d lo = _mm_set1_pd(tmin), hi = _mm_set1_pd(tmax);
    for (int a = 0; a < 3; a++) {
      const float *nb = neg[a] ? &n->hi[a][h] : &n->lo[a][h];
      const float *fb = neg[a] ? &n->lo[a][h] : &n->hi[a][h];
      __m128d o = _mm_set1_pd(s->o[a]), inv = _mm_set1_pd(s->inv[a]);
      __m128d near =
          _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64((const __m128i *)nb)));
      __m128d far =
          _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64((const __m128i *)fb)));
      __m128d t0 = _mm_mul_pd(_mm_sub_pd(near, o), inv);
      __m128d t1 = _mm_mul_pd(_mm_mul_pd(_mm_sub_pd(far, o), inv), round);
      lo = _mm_max_pd(t0, lo);
      hi = _mm_min_pd(t1, hi);
    }
    __m128d miss = _mm_cmpgt_pd(lo, hi);
    __m128d r = _mm_or_pd(_mm_and_pd(miss, _mm_set1_pd(INFINITY)),
                          _mm_andnot_pd(miss, lo));
    _mm_storeu_pd(&t[h], r);
  }
#else
  for (int k = 0; k < 4; k++) t[k] = wide_entry(n, k, s, neg, tmin, tmax);
#endif
}

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define WIDE_AVX 1
/* wide_entries in one pass of four AVX lanes: the same operations on each
 * lane as SSE2's pairs (max and min take their operands in the same
 * order, so NaNs fall the same way), so the same distances. */
__attribute__((target("avx"))) static inline void
wide_entries_avx(const bvh4_node *n, const slab_ray *s, const int neg[3],
                 double tmin, double tmax, double t[4]) {
  const __m256d round = _mm256_set1_pd(BOX_FAR_ROUNDING);
  __m256d lo = _mm256_set1_pd(tmin), hi = _mm256_set1_pd(tmax);
#pragma GCC unroll 3
  for (int a = 0; a < 3; a++) {
    const float *nb = neg[a] ? n->hi[a] : n->lo[a];
    const float *fb = neg[a] ? n->lo[a] : n->hi[a];
    __m256d o = _mm256_set1_pd(s->o[a]), inv = _mm256_set1_pd(s->inv[a]);
    __m256d near = _mm256_cvtps_pd(_mm_loadu_ps(nb));
    __m256d far = _mm256_cvtps_pd(_mm_loadu_ps(fb));
    __m256d t0 = _mm256_mul_pd(_mm256_sub_pd(near, o), inv);
    __m256d t1 =
        _mm256_mul_pd(_mm256_mul_pd(_mm256_sub_pd(far, o), inv), round);
    lo = _mm256_max_pd(t0, lo);
    hi = _mm256_min_pd(t1, hi);
  }
  __m256d miss = _mm256_cmp_pd(lo, hi, _CMP_GT_OQ);
  /* (and, or rather than blendv, which gcc 12 turns into a branch a
     lane) */
  _mm256_storeu_pd(t,
                   _mm256_or_pd(_mm256_and_pd(miss, _mm256_set1_pd(INFINITY)),
                                _mm256_andnot_pd(miss, lo)));
}
#endif

typedef void (*wide_entries_fn)(const bvh4_node *n, const slab_ray *s,
                                const int neg[3], double tmin, double tmax,
                                double t[4]);

/* The walk, for each way of testing a node's four boxes. */
static inline __attribute__((always_inline)) bool
wide_walk(const bvh4_node *nodes, const ray *r, double tmin, double tmax,
          bvh_leaf_fn leaf, void *ctx, wide_entries_fn entries) {
  slab_ray s = {{r->o.x, r->o.y, r->o.z}, {0}, {0}, {0}};
  double d[3] = {r->d.x, r->d.y, r->d.z};
  int neg[3];
  for (int a = 0; a < 3; a++) {
    s.inv[a] = 1.0 / d[a];
    neg[a] = signbit(s.inv[a]) != 0;
  }
  /* entries waiting: a wide node or a leaf, with the distance at which
     the ray enters its box */
  struct {
    uint32_t node;
    uint16_t count;
    double t;
  } stack[3 * BVH_STACK];
  int sp = 0;
  bool found = false;
  uint64_t tests = 0;
  uint32_t node = 0;
  for (;;) {
    const bvh4_node *n = &nodes[node];
    double t[4];
    int order[4], m = 0;
    tests += n->n;
    entries(n, &s, neg, tmin, tmax, t);
    for (int k = 0; k < (int)n->n; k++) {
      if (t[k] == INFINITY) continue;
      /* insertion by entry distance, nearest first */
      int j = m++;
      while (j > 0 && t[order[j - 1]] > t[k]) order[j] = order[j - 1], j--;
      order[j] = k;
    }
    /* the farther ones wait, the nearest is next */
    for (int j = m - 1; j >= 1; j--) {
      int k = order[j];
      if (sp < 3 * BVH_STACK) {
        stack[sp].node = n->child[k];
        stack[sp].count = n->count[k];
        stack[sp].t = t[k];
        sp++;
      }
    }
    uint32_t next = 0;
    uint16_t count = 0;
    bool have = m > 0;
    if (have) next = n->child[order[0]], count = n->count[order[0]];
    /* leaves are run at once; then the stack, skipping what lies beyond
       the nearest hit so far */
    for (;;) {
      if (have && count) {
        if (leaf(ctx, next, count, &tmax)) found = true;
        have = false;
      }
      if (have) break;
      if (sp == 0) {
        count_box_tests(tests);
        return found;
      }
      sp--;
      if (found && stack[sp].t > tmax) continue;
      next = stack[sp].node, count = stack[sp].count, have = true;
    }
    node = next;
  }
}

#ifdef WIDE_AVX
__attribute__((target("avx"))) static bool
wide_walk_avx(const bvh4_node *nodes, const ray *r, double tmin, double tmax,
              bvh_leaf_fn leaf, void *ctx) {
  return wide_walk(nodes, r, tmin, tmax, leaf, ctx, wide_entries_avx);
}
#endif

/* Whether the walk uses AVX: -1 not decided yet (the processor is asked
 * once; the answer is the same on every thread). */
static int use_avx = -1;

bool bvh4_set_avx(int mode) {
#ifdef WIDE_AVX
  __builtin_cpu_init();
  int have = __builtin_cpu_supports("avx") ? 1 : 0;
  __atomic_store_n(&use_avx, mode < 0 ? have : mode && have, __ATOMIC_RELAXED);
  return mode > 0 ? have : true;
#else
  __atomic_store_n(&use_avx, 0, __ATOMIC_RELAXED);
  return mode <= 0;
#endif
}

bool bvh4_avx(void) {
  int avx = __atomic_load_n(&use_avx, __ATOMIC_RELAXED);
  if (avx < 0) {
    bvh4_set_avx(-1);
    avx = __atomic_load_n(&use_avx, __ATOMIC_RELAXED);
  }
  return avx > 0;
}

bool bvh4_traverse(const bvh4_node *nodes, const ray *r, double tmin,
                   double tmax, bvh_leaf_fn leaf, void *ctx) {
#ifdef WIDE_AVX
  if (bvh4_avx()) return wide_walk_avx(nodes, r, tmin, tmax, leaf, ctx);
#endif
  return wide_walk(nodes, r, tmin, tmax, leaf, ctx, wide_entries);
}

/* The scene's leaves: objects, with the tie rule of hit_before. */
typedef struct object_leaf {
  const bvh *b;
  const ray *r;
  double tmin;
  uint32_t skip;
  hit *h;
  bool found;
  uint64_t volume_tests, volume_misses; /* added to the statistics once */
} object_leaf;

/* Can the ray meet object i's own bounding volume (true for objects
 * bounded by their box alone, which the traversal has tested)? */
static inline bool meets_volume(object_leaf *c, uint32_t i, double limit) {
  uint32_t v = c->b->volume ? c->b->volume[i] : BOUND_AABB;
  bool meets;
  switch (BVH_VOLUME_KIND(v)) {
  case BOUND_SPHERE:
    meets = bound_sphere_meets(&c->b->spheres[BVH_VOLUME_INDEX(v)], c->r,
                               c->tmin, limit);
    break;
  case BOUND_OBB:
    meets =
        bound_obb_meets(&c->b->obbs[BVH_VOLUME_INDEX(v)], c->r, c->tmin, limit);
    break;
  default: return true;
  }
  c->volume_tests++;
  c->volume_misses += !meets;
  return meets;
}

static bool leaf_objects(void *ctx, uint32_t first, uint32_t count,
                         double *tmax) {
  object_leaf *c = ctx;
  bool any = false;
  for (uint32_t i = first; i < first + count; i++) {
    hit tmp;
    const object *o = c->b->objs[i];
    if (o->flags & c->skip) continue;
    /* a hit at exactly the best distance may still win the tie */
    double limit = c->found ? nextafter(c->h->t, INFINITY) : *tmax;
    if (!meets_volume(c, i, limit)) continue;
    if (object_intersect(o, c->r, c->tmin, limit, &tmp) &&
        hit_before(&tmp, o, c->found ? c->h : NULL)) {
      tmp.top_id = o->id;
      *c->h = tmp;
      *tmax = tmp.t;
      c->found = any = true;
    }
  }
  return any;
}

bool bvh_intersect(const bvh *b, const ray *r, double tmin, double tmax,
                   uint32_t skip, hit *h) {
  if (!b->n_nodes) return false;
  object_leaf c = {b, r, tmin, skip, h, false, 0, 0};
  bool found = bvh_traverse(b->nodes, r, tmin, tmax, leaf_objects, &c);
  if (stats_current && c.volume_tests) {
    stats_current->volume_tests += c.volume_tests;
    stats_current->volume_misses += c.volume_misses;
  }
  return found;
}
