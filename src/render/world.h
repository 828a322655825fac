/* The prepared scene the tracer works on: the objects flattened out of
 * plain unions (as POV-Ray splits unions for bounding), the bounded ones in
 * a bounding hierarchy and the unbounded ones beside it, and the lights. */
#ifndef SCRY_RENDER_WORLD_H
#define SCRY_RENDER_WORLD_H

#include "accel/bvh.h"
#include "scene/scene.h"
#include "shapes/shape.h"

typedef struct world {
  const scene *scene;
  bvh tree;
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

/* Prepares s for rendering (caches CSG boxes in its objects). */
void world_build(world *w, scene *s);
void world_free(world *w);

/* Nearest hit with tmin < t < tmax over everything in the scene but the
 * objects with any of the flags in skip. */
bool world_intersect(const world *w, const ray *r, double tmin, double tmax,
                     uint32_t skip, hit *h);

#endif
