/* spline { } values (see vspline.h). */
#include "lang/vspline.h"

#include <stdlib.h>
#include <string.h>

vspline *vspline_new(arena *mem, vspline_kind kind, int n, const double *t,
                     const double (*p)[5], int dim) {
  vspline *s = arena_zalloc(mem, sizeof *s);
  s->kind = kind;
  s->dim = dim;
  s->t = arena_alloc(mem, (size_t)(n ? n : 1) * sizeof *s->t);
  s->p = arena_alloc(mem, (size_t)(n ? n : 1) * sizeof *s->p);
  /* in order of t, as POV-Ray 3.7 inserts them: a point after the last
     is appended, one at the last point's t is dropped, one before it
     goes into place, replacing a point at the same t */
  int m = 0;
  for (int i = 0; i < n; i++) {
    if (m > 0 && t[i] == s->t[m - 1]) continue;
    int j = m;
    while (j > 0 && s->t[j - 1] > t[i]) j--;
    if (j > 0 && s->t[j - 1] == t[i]) {
      memcpy(s->p[j - 1], p[i], sizeof s->p[0]);
      continue;
    }
    memmove(&s->t[j + 1], &s->t[j], (size_t)(m - j) * sizeof *s->t);
    memmove(&s->p[j + 1], &s->p[j], (size_t)(m - j) * sizeof *s->p);
    s->t[j] = t[i];
    memcpy(s->p[j], p[i], sizeof s->p[0]);
    m++;
  }
  s->n = m;
  return s;
}

/* The segment [t_i, t_i+1] holding t, for t inside [t_0, t_n-1]. */
static int segment(const vspline *s, double t) {
  int lo = 0, hi = s->n - 1;
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (s->t[mid] <= t)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

/* The natural spline's second derivatives: the tridiagonal system of
 * continuous slopes at the inner points, with none at the two ends,
 * solved by elimination (Thomas's algorithm), each component apart. */
static void natural_m2(arena *mem, vspline *s) {
  int n = s->n;
  s->m2 = arena_zalloc(mem, (size_t)n * sizeof *s->m2);
  double *diag = malloc((size_t)n * sizeof *diag);
  double *rhs = malloc((size_t)n * 5 * sizeof *rhs);
  for (int c = 0; c < 5; c++) {
    diag[0] = 1;
    rhs[0] = 0;
    for (int i = 1; i < n - 1; i++) {
      double h0 = s->t[i] - s->t[i - 1], h1 = s->t[i + 1] - s->t[i];
      double r = 6 * ((s->p[i + 1][c] - s->p[i][c]) / h1 -
                      (s->p[i][c] - s->p[i - 1][c]) / h0);
      /* the row h0 M_i-1 + 2 (h0 + h1) M_i + h1 M_i+1 = r, less h0 / the
         pivot above times the row above (whose right neighbour is h0) */
      double above_c = i == 1 ? 0 : h0; /* row i-1's coefficient of M_i */
      double w = i == 1 ? 0 : h0 / diag[i - 1];
      diag[i] = 2 * (h0 + h1) - w * above_c;
      rhs[i] = r - w * rhs[i - 1];
    }
    s->m2[n - 1][c] = 0;
    for (int i = n - 2; i >= 1; i--) {
      double h1 = s->t[i + 1] - s->t[i];
      double right = i == n - 2 ? 0 : h1;
      s->m2[i][c] = (rhs[i] - right * s->m2[i + 1][c]) / diag[i];
    }
    s->m2[0][c] = 0;
  }
  free(diag);
  free(rhs);
}

/* The parabola through points a, a+1, a+2 at t (Lagrange's form). */
static double parabola(const vspline *s, int a, int c, double t) {
  const double *x = &s->t[a];
  double l0 = (t - x[1]) * (t - x[2]) / ((x[0] - x[1]) * (x[0] - x[2]));
  double l1 = (t - x[0]) * (t - x[2]) / ((x[1] - x[0]) * (x[1] - x[2]));
  double l2 = (t - x[0]) * (t - x[1]) / ((x[2] - x[0]) * (x[2] - x[1]));
  return l0 * s->p[a][c] + l1 * s->p[a + 1][c] + l2 * s->p[a + 2][c];
}

/* cubic_spline's tangent at inner point i: the mean of its sides'
 * slopes. */
static double tangent(const vspline *s, int i, int c) {
  return ((s->p[i][c] - s->p[i - 1][c]) / (s->t[i] - s->t[i - 1]) +
          (s->p[i + 1][c] - s->p[i][c]) / (s->t[i + 1] - s->t[i])) /
         2;
}

void vspline_eval(arena *mem, const vspline *cs, vspline_kind kind, double t,
                  double out[5]) {
  vspline *s = (vspline *)cs; /* only m2 is filled in, once */
  memset(out, 0, 5 * sizeof *out);
  int n = s->n;
  if (n == 0) return;
  /* where the kind is defined: cubic_spline from the second point to the
     last but one (given four points at least) */
  int first = 0, last = n - 1;
  if (kind == VSPLINE_CUBIC && n >= 4) first = 1, last = n - 2;
  if (kind == VSPLINE_QUADRATIC && n < 3) kind = VSPLINE_LINEAR;
  if (kind == VSPLINE_CUBIC && n < 4) kind = VSPLINE_LINEAR;
  if (t <= s->t[first] || n == 1) {
    memcpy(out, s->p[first], 5 * sizeof *out);
    return;
  }
  if (t >= s->t[last]) {
    memcpy(out, s->p[last], 5 * sizeof *out);
    return;
  }
  int i = segment(s, t);
  double h = s->t[i + 1] - s->t[i], u = (t - s->t[i]) / h;
  if (kind == VSPLINE_NATURAL && !s->m2) natural_m2(mem, s);
  for (int c = 0; c < 5; c++) {
    const double p0 = s->p[i][c], p1 = s->p[i + 1][c];
    switch (kind) {
    case VSPLINE_LINEAR: out[c] = p0 + u * (p1 - p0); break;
    case VSPLINE_QUADRATIC:
      out[c] = parabola(s, i > 0 ? i - 1 : 0, c, t);
      break;
    case VSPLINE_CUBIC: {
      double m0 = tangent(s, i, c) * h, m1 = tangent(s, i + 1, c) * h;
      double u2 = u * u, u3 = u2 * u;
      out[c] = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 +
               (3 * u2 - 2 * u3) * p1 + (u3 - u2) * m1;
      break;
    }
    case VSPLINE_NATURAL: {
      /* the segment's cubic in powers of t - t_i */
      double m0 = s->m2[i][c], m1 = s->m2[i + 1][c], dt = t - s->t[i];
      double c1 = (p1 - p0) / h - h * (2 * m0 + m1) / 6, c2 = m0 / 2,
             c3 = (m1 - m0) / (6 * h);
      out[c] = ((c3 * dt + c2) * dt + c1) * dt + p0;
      break;
    }
    }
  }
}
