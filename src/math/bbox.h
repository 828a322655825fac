/* Axis-aligned bounding boxes. */
#ifndef SCRY_MATH_BBOX_H
#define SCRY_MATH_BBOX_H

#include <float.h>
#include <stdbool.h>

#include "math/vec.h"
#include "math/xform.h"

typedef struct bbox {
  vec3 lo, hi;
} bbox;

/* Coordinates beyond this are treated as unbounded: POV-Ray drops hits
 * farther than 1e7 (MAX_DISTANCE), so a box reaching past it bounds
 * nothing useful. */
#define BBOX_HUGE 1e7

static inline bbox bbox_empty(void) {
  bbox b = {{DBL_MAX, DBL_MAX, DBL_MAX}, {-DBL_MAX, -DBL_MAX, -DBL_MAX}};
  return b;
}
static inline bool bbox_is_empty(const bbox *b) {
  return b->lo.x > b->hi.x || b->lo.y > b->hi.y || b->lo.z > b->hi.z;
}
static inline void bbox_add_point(bbox *b, vec3 p) {
  b->lo = v3_min(b->lo, p);
  b->hi = v3_max(b->hi, p);
}
static inline bbox bbox_union(bbox a, bbox b) {
  bbox r = {v3_min(a.lo, b.lo), v3_max(a.hi, b.hi)};
  return r;
}
static inline bbox bbox_intersect(bbox a, bbox b) {
  bbox r = {v3_max(a.lo, b.lo), v3_min(a.hi, b.hi)};
  return r;
}
static inline vec3 bbox_centre(const bbox *b) {
  return v3_scale(v3_add(b->lo, b->hi), 0.5);
}
static inline double bbox_area(const bbox *b) {
  vec3 d = v3_sub(b->hi, b->lo);
  if (d.x < 0 || d.y < 0 || d.z < 0) return 0;
  return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
}
static inline bool bbox_is_huge(const bbox *b) {
  return b->lo.x < -BBOX_HUGE || b->lo.y < -BBOX_HUGE || b->lo.z < -BBOX_HUGE ||
         b->hi.x > BBOX_HUGE || b->hi.y > BBOX_HUGE || b->hi.z > BBOX_HUGE;
}

/* The box around the transformed corners of b. */
bbox bbox_transform(const bbox *b, const mat43 *m);

#endif
