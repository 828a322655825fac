/* A bounding volume hierarchy over objects: axis-aligned boxes, split by
 * the surface area heuristic over binned centroids (Wald 2007), up to
 * BVH_LEAF_MAX objects per leaf, visited nearest child first.  Boxes are
 * stored in float, rounded outwards so that they still contain what they
 * bound. */
#ifndef SCRY_ACCEL_BVH_H
#define SCRY_ACCEL_BVH_H

#include <stdbool.h>
#include <stdint.h>

#include "math/bbox.h"
#include "shapes/shape.h"

#define BVH_LEAF_MAX 4

typedef struct bvh_node {
  float lo[3], hi[3];
  /* leaf: objects [first, first + count); inner (count == 0): the left
   * child is the next node, the right child is node `first` */
  uint32_t first;
  uint16_t count;
  uint16_t axis; /* inner: the split axis, for front-to-back order */
} bvh_node;

typedef struct bvh {
  bvh_node *nodes;
  uint32_t n_nodes;
  const object **objs;
  uint32_t n_objs;
} bvh;

/* Builds over n objects with their world boxes. */
void bvh_build(bvh *b, const object *const *objs, const bbox *boxes,
               uint32_t n);
void bvh_free(bvh *b);

/* Nearest hit with tmin < t < tmax, ignoring objects with any of the
 * flags in skip (OBJ_NO_IMAGE for camera rays, ...). */
bool bvh_intersect(const bvh *b, const ray *r, double tmin, double tmax,
                   uint32_t skip, hit *h);

#endif
