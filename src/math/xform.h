/* Affine transforms in POV-Ray's convention: points are row vectors and
 * p' = p * M, so applying A then B is the product A * B.  A transform keeps
 * its matrix and the inverse together; the inverse is built exactly
 * (in reverse order) for every elementary transform and computed
 * numerically only for a user-given `matrix`. */
#ifndef SCRY_MATH_XFORM_H
#define SCRY_MATH_XFORM_H

#include <stdbool.h>
#include "math/vec.h"

/* Rows 0..2 are the linear part, row 3 the translation. */
typedef struct mat43 {
  double m[4][3];
} mat43;

typedef struct xform {
  mat43 fwd; /* object to world */
  mat43 inv; /* world to object */
} xform;

void xform_identity(xform *t);
void xform_translate(xform *t, vec3 v);
/* Components of v must be non-zero; the caller reports zero scales. */
void xform_scale(xform *t, vec3 v);
/* Rotation by v.x degrees about x, then v.y about y, then v.z about z,
 * left-handed as in POV-Ray. */
void xform_rotate(xform *t, vec3 degrees);
/* The 12 values of POV-Ray's `matrix <...>` in the order written.
 * Returns false when the matrix is singular (no inverse). */
bool xform_from_matrix(xform *t, const double v[12]);
/* t = t followed by then. */
void xform_then(xform *t, const xform *then);
void xform_invert(xform *t);
bool xform_is_identity(const xform *t);

vec3 mat_point(const mat43 *m, vec3 p);
vec3 mat_dir(const mat43 *m, vec3 d);
/* Transforms a normal given the inverse of the point transform:
 * n' = n * transpose(inv). */
vec3 mat_normal_from_inv(const mat43 *inv, vec3 n);

static inline vec3 xform_point(const xform *t, vec3 p) {
  return mat_point(&t->fwd, p);
}
static inline vec3 xform_dir(const xform *t, vec3 d) {
  return mat_dir(&t->fwd, d);
}
static inline vec3 xform_inv_point(const xform *t, vec3 p) {
  return mat_point(&t->inv, p);
}
static inline vec3 xform_inv_dir(const xform *t, vec3 d) {
  return mat_dir(&t->inv, d);
}
/* Object-space normal to world space (inverse transpose). */
static inline vec3 xform_normal(const xform *t, vec3 n) {
  return mat_normal_from_inv(&t->inv, n);
}

/* Rotates v about axis by degrees (vaxis_rotate); v rotated by vrotate. */
vec3 vec_axis_rotate(vec3 v, vec3 axis, double degrees);
vec3 vec_rotate(vec3 v, vec3 degrees);

#endif
