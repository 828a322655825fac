#include "accel/bvh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render/stats.h"
#include "util/arena.h"

/* Centroids are binned into this many slots per axis for the SAH. */
#define SAH_BINS 16
/* Cost of visiting an inner node relative to intersecting one object. */
#define SAH_TRAVERSAL_COST 0.5
/* Traversal stack.  Below BVH_SAH_DEPTH levels the build halves instead
 * of using the SAH, so a tree is at most BVH_SAH_DEPTH + log2(n) deep,
 * well inside the stack. */
#define BVH_STACK     128
#define BVH_SAH_DEPTH 64

typedef struct build {
  const bbox *boxes;
  vec3 *centres;
  uint32_t *idx;
  bvh_node *nodes;
  uint32_t n_nodes, cap_nodes;
} build;

static uint32_t new_node(build *bd) {
  if (bd->n_nodes == bd->cap_nodes) {
    bd->cap_nodes = bd->cap_nodes ? bd->cap_nodes * 2 : 64;
    bd->nodes = xrealloc(bd->nodes, bd->cap_nodes * sizeof *bd->nodes);
  }
  return bd->n_nodes++;
}

/* Float box that contains the double box. */
static void store_box(bvh_node *n, const bbox *b) {
  double lo[3] = {b->lo.x, b->lo.y, b->lo.z},
         hi[3] = {b->hi.x, b->hi.y, b->hi.z};
  for (int i = 0; i < 3; i++) {
    float l = (float)lo[i], h = (float)hi[i];
    if ((double)l > lo[i]) l = nextafterf(l, -INFINITY);
    if ((double)h < hi[i]) h = nextafterf(h, INFINITY);
    n->lo[i] = l;
    n->hi[i] = h;
  }
}

typedef struct bin {
  bbox box;
  uint32_t count;
} bin;

/* Best SAH split of [first, first + n) along any axis; returns false when
 * no split is cheaper than a leaf (or the centroids coincide). */
static bool find_split(build *bd, uint32_t first, uint32_t n, const bbox *cb,
                       int *axis_out, double *pos_out) {
  double best = (double)n; /* cost of a leaf, in units of one test */
  bool found = false;
  for (int axis = 0; axis < 3; axis++) {
    double lo = v3_comp(cb->lo, axis), hi = v3_comp(cb->hi, axis);
    if (hi - lo <= 0) continue;
    bin bins[SAH_BINS];
    for (int i = 0; i < SAH_BINS; i++)
      bins[i].box = bbox_empty(), bins[i].count = 0;
    double scale = SAH_BINS / (hi - lo);
    for (uint32_t i = first; i < first + n; i++) {
      uint32_t o = bd->idx[i];
      int k = (int)((v3_comp(bd->centres[o], axis) - lo) * scale);
      if (k >= SAH_BINS) k = SAH_BINS - 1;
      if (k < 0) k = 0;
      bins[k].box = bbox_union(bins[k].box, bd->boxes[o]);
      bins[k].count++;
    }
    /* sweep from the right, then from the left */
    double right_area[SAH_BINS];
    uint32_t right_count[SAH_BINS];
    bbox acc = bbox_empty();
    uint32_t cnt = 0;
    for (int i = SAH_BINS - 1; i > 0; i--) {
      acc = bbox_union(acc, bins[i].box);
      cnt += bins[i].count;
      right_area[i] = bbox_area(&acc);
      right_count[i] = cnt;
    }
    acc = bbox_empty();
    cnt = 0;
    bbox whole = bbox_empty();
    for (int i = 0; i < SAH_BINS; i++) whole = bbox_union(whole, bins[i].box);
    double inv_area = 1 / fmax(bbox_area(&whole), 1e-300);
    for (int i = 0; i < SAH_BINS - 1; i++) {
      acc = bbox_union(acc, bins[i].box);
      cnt += bins[i].count;
      if (cnt == 0 || right_count[i + 1] == 0) continue;
      double cost =
          SAH_TRAVERSAL_COST +
          (bbox_area(&acc) * cnt + right_area[i + 1] * right_count[i + 1]) *
              inv_area;
      if (cost < best) {
        best = cost;
        *axis_out = axis;
        *pos_out = lo + (i + 1) / scale;
        found = true;
      }
    }
  }
  return found;
}

static uint32_t partition(build *bd, uint32_t first, uint32_t n, int axis,
                          double pos) {
  uint32_t i = first, j = first + n;
  while (i < j) {
    if (v3_comp(bd->centres[bd->idx[i]], axis) < pos) {
      i++;
    } else {
      uint32_t t = bd->idx[i];
      bd->idx[i] = bd->idx[--j];
      bd->idx[j] = t;
    }
  }
  return i - first;
}

static void swap_idx(uint32_t *idx, uint32_t i, uint32_t j) {
  uint32_t t = idx[i];
  idx[i] = idx[j];
  idx[j] = t;
}

/* Quickselect with a three-way partition (equal keys in the middle, so
 * coincident objects cost linear time): afterwards the element of rank k
 * by centroid along axis is at first + k, smaller ones before it. */
static void select_kth(build *bd, uint32_t first, uint32_t n, uint32_t k,
                       int axis) {
  uint32_t *idx = bd->idx;
  uint32_t lo = first, hi = first + n, want = first + k; /* [lo, hi) */
  while (hi - lo > 1) {
    double pivot = v3_comp(bd->centres[idx[lo + (hi - lo) / 2]], axis);
    uint32_t lt = lo, i = lo, gt = hi;
    while (i < gt) {
      double c = v3_comp(bd->centres[idx[i]], axis);
      if (c < pivot)
        swap_idx(idx, lt++, i++);
      else if (c > pivot)
        swap_idx(idx, i, --gt);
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

static uint32_t build_node(build *bd, uint32_t first, uint32_t n, int depth) {
  uint32_t id = new_node(bd);
  bbox box = bbox_empty(), cb = bbox_empty();
  for (uint32_t i = first; i < first + n; i++) {
    box = bbox_union(box, bd->boxes[bd->idx[i]]);
    bbox_add_point(&cb, bd->centres[bd->idx[i]]);
  }
  store_box(&bd->nodes[id], &box);
  int axis = 0;
  double pos = 0;
  uint32_t left = 0;
  bool split = n > BVH_LEAF_MAX;
  if (split) {
    if (depth < BVH_SAH_DEPTH && find_split(bd, first, n, &cb, &axis, &pos)) {
      left = partition(bd, first, n, axis, pos);
    }
    if (left == 0 || left == n) {
      /* no cheaper split, or too deep for the SAH: split at the median
       * object, which bounds the depth by log2(n) */
      axis = 0;
      vec3 d = v3_sub(cb.hi, cb.lo);
      if (d.y > d.x && d.y >= d.z)
        axis = 1;
      else if (d.z > d.x && d.z > d.y)
        axis = 2;
      left = n / 2;
      select_kth(bd, first, n, left, axis);
    }
  }
  if (!split) {
    bd->nodes[id].first = first;
    bd->nodes[id].count = (uint16_t)n;
    bd->nodes[id].axis = 0;
    return id;
  }
  build_node(bd, first, left, depth + 1);
  uint32_t right = build_node(bd, first + left, n - left, depth + 1);
  bd->nodes[id].first = right;
  bd->nodes[id].count = 0;
  bd->nodes[id].axis = (uint16_t)axis;
  return id;
}

void bvh_build(bvh *b, const object *const *objs, const bbox *boxes,
               uint32_t n) {
  memset(b, 0, sizeof *b);
  if (n == 0) return;
  build bd = {
      boxes, xmalloc(n * sizeof(vec3)), xmalloc(n * sizeof(uint32_t)), NULL, 0,
      0};
  for (uint32_t i = 0; i < n; i++) {
    bd.centres[i] = bbox_centre(&boxes[i]);
    bd.idx[i] = i;
  }
  build_node(&bd, 0, n, 0);
  b->nodes = bd.nodes;
  b->n_nodes = bd.n_nodes;
  b->objs = xmalloc(n * sizeof *b->objs);
  for (uint32_t i = 0; i < n; i++) b->objs[i] = objs[bd.idx[i]];
  b->n_objs = n;
  free(bd.centres);
  free(bd.idx);
}

void bvh_free(bvh *b) {
  free(b->nodes);
  free(b->objs);
  memset(b, 0, sizeof *b);
}

/* Slab test of a float box; returns the entry distance or INFINITY. */
static inline double box_entry(const bvh_node *n, const double o[3],
                               const double inv[3], double tmin, double tmax) {
  for (int a = 0; a < 3; a++) {
    double t0 = (n->lo[a] - o[a]) * inv[a];
    double t1 = (n->hi[a] - o[a]) * inv[a];
    if (t0 > t1) {
      double t = t0;
      t0 = t1;
      t1 = t;
    }
    /* NaN from 0 * inf (origin on a slab plane, direction parallel) keeps
     * the old bound, which is the conservative answer */
    if (t0 > tmin) tmin = t0;
    if (t1 < tmax) tmax = t1;
    if (tmin > tmax) return INFINITY;
  }
  return tmin;
}

bool bvh_intersect(const bvh *b, const ray *r, double tmin, double tmax,
                   uint32_t skip, hit *h) {
  if (!b->n_nodes) return false;
  double o[3] = {r->o.x, r->o.y, r->o.z};
  double d[3] = {r->d.x, r->d.y, r->d.z};
  double inv[3];
  for (int a = 0; a < 3; a++) inv[a] = 1.0 / d[a];
  uint32_t stack[BVH_STACK];
  int sp = 0;
  bool found = false;
  uint32_t node = 0;
  stats_bbox();
  if (box_entry(&b->nodes[0], o, inv, tmin, tmax) == INFINITY) return false;
  for (;;) {
    const bvh_node *n = &b->nodes[node];
    if (n->count) {
      for (uint32_t i = n->first; i < n->first + n->count; i++) {
        hit tmp;
        const object *o = b->objs[i];
        if (o->flags & skip) continue;
        /* a hit at exactly the best distance may still win the tie */
        double limit = found ? nextafter(h->t, INFINITY) : tmax;
        if (object_intersect(o, r, tmin, limit, &tmp) &&
            hit_before(&tmp, o, found ? h : NULL)) {
          tmp.top_id = o->id;
          *h = tmp;
          tmax = tmp.t;
          found = true;
        }
      }
    } else {
      uint32_t near = node + 1, far = n->first;
      if (d[n->axis] < 0) {
        uint32_t t = near;
        near = far;
        far = t;
      }
      stats_bbox();
      stats_bbox();
      double tn = box_entry(&b->nodes[near], o, inv, tmin, tmax);
      double tf = box_entry(&b->nodes[far], o, inv, tmin, tmax);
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
      if (sp == 0) return found;
      node = stack[--sp];
      if (!found) break;
      if (box_entry(&b->nodes[node], o, inv, tmin, tmax) != INFINITY) break;
    }
  }
}
