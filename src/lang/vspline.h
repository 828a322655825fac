/* spline { } values of the scene language (reference 3.3.1.11): a path
 * through points, each at a value of its parameter, evaluated as S(t) or
 * S(t, KIND).  The four kinds and how POV-Ray 3.7 evaluates them (the
 * facts are in POVRAY-PARITY.md):
 *   linear_spline     straight lines between the points;
 *   quadratic_spline  on [t_i, t_i+1] the parabola through the points
 *                     i-1, i, i+1 (0, 1, 2 on the first segment);
 *   cubic_spline      Hermite cubics whose tangent at a point is the mean
 *                     of the slopes of its two sides; defined from the
 *                     second point to the last but one;
 *   natural_spline    the natural cubic spline through all the points
 *                     (no curvature at the ends).
 * Outside the range a spline is defined on, it stays at the nearest end
 * point.  The result has as many components as the longest point. */
#ifndef SCRY_LANG_VSPLINE_H
#define SCRY_LANG_VSPLINE_H

#include "lang/diag.h"
#include "util/arena.h"

typedef enum vspline_kind {
  VSPLINE_LINEAR,
  VSPLINE_QUADRATIC,
  VSPLINE_CUBIC,
  VSPLINE_NATURAL,
} vspline_kind;

typedef struct vspline {
  vspline_kind kind;
  int n;   /* points, in increasing order of t */
  int dim; /* components of the result, 2 to 5 */
  double *t;
  double (*p)[5];
  /* natural_spline: the second derivatives at the points, made when
     first needed */
  double (*m2)[5];
} vspline;

/* A spline of n points (t[i], p[i]) in any order, put in order as
 * POV-Ray does it (of two points at the same t, the later one replaces
 * the earlier unless the earlier was the last so far).  Copies the
 * arrays. */
vspline *vspline_new(arena *mem, vspline_kind kind, int n, const double *t,
                     const double (*p)[5], int dim);

/* The point at t, evaluated as a spline of the given kind; out gets
 * s->dim components (5 written). */
void vspline_eval(arena *mem, const vspline *s, vspline_kind kind, double t,
                  double out[5]);

#endif
