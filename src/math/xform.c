#include "math/xform.h"

#include <string.h>

/* A matrix is singular for `matrix` when its determinant is this small
 * relative to nothing in particular: POV-Ray's MInvers gives up at the
 * same magnitude, and such a transform squashes space to a plane. */
#define SINGULAR_DET 1e-20

static const double deg_to_rad = 3.14159265358979323846 / 180.0;

static void mat_identity(mat43 *m) {
  memset(m, 0, sizeof *m);
  m->m[0][0] = m->m[1][1] = m->m[2][2] = 1;
}

/* r = a * b for affine matrices (row-vector convention). */
static mat43 mat_mul(const mat43 *a, const mat43 *b) {
  mat43 r;
  for (int i = 0; i < 4; i++) {
    for (int j = 0; j < 3; j++) {
      double s = a->m[i][0] * b->m[0][j] + a->m[i][1] * b->m[1][j] +
                 a->m[i][2] * b->m[2][j];
      r.m[i][j] = s + (i == 3 ? b->m[3][j] : 0);
    }
  }
  return r;
}

vec3 mat_point(const mat43 *m, vec3 p) {
  const double(*a)[3] = m->m;
  return v3(p.x * a[0][0] + p.y * a[1][0] + p.z * a[2][0] + a[3][0],
            p.x * a[0][1] + p.y * a[1][1] + p.z * a[2][1] + a[3][1],
            p.x * a[0][2] + p.y * a[1][2] + p.z * a[2][2] + a[3][2]);
}

vec3 mat_dir(const mat43 *m, vec3 d) {
  const double(*a)[3] = m->m;
  return v3(d.x * a[0][0] + d.y * a[1][0] + d.z * a[2][0],
            d.x * a[0][1] + d.y * a[1][1] + d.z * a[2][1],
            d.x * a[0][2] + d.y * a[1][2] + d.z * a[2][2]);
}

vec3 mat_normal_from_inv(const mat43 *inv, vec3 n) {
  const double(*a)[3] = inv->m;
  return v3(n.x * a[0][0] + n.y * a[0][1] + n.z * a[0][2],
            n.x * a[1][0] + n.y * a[1][1] + n.z * a[1][2],
            n.x * a[2][0] + n.y * a[2][1] + n.z * a[2][2]);
}

void xform_identity(xform *t) {
  mat_identity(&t->fwd);
  mat_identity(&t->inv);
}

void xform_translate(xform *t, vec3 v) {
  xform_identity(t);
  t->fwd.m[3][0] = v.x, t->fwd.m[3][1] = v.y, t->fwd.m[3][2] = v.z;
  t->inv.m[3][0] = -v.x, t->inv.m[3][1] = -v.y, t->inv.m[3][2] = -v.z;
}

void xform_scale(xform *t, vec3 v) {
  xform_identity(t);
  t->fwd.m[0][0] = v.x, t->fwd.m[1][1] = v.y, t->fwd.m[2][2] = v.z;
  t->inv.m[0][0] = 1 / v.x, t->inv.m[1][1] = 1 / v.y, t->inv.m[2][2] = 1 / v.z;
}

/* One elementary rotation about axis (0, 1, 2) by radians a.  The inverse
 * of a rotation is its transpose. */
static void axis_rotation(xform *t, int axis, double a) {
  double c = cos(a), s = sin(a);
  int i = (axis + 1) % 3, j = (axis + 2) % 3;
  xform_identity(t);
  t->fwd.m[i][i] = c, t->fwd.m[i][j] = s;
  t->fwd.m[j][i] = -s, t->fwd.m[j][j] = c;
  t->inv.m[i][i] = c, t->inv.m[i][j] = -s;
  t->inv.m[j][i] = s, t->inv.m[j][j] = c;
}

void xform_rotate(xform *t, vec3 degrees) {
  xform r;
  xform_identity(t);
  double a[3] = {degrees.x, degrees.y, degrees.z};
  for (int axis = 0; axis < 3; axis++) {
    if (a[axis] == 0) continue;
    axis_rotation(&r, axis, a[axis] * deg_to_rad);
    xform_then(t, &r);
  }
}

void xform_then(xform *t, const xform *then) {
  t->fwd = mat_mul(&t->fwd, &then->fwd);
  t->inv = mat_mul(&then->inv, &t->inv);
}

void xform_invert(xform *t) {
  mat43 tmp = t->fwd;
  t->fwd = t->inv;
  t->inv = tmp;
}

bool xform_is_identity(const xform *t) {
  mat43 id;
  mat_identity(&id);
  return memcmp(&t->fwd, &id, sizeof id) == 0;
}

/* Inverse of an affine matrix: the 3x3 part by cofactors, then the
 * translation moved through it. */
static bool mat_inverse(const mat43 *m, mat43 *r) {
  const double(*a)[3] = m->m;
  double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  if (fabs(det) < SINGULAR_DET) return false;
  double d = 1 / det;
  r->m[0][0] = c00 * d;
  r->m[1][0] = c01 * d;
  r->m[2][0] = c02 * d;
  r->m[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * d;
  r->m[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * d;
  r->m[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * d;
  r->m[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * d;
  r->m[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * d;
  r->m[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * d;
  vec3 tr = mat_dir(r, v3(a[3][0], a[3][1], a[3][2]));
  r->m[3][0] = -tr.x, r->m[3][1] = -tr.y, r->m[3][2] = -tr.z;
  return true;
}

bool xform_from_matrix(xform *t, const double v[12]) {
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 3; j++) t->fwd.m[i][j] = v[i * 3 + j];
  return mat_inverse(&t->fwd, &t->inv);
}

vec3 vec_rotate(vec3 v, vec3 degrees) {
  xform t;
  xform_rotate(&t, degrees);
  return xform_dir(&t, v);
}

/* Rodrigues' rotation; in coordinates POV-Ray's vaxis_rotate is the
 * textbook formula, so vaxis_rotate(y, x, 90) = z as rotate <90,0,0>. */
vec3 vec_axis_rotate(vec3 v, vec3 axis, double degrees) {
  vec3 k = v3_norm(axis);
  double a = degrees * deg_to_rad, c = cos(a), s = sin(a);
  vec3 r = v3_scale(v, c);
  r = v3_add(r, v3_scale(v3_cross(k, v), s));
  r = v3_add(r, v3_scale(k, v3_dot(k, v) * (1 - c)));
  return r;
}
