/* Render statistics: rays by kind and intersection tests by shape kind.
 * Each worker thread counts into its own block (no sharing, no atomics);
 * the blocks are summed when the render ends. */
#ifndef SCRY_RENDER_STATS_H
#define SCRY_RENDER_STATS_H

#include <stdint.h>
#include <stdio.h>

#include "shapes/shape.h"

/* camera:      the primary rays of the one-sample image: pixel centres
 *              (with sampling method 1 also the centres just outside the
 *              image's top row and left column, which edge pixels are
 *              compared with), or method 2's pixel corners;
 * supersample: every further primary ray anti-aliasing traces (POV-Ray's
 *              "Samples" count); with --samples N, all N rays of a pixel.
 * A render without anti-aliasing traces exactly width * height camera
 * rays and no supersamples. */
#define RAY_KINDS(X)                                                           \
  X(CAMERA, "camera")                                                          \
  X(SUPERSAMPLE, "supersample")                                                \
  X(SHADOW, "shadow")                                                          \
  X(REFLECTED, "reflected")                                                    \
  X(REFRACTED, "refracted")                                                    \
  X(TRANSMITTED, "transmitted")

typedef enum ray_kind {
#define RAY_ENUM(id, name) RAY_##id,
  RAY_KINDS(RAY_ENUM)
#undef RAY_ENUM
      RAY_KIND_COUNT
} ray_kind;

typedef struct render_stats {
  uint64_t rays[RAY_KIND_COUNT];
  uint64_t tests[SHAPE_KIND_COUNT], hits[SHAPE_KIND_COUNT];
  uint64_t bbox_tests;
  /* the objects' own bounding volumes (accel/bound.h) tested, and how
   * many of those tests spared the object's */
  uint64_t volume_tests, volume_misses;
  /* objects bounded by a sphere and by an oriented box (set once, by
   * render_scene) */
  uint64_t sphere_bounded, obb_bounded;
  uint64_t max_level;
} render_stats;

/* The block the calling thread counts into; NULL counts nothing. */
extern _Thread_local render_stats *stats_current;

static inline void stats_ray(ray_kind k) {
  if (stats_current) stats_current->rays[k]++;
}
static inline void stats_bbox(void) {
  if (stats_current) stats_current->bbox_tests++;
}

void stats_add(render_stats *sum, const render_stats *part);
void stats_print(FILE *out, const render_stats *s);

#endif
