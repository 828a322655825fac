/* Bounding volumes of single objects: besides the world box the scene's
 * hierarchy keeps, a bounding sphere and an oriented box (the object's
 * box in its own frame, carried by its transform), and the choice of the
 * one worth testing before the exact intersection (Weghorst, Hooper and
 * Greenberg 1984, "Improved computational methods for ray tracing": the
 * volume to use is the one that minimises the test's cost plus the
 * object's cost times the chance the volume is hit).
 *
 * Every volume contains every hit its object can report, with room for
 * rounding (BOUND_PAD), so that a ray the volume rejects could not have
 * hit the object: using them never changes a picture. */
#ifndef SCRY_ACCEL_BOUND_H
#define SCRY_ACCEL_BOUND_H

#include <math.h>
#include <stdbool.h>

#include "math/bbox.h"
#include "shapes/shape.h"

/* What an object is tested with before its exact intersection.
 * BOUND_AABB: nothing more than its world box in the hierarchy. */
#define BOUND_KINDS(X)                                                         \
  X(AABB, "box")                                                               \
  X(SPHERE, "sphere")                                                          \
  X(OBB, "oriented box")

typedef enum bound_kind {
#define BOUND_ENUM(id, name) BOUND_##id,
  BOUND_KINDS(BOUND_ENUM)
#undef BOUND_ENUM
      BOUND_KIND_COUNT
} bound_kind;

extern const char *const bound_kind_names[BOUND_KIND_COUNT];

/* A world-space sphere; r2 is the square of the radius, padded. */
typedef struct bound_sphere {
  vec3 c;
  double r2;
} bound_sphere;

/* A world-space oriented box: the points p with
 * lo[i] <= row[i] . (p, 1) <= hi[i], the bounds padded. */
typedef struct bound_obb {
  double row[3][4];
  double lo[3], hi[3];
} bound_obb;

/* The candidates for one object, with their surface areas (area[k] is 0
 * for a kind the object does not have). */
typedef struct bound_set {
  bbox box;
  bound_sphere sphere;
  bound_obb obb;
  bool has[BOUND_KIND_COUNT];
  double area[BOUND_KIND_COUNT];
} bound_set;

/* The candidates of a bounded object (box: its world box, as
 * object_bounds gives it). */
void bound_candidates(const object *o, const bbox *box, bound_set *out);

/* The kind whose expected cost is lowest for o, tested after a ray has
 * met a hierarchy node of surface area node_area that holds o. */
bound_kind bound_choose(const object *o, const bound_set *s, double node_area);

/* The cost of testing o exactly, in units of one sphere test: by its
 * shape's kind, more for a transformed object or a CSG of many. */
double bound_object_cost(const object *o);

/* Can the ray meet the volume for tmin < t < tmax?  False only when it
 * cannot; true may be wrong (the volume is larger than the object). */
static inline bool bound_sphere_meets(const bound_sphere *s, const ray *r,
                                      double tmin, double tmax) {
  /* The squared distance of the line from the centre, times d.d, is
   * |oc x d|^2: the cross product does not cancel for rays from far away
   * as |oc|^2 d.d - (oc.d)^2 does (Haines et al. 2019, "Precision
   * improvements for ray/sphere intersection"), and no division is
   * needed.  The chord is then [b - sqrt(h), b + sqrt(h)] / d.d. */
  vec3 oc = v3_sub(s->c, r->o);
  double dd = v3_dot(r->d, r->d), b = v3_dot(oc, r->d);
  vec3 x = v3_cross(oc, r->d);
  double h = s->r2 * dd - v3_dot(x, x);
  if (h < 0) return false;
  double before = tmin * dd - b, beyond = b - tmax * dd;
  if (before > 0 && before * before > h) return false; /* all before tmin */
  if (beyond > 0 && beyond * beyond > h) return false; /* all beyond tmax */
  return true;
}

/* The far slab distance is stretched as the hierarchy's is (bvh.c,
 * Ize 2013), so that the rounding of a division cannot shrink the box. */
#define BOUND_FAR_ROUNDING                                                     \
  (1 + 2 * (3 * DBL_EPSILON / 2) / (1 - 3 * DBL_EPSILON / 2))

static inline bool bound_obb_meets(const bound_obb *b, const ray *r,
                                   double tmin, double tmax) {
  /* slabs (Kay and Kajiya 1986) in the box's own coordinates; a NaN
   * distance (the ray in a slab's plane, parallel to it) keeps the old
   * bound, which is the conservative answer */
  for (int i = 0; i < 3; i++) {
    const double *w = b->row[i];
    double o = w[0] * r->o.x + w[1] * r->o.y + w[2] * r->o.z + w[3];
    double inv = 1 / (w[0] * r->d.x + w[1] * r->d.y + w[2] * r->d.z);
    double t0 = (b->lo[i] - o) * inv, t1 = (b->hi[i] - o) * inv;
    if (signbit(inv)) {
      double t = t0;
      t0 = t1, t1 = t;
    }
    t1 *= BOUND_FAR_ROUNDING;
    tmin = t0 > tmin ? t0 : tmin;
    tmax = t1 < tmax ? t1 : tmax;
  }
  return tmin <= tmax;
}

#endif
