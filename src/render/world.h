/* The prepared scene the tracer works on: the objects flattened out of
 * plain unions (as POV-Ray splits unions for bounding), the bounded ones in
 * a bounding hierarchy and the unbounded ones beside it, and the lights. */
#ifndef SCRY_RENDER_WORLD_H
#define SCRY_RENDER_WORLD_H

#include "accel/bvh.h"
#include "accel/grid.h"
#include "accel/hitbuf.h"
#include "scene/scene.h"
#include "shapes/shape.h"

/* What finds the bounded objects' hits: the bounding hierarchy (the
 * default), a uniform grid (--accel grid) or nothing, every object tested
 * (--accel none, for measuring the others). */
typedef enum world_accel { WORLD_BVH, WORLD_GRID, WORLD_NONE } world_accel;

typedef struct world {
  const scene *scene;
  world_accel accel;
  bvh tree;               /* WORLD_BVH */
  grid cells;             /* WORLD_GRID */
  const object **bounded; /* WORLD_NONE */
  uint32_t n_bounded;
  /* the first-hit buffer, for rays from the camera (--first-hit) */
  hitbuf first_hit;
  bool use_first_hit;
  const object **unbounded;
  uint32_t n_unbounded;
  uint32_t n_objects; /* primitives after flattening */
  const light *const *lights;
  uint32_t n_lights;
  /* the objects with an interior of their own, for finding the interiors
   * a camera ray starts in */
  const object **with_interior;
  uint32_t n_with_interior;
} world;

/* How to prepare: the structure for all rays, and whether to add a
 * first-hit buffer for the rays from the camera of a width x height
 * image (only for cameras whose rays share their origin). */
typedef struct world_setup {
  world_accel accel;
  bool first_hit;
  int width, height;
  /* WORLD_BVH: every object bounded by its box alone, not by the sphere
   * or oriented box chosen for it (for measuring them) */
  bool aabb_only;
} world_setup;

/* Prepares s for rendering (caches CSG boxes in its objects), with the
 * bounding hierarchy or (world_build_with) as asked. */
void world_build(world *w, scene *s);
void world_build_with(world *w, scene *s, const world_setup *how);
void world_free(world *w);

/* Nearest hit with tmin < t < tmax over everything in the scene but the
 * objects with any of the flags in skip. */
bool world_intersect(const world *w, const ray *r, double tmin, double tmax,
                     uint32_t skip, hit *h);

#endif
