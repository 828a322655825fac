/* Bounding volume hierarchies: axis-aligned boxes, split by the surface
 * area heuristic over binned centroids (Wald 2007), up to BVH_LEAF_MAX
 * items per leaf, visited nearest child first.  Boxes are stored in
 * float, rounded outwards so that they still contain what they bound.
 *
 * Two levels use the same code: the scene's hierarchy over objects
 * (bvh_build, bvh_intersect) and each mesh's hierarchy over its triangles
 * (shapes/mesh.c), which calls the core below, bvh_build_items and
 * bvh_traverse, directly; instances of a mesh share its hierarchy. */
#ifndef SCRY_ACCEL_BVH_H
#define SCRY_ACCEL_BVH_H

#include <stdbool.h>
#include <stdint.h>

#include "accel/bound.h"
#include "math/bbox.h"
#include "shapes/shape.h"

#define BVH_LEAF_MAX 4

/* 32 bytes.  The two children of a node are consecutive and start at an
 * even index, so that testing both reads one 64-byte line; the root is
 * node 0 and node 1 is unused. */
typedef struct bvh_node {
  float lo[3], hi[3];
  /* leaf: items [first, first + count); inner (count == 0): the children
   * are nodes first and first + 1 */
  uint32_t first;
  uint16_t count;
  uint16_t axis; /* inner: the split axis, for front-to-back order */
} bvh_node;

/* A float box, already rounded outwards. */
typedef struct bvh_box {
  float lo[3], hi[3];
} bvh_box;

/* The float box that contains the double box b. */
bvh_box bvh_box_of(const bbox *b);

/* An item of the build: its box and the caller's index for it, laid out
 * so that the build reads lo and hi four floats at a time. */
typedef struct bvh_item {
  float lo[3];
  uint32_t id;
  float hi[3];
  uint32_t pad; /* 0 */
} bvh_item;

void bvh_item_set(bvh_item *it, const bvh_box *b, uint32_t id);

/* The core build over n >= 1 items.  The items are reordered in place
 * into leaf order (leaves refer to ranges of it), carrying their ids.
 * Returns the nodes (free() them) and their number in *n_nodes; the root
 * is node 0. */
bvh_node *bvh_build_items(bvh_item *items, uint32_t n, uint32_t *n_nodes);

/* Called for each leaf the ray reaches, nearest first, with the range of
 * items [first, first + count); returns true when it found a hit, after
 * lowering *tmax to it (a traversal that wants every hit leaves *tmax
 * alone).  Nodes entirely beyond *tmax are skipped. */
typedef bool (*bvh_leaf_fn)(void *ctx, uint32_t first, uint32_t count,
                            double *tmax);

/* Walks the hierarchy for tmin < t < tmax; true if any leaf call did. */
bool bvh_traverse(const bvh_node *nodes, const ray *r, double tmin, double tmax,
                  bvh_leaf_fn leaf, void *ctx);

/* The same hierarchy with four children a node (the binary one with
 * every other level folded in), their boxes side by side for the SIMD
 * box test.  child[k]: a wide node's index, or for a leaf (count[k] > 0)
 * its first item; slots past n are empty. */
typedef struct bvh4_node {
  float lo[3][4], hi[3][4];
  uint32_t child[4];
  uint16_t count[4];
  uint32_t n;
} bvh4_node;

/* The wide form of a binary hierarchy of n_nodes nodes (nodes[0] its
 * root; NULL for a hierarchy that is one leaf); *n_out its nodes. */
bvh4_node *bvh4_collapse(const bvh_node *nodes, uint32_t n_nodes,
                         uint32_t *n_out);

/* bvh_traverse on the wide form: the same boxes tested with the same
 * arithmetic, children visited nearest first. */
bool bvh4_traverse(const bvh4_node *nodes, const ray *r, double tmin,
                   double tmax, bvh_leaf_fn leaf, void *ctx);
/* How bvh4_traverse tests a node's four boxes: with AVX when the
 * processor has it (mode -1, the default; x86-64 only), with pairs of
 * SSE2 lanes (0), with AVX (1).  Both give the same distances.  Returns
 * false when the mode cannot be had here (then the pairs are used).  For
 * tests and measurements. */
bool bvh4_set_avx(int mode);
/* Whether bvh4_traverse uses AVX now (the processor is asked on the first
 * call); the leaf tests that have an AVX form follow it. */
bool bvh4_avx(void);

typedef struct bvh {
  bvh_node *nodes;
  uint32_t n_nodes;
  const object **objs;
  uint32_t n_objs;
  /* per object, in the order of objs: the volume tested before it
   * (BVH_VOLUME_KIND: a bound_kind; BVH_VOLUME_INDEX: its place in
   * spheres or obbs); NULL when every object is bounded by its box only */
  uint32_t *volume;
  bound_sphere *spheres;
  bound_obb *obbs;
  /* objects by the kind of volume chosen for them (for --stats) */
  uint32_t n_by_kind[BOUND_KIND_COUNT];
} bvh;

#define BVH_VOLUME_KIND(v)  ((v)&3u)
#define BVH_VOLUME_INDEX(v) ((v) >> 2)

/* Builds over n objects with their world boxes, choosing for each the
 * bounding volume tested before it (accel/bound.h); bvh_build_boxes_only
 * bounds every object by its box alone (--aabb-only, for measuring). */
void bvh_build(bvh *b, const object *const *objs, const bbox *boxes,
               uint32_t n);
void bvh_build_boxes_only(bvh *b, const object *const *objs, const bbox *boxes,
                          uint32_t n);
void bvh_free(bvh *b);

/* Nearest hit with tmin < t < tmax, ignoring objects with any of the
 * flags in skip (OBJ_NO_IMAGE for camera rays, ...). */
bool bvh_intersect(const bvh *b, const ray *r, double tmin, double tmax,
                   uint32_t skip, hit *h);

#endif
