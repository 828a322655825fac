/* Polynomial root solvers: closed forms up to degree 4 (each polished by
 * Newton's method on the original polynomial) and Sturm sequences for any
 * degree, with POV-Ray 3.7's choice between them in roots_solve. */
#include "math/roots.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

/* Newton steps allowed per root when polishing.  A closed-form root is
 * usually right to a few digits short of full precision and Newton doubles
 * the digits per step, so 2 or 3 steps are the rule; the limit only stops
 * a root of even multiplicity (where Newton converges linearly) from
 * spending long on digits rounding will not keep. */
#define ROOTS_POLISH_STEPS 8

/* A complex pair whose real part x has |p(x)| below this fraction of
 * sum |c_i| |x|^(n-i) (the size of the terms, so: a root of a polynomial
 * that differs from this one in the last few bits) is taken as a double
 * real root.  Without it a double root (a ray tangent to the surface) is
 * lost whenever rounding moves it a hair off the real axis, which it does
 * about half the time.  64 ulps is ten times the rounding of evaluating a
 * quartic by Horner's rule, so a true double root always passes and a
 * pair further than about 1e-7 (relative) from the axis never does. */
#define ROOTS_PAIR_RESIDUAL (64 * DBL_EPSILON)

/* Sturm's sequence ends at the gcd of p and p' when p has a multiple
 * root, the next remainder being zero; computed, it is rounding noise,
 * which the cancellations before can make large (1e-13 of the terms by
 * degree 6, 1e-7 by degree 8, in long double).  Taken for a true
 * remainder, its random signs would corrupt the counts over the whole
 * interval.  So a remainder below STURM_SUSPECT of the magnitudes that
 * cancelled to make it is tested.  The real roots of the divisor (of
 * degree 4 at most: the closed forms find them) must be multiple roots of
 * p: moved to the critical points of p next to them (by no more than
 * STURM_GCD_MOVE, relative to max(1, |root|): the divisor's roots are
 * within 1e-4 even by degree 8, and one that is not a double root would
 * otherwise reach the critical point of another), p and its derivatives
 * up to the root's multiplicity in the divisor vanish there to rounding
 * (ROOTS_PAIR_RESIDUAL: p' too, or a simple root of p would pass; p'' at
 * a double root of the divisor, which must be a triple root of p), the
 * test the closed forms make, which no pair of distinct roots further
 * apart than about 1e-7 (relative) passes, however inaccurate the
 * divisor.  When that leaves roots unchecked (complex ones, a divisor of
 * degree 5 or more, a triple root of the divisor that its closed form
 * found as a double one), the divisor must divide both p and p' to within
 * STURM_GCD, relative to the magnitudes in those divisions
 * (STURM_GCD_UNCHECKED when the real roots did not all pass): a
 * near-multiple root may pass, the counts are then those of p divided by
 * a near factor, and the refinement, on p itself, looks for the sign
 * changes of p around it.  A remainder that is not zero has its leading
 * coefficients below STURM_LEAST_ERROR of their magnitudes (the precision
 * of the data) taken as zeros. */
#define STURM_SUSPECT       1e-4
#define STURM_GCD           1e-8
#define STURM_GCD_UNCHECKED 1e-10
#define STURM_GCD_MOVE      1e-3
#define STURM_LEAST_ERROR   DBL_EPSILON

/* Bisection and refinement steps allowed on one interval.  Halving the
 * widest finite interval reaches adjacent doubles in about 2100 steps, so
 * the limit is never what stops a correct run; it guards against a NaN
 * coefficient turning a loop endless. */
#define STURM_MAX_STEPS 2200

/* Illinois steps between checks that the bracket has at least halved;
 * when it has not, the next step is a bisection.  Without the check a
 * function that is flat over most of the bracket (a high degree
 * polynomial on a wide interval) makes regula falsi crawl. */
#define STURM_HALVING_PERIOD 4

/* Where Sturm's isolation splits an interval, as a fraction of it: not
 * 1/2, whose split points are the short binary fractions that exact
 * multiple roots tend to be (0, 1.5, -4.25): the counts come from the
 * square-free part, whose copy of a multiple root rounding has moved a
 * hair, and a split between the two loses the root. */
#define STURM_SPLIT 0.4714045207910317

/* Points sturm_scan samples (see there): enough to separate the pairs of
 * roots an isolating interval can hide, cheap next to the isolation. */
#define STURM_SCAN 32

/* 2 pi / 3, for the trigonometric cubic (M_PI is not C11). */
#define ROOTS_TWO_PI_3 2.09439510239319549230842892219

/* Polynomial arithmetic ------------------------------------------------ */

/* p(x) by Horner's rule; *dp := p'(x) when wanted. */
static double poly_eval(const double *c, int n, double x, double *dp) {
  double p = c[0], d = 0;
  for (int i = 1; i <= n; i++) {
    d = d * x + p;
    p = p * x + c[i];
  }
  if (dp) *dp = d;
  return p;
}

/* sum |c_i| |x|^(n-i): the size of the terms, against which |p(x)| is
 * small at a root computed in floating point. */
static double poly_size(const double *c, int n, double x) {
  double s = fabs(c[0]), ax = fabs(x);
  for (int i = 1; i <= n; i++) s = s * ax + fabs(c[i]);
  return s;
}

static void sort_roots(double *t, int n) {
  for (int i = 1; i < n; i++) {
    double v = t[i];
    int j = i;
    for (; j > 0 && t[j - 1] > v; j--) t[j] = t[j - 1];
    t[j] = v;
  }
}

/* Whether |p(x)| = |v| is within the rounding of Horner's rule,
 * n eps sum |c_i| |x|^(n-i) (Higham, Accuracy and Stability of Numerical
 * Algorithms, 5.1): x is then a root as far as the arithmetic can tell,
 * and a Newton step from it divides noise by noise, which can throw it
 * onto another root. */
static bool within_rounding(const double *c, int n, double x, double v) {
  return fabs(v) <= n * DBL_EPSILON * poly_size(c, n, x);
}

/* Newton's method on the original polynomial, from a closed-form root.
 * It stops when the correction stops shrinking (rounding has taken over)
 * or p(x) is within rounding of zero, and never takes a step that raises
 * |p| (a step out of the root's basin). */
static double newton_polish(const double *c, int n, double x) {
  double d, f = poly_eval(c, n, x, &d), last = HUGE_VAL;
  for (int i = 0; i < ROOTS_POLISH_STEPS && d != 0; i++) {
    if (within_rounding(c, n, x, f)) break;
    double step = f / d;
    if (!(fabs(step) < last)) break;
    double d1, f1 = poly_eval(c, n, x - step, &d1);
    if (!(fabs(f1) < fabs(f))) break;
    x -= step, f = f1, d = d1, last = fabs(step);
  }
  return x;
}

/* Taylor coefficients m and m + 1 of p at x (p^(m)(x) / m! and the
 * next), and the sum of the magnitudes of the terms of the first, by
 * repeated synthetic division. */
static double taylor(const double *c, int n, double x, int m, double *next,
                     double *size) {
  double b[ROOTS_MAX_DEGREE + 1], a[ROOTS_MAX_DEGREE + 1], ax = fabs(x);
  *next = 0;
  for (int i = 0; i <= n; i++) b[i] = c[i], a[i] = fabs(c[i]);
  for (int k = 0; k <= m + 1 && k <= n; k++) {
    for (int i = 1; i <= n - k; i++)
      b[i] += x * b[i - 1], a[i] += ax * a[i - 1];
    if (k == m) *size = a[n - k];
  }
  if (m + 1 <= n) *next = b[n - m - 1];
  return m <= n ? b[n - m] : 0;
}

/* Newton's method on p^(m) (a root of p of multiplicity m + 1 is a simple
 * root of p^(m)), with the same safeguards as newton_polish; m = 1 finds
 * the critical point next to a double root. */
static double derivative_root(const double *c, int n, double x, int m) {
  double next, size, last = HUGE_VAL;
  double v = taylor(c, n, x, m, &next, &size);
  for (int i = 0; i < ROOTS_POLISH_STEPS && next != 0; i++) {
    if (fabs(v) <= n * DBL_EPSILON * size) break;
    double step = v / ((m + 1) * next), next1, size1;
    if (!(fabs(step) < last)) break;
    double v1 = taylor(c, n, x - step, m, &next1, &size1);
    if (!(fabs(v1) < fabs(v))) break;
    x -= step, v = v1, next = next1, size = size1, last = fabs(step);
  }
  return x;
}

static double critical_point(const double *c, int n, double x) {
  return derivative_root(c, n, x, 1);
}

/* Whether p vanishes at x to within ROOTS_PAIR_RESIDUAL. */
static bool vanishes(const double *c, int n, double x) {
  double p = poly_eval(c, n, x, NULL);
  return fabs(p) <= ROOTS_PAIR_RESIDUAL * poly_size(c, n, x);
}

/* Whether the real part x of a complex pair is a double root that
 * rounding pushed off the axis (see ROOTS_PAIR_RESIDUAL); *x is first
 * moved to the nearby critical point of p when polish is set. */
static bool pair_is_double_root(const double *c, int n, double *x,
                                bool polish) {
  if (polish) *x = critical_point(c, n, *x);
  return vanishes(c, n, *x);
}

/* Quadratic ------------------------------------------------------------ */

int roots_quadratic(double a, double b, double c, double t[2]) {
  if (a == 0) {
    if (b == 0) return 0;
    t[0] = -c / b;
    return 1;
  }
  double disc = b * b - 4 * a * c;
  if (disc < 0) return 0;
  if (disc == 0) {
    t[0] = -b / (2 * a);
    return 1;
  }
  double q = -0.5 * (b + copysign(sqrt(disc), b));
  double r1 = q / a;
  double r2 = q != 0 ? c / q : -r1;
  if (r1 > r2) {
    double tmp = r1;
    r1 = r2;
    r2 = tmp;
  }
  t[0] = r1;
  t[1] = r2;
  return 2;
}

/* Shared by the cubic and the quartic ---------------------------------- */

/* Whether c[0] vanishes, or is so small next to the others that dividing
 * by it overflows: the polynomial is then of lower degree (a root beyond
 * the range of doubles is lost, which no ray tracer will miss). */
static bool leading_vanishes(const double *c, int n) {
  if (c[0] == 0) return true;
  for (int i = 1; i <= n; i++)
    if (!isfinite(c[i] / c[0])) return true;
  return false;
}

/* Divides c[0] t^n + ... + c[n] by (t - r) into q[0..n-1], n <= 4, by
 * composite deflation (Peters & Wilkinson 1971): each coefficient of the
 * quotient is taken from the forward recurrence q_j = c_j + r q_(j-1) or
 * the backward one q_(j-1) = (q_j - c_j) / r, q_(n-1) = -c_n / r,
 * whichever adds up smaller magnitudes (so rounds less).  Dividing out
 * the largest root, forward deflation alone would bury the small roots
 * under its rounding; backward deflation alone does the same to large
 * roots when a smaller one is divided out. */
static void deflate(const double *c, int n, double r, double *q) {
  double f[4], mf[4], g[4], mg[4];
  f[0] = c[0], mf[0] = fabs(c[0]);
  for (int j = 1; j < n; j++) {
    f[j] = c[j] + r * f[j - 1];
    mf[j] = fabs(c[j]) + fabs(r) * mf[j - 1];
  }
  for (int j = 0; j < n; j++) q[j] = f[j];
  if (r == 0) return;
  g[n - 1] = -c[n] / r, mg[n - 1] = fabs(g[n - 1]);
  for (int j = n - 1; j > 0; j--) {
    g[j - 1] = (g[j] - c[j]) / r;
    mg[j - 1] = (mg[j] + fabs(c[j])) / fabs(r);
  }
  for (int j = 1; j < n; j++)
    if (mg[j] < mf[j]) q[j] = g[j];
}

/* Real roots of A x^2 + B x + C, plus shift, by the stable quadratic; a
 * complex pair is kept as a double root of the polynomial c of degree n
 * when it is one that rounding moved off the axis (polish: after moving
 * it to the critical point of c). */
static int quadratic_factor(const double *c, int n, double A, double B,
                            double C, double shift, bool polish, double *t) {
  double D = B * B - 4 * A * C;
  if (D < 0) {
    t[0] = -0.5 * B / A + shift;
    return pair_is_double_root(c, n, &t[0], polish);
  }
  double h = -0.5 * (B + copysign(sqrt(D), B));
  t[0] = h / A + shift;
  t[1] = (h != 0 ? C / h : -0.5 * B / A) + shift;
  return 2;
}

/* The real root of largest magnitude among t[0..n-1]. */
static double largest(const double *t, int n) {
  double r = t[0];
  for (int i = 1; i < n; i++)
    if (fabs(t[i]) > fabs(r)) r = t[i];
  return r;
}

/* Cubic ---------------------------------------------------------------- */

/* Real roots of the monic cubic t^3 + a t^2 + b t + d, unpolished, after
 * Numerical Recipes 5.6: with Q = (a^2 - 3b)/9 and R = (2a^3 - 9ab +
 * 27d)/54, three real roots when R^2 < Q^3 (Viete's trigonometric form),
 * else one (Cardano's, with the sign that adds magnitudes).  Q^3 is never
 * formed (it overflows for roots beyond 1e51): Q^(3/2) and hypot stand
 * in. */
static int cubic_monic(double a, double b, double d, double t[3]) {
  double a3 = a / 3, Q = (a * a - 3 * b) / 9;
  double R = (a * (2 * a * a - 9 * b) + 27 * d) / 54;
  double q32 = Q > 0 ? Q * sqrt(Q) : 0, S;
  /* Step 1: three real roots, -2 sqrt(Q) cos((theta + 2 pi k) / 3) - a/3 */
  if (Q > 0 && fabs(R) < q32) {
    double theta = acos(R / q32), m = -2 * sqrt(Q);
    t[0] = m * cos(theta / 3) - a3;
    t[1] = m * cos(theta / 3 + ROOTS_TWO_PI_3) - a3;
    t[2] = m * cos(theta / 3 - ROOTS_TWO_PI_3) - a3;
    return 3;
  }
  /* Step 2: one real root A + B - a/3, with S = sqrt(R^2 - Q^3) */
  if (Q > 0)
    S = sqrt(fabs(R) - q32) * sqrt(fabs(R) + q32);
  else
    S = hypot(R, -Q * sqrt(-Q));
  double A = -copysign(cbrt(fabs(R) + S), R), B = A != 0 ? Q / A : 0;
  t[0] = A + B - a3;
  return 1;
}

/* roots_cubic, with the near-real pairs checked (and the roots polished
 * at last) on the polynomial pc of degree pn that c is a factor of: the
 * quotient of a quartic by one of its roots has the rounding of the
 * division, enough to move a near-double root of the quartic off the
 * axis, and of the quartic the pair is a double root. */
static int cubic_of(const double c[4], const double *pc, int pn, double t[3]) {
  if (leading_vanishes(c, 3)) return roots_quadratic(c[1], c[2], c[3], t);
  /* Step 1: the closed form's real root of largest magnitude (it keeps
   * its relative accuracy; the others may not: they come out of the
   * shift by -a/3, which buries small roots under a large one's
   * rounding), polished by Newton's method */
  int n = cubic_monic(c[1] / c[0], c[2] / c[0], c[3] / c[0], t);
  double r = newton_polish(c, 3, largest(t, n)), q[3];
  /* Step 2: the other two from the quotient by (t - r), which has them
   * to full relative accuracy */
  deflate(c, 3, r, q);
  n = 1 + quadratic_factor(pc, pn, q[0], q[1], q[2], 0, true, t + 1);
  /* Step 3: Newton polishing of those on the original coefficients */
  t[0] = r;
  for (int i = 1; i < n; i++) t[i] = newton_polish(pc, pn, t[i]);
  sort_roots(t, n);
  return n;
}

int roots_cubic(const double c[4], double t[3]) {
  return cubic_of(c, c, 3, t);
}

/* Quartic -------------------------------------------------------------- */

/* The largest root z of Ferrari's resolvent z^3 + 2p z^2 + (p^2 - 4r) z
 * - q^2 of the depressed quartic x^4 + p x^2 + q x + r: z = (x1 + x2)^2
 * for one pairing of the roots, so z >= 0, and the largest is the one
 * that factors the quartic into two real quadratics.  It is polished by
 * Newton's method: an error in z spreads to all four roots. */
static double resolvent_root(double p, double q, double r) {
  double rc[4] = {1, 2 * p, p * p - 4 * r, -q * q}, z[3];
  int n = cubic_monic(rc[1], rc[2], rc[3], z);
  double best = z[0];
  for (int i = 1; i < n; i++) best = fmax(best, z[i]);
  return fmax(newton_polish(rc, 3, best), 0);
}

/* Ferrari's factorisation x^4 + p x^2 + q x + r = (x^2 - s x + y - w) *
 * (x^2 + s x + y + w) with s^2 = z, y = (z + p)/2, w^2 = y^2 - r and
 * 2 s w = -q.  Of s and w, the one with the smaller relative error is
 * computed directly and the other from 2 s w = -q: sqrt(z) is poor when z
 * is tiny next to p and y (cancellation in the resolvent), sqrt(y^2 - r)
 * when w is.  The constant terms b[0] b[1] = r are formed as the larger by
 * addition and the smaller by division, like the stable quadratic. */
static void ferrari_factors(double p, double q, double r, double z,
                            double s_out[2], double b[2]) {
  double y = 0.5 * (z + p), w2 = y * y - r, s = sqrt(z), w;
  if (z > 0 && (w2 <= 0 || (fabs(p) + fabs(y)) * w2 <= (y * y + fabs(r)) * z))
    w = -q / (2 * s);
  else {
    w = copysign(sqrt(fmax(w2, 0)), -q);
    s = w != 0 ? fabs(q) / (2 * fabs(w)) : 0;
  }
  int big = (y >= 0) == (w >= 0); /* y + w is the larger in magnitude */
  b[big] = big ? y + w : y - w;
  b[!big] = b[big] != 0 ? r / b[big] : 0;
  s_out[0] = -s, s_out[1] = s;
}

/* Ferrari's method on c[0] t^4 + ... + c[4] with c[0] != 0; roots
 * unsorted and unpolished (but for near-real pairs when polish is set). */
static int ferrari(const double c[5], bool polish, double t[4]) {
  /* Step 1: depress, t = x - a/4: x^4 + p x^2 + q x + r */
  double a = c[1] / c[0], b = c[2] / c[0], cc = c[3] / c[0], d = c[4] / c[0];
  double a2 = a * a, p = b - 0.375 * a2;
  double q = cc + a * (0.125 * a2 - 0.5 * b);
  double r = d + a * (-0.25 * cc + a * (0.0625 * b - 0.01171875 * a2));
  /* Step 2: the resolvent cubic's largest root, then the factors */
  double s[2], beta[2];
  ferrari_factors(p, q, r, resolvent_root(p, q, r), s, beta);
  /* Step 3: the roots of both quadratic factors, shifted back */
  int n = quadratic_factor(c, 4, 1, s[0], beta[0], -0.25 * a, polish, t);
  return n + quadratic_factor(c, 4, 1, s[1], beta[1], -0.25 * a, polish, t + n);
}

int roots_quartic(const double c[5], double t[4]) {
  if (leading_vanishes(c, 4)) return roots_cubic(c + 1, t);
  /* Step 1: Ferrari's method, for its real root of largest magnitude,
   * polished by Newton's method */
  int n = ferrari(c, true, t);
  if (n == 0) return 0;
  double r = newton_polish(c, 4, largest(t, n)), q[4];
  /* Step 2: the others from the quotient by (t - r), solved as a cubic:
   * Ferrari's own are poor when the roots differ in size (the shift by
   * -a/4 buries the small ones; the two smallest can even come out as a
   * complex pair) */
  deflate(c, 4, r, q);
  n = 1 + cubic_of(q, c, 4, t + 1);
  /* Step 3: Newton polishing of those on the original coefficients */
  t[0] = r;
  for (int i = 1; i < n; i++) t[i] = newton_polish(c, 4, t[i]);
  sort_roots(t, n);
  return n;
}

int roots_quartic_unpolished(const double c[5], double t[4]) {
  if (leading_vanishes(c, 4)) return roots_cubic(c + 1, t);
  int n = ferrari(c, false, t);
  sort_roots(t, n);
  return n;
}

/* Sturm sequences ------------------------------------------------------ */

typedef struct sturm_poly {
  int deg;
  double c[ROOTS_MAX_DEGREE + 1];
} sturm_poly;

/* The sequence, for the counts, divided by its last element when that is
 * not a constant (p has multiple roots), and the polynomial itself, for
 * the refinement; each scaled by a power of 2. */
typedef struct sturm_seq {
  int count;
  sturm_poly p[ROOTS_MAX_DEGREE + 1], orig;
} sturm_seq;

/* An element of the sequence while it is built, in long double (on x86,
 * 11 more bits: the remainders lose digits to cancellation, and those
 * bits decide the signs of the last ones). */
typedef struct sturm_work {
  int deg;
  long double c[ROOTS_MAX_DEGREE + 1];
} sturm_work;

/* Scales w by a power of 2 (exactly: signs, roots and multiplicities
 * unchanged) that brings its largest |coefficient| into [1/2, 1), so that
 * no element of the sequence overflows or underflows, and stores it in p
 * as doubles, the precision it is evaluated in. */
static void sturm_store(sturm_work *w, sturm_poly *p) {
  long double m = 0;
  int e;
  for (int i = 0; i <= w->deg; i++) m = fmaxl(m, fabsl(w->c[i]));
  frexpl(m, &e);
  p->deg = w->deg;
  for (int i = 0; i <= w->deg; i++) {
    w->c[i] = ldexpl(w->c[i], -e);
    p->c[i] = (double)w->c[i];
  }
}

/* Horner's rule on p at x, or on its reversal at 1/x when |x| > 1, which
 * is p(x) / |x|^deg up to the sign (1 or -1) returned in *sign: the same
 * sign and roots, and no overflow however large x is (or infinite).  *m
 * := the same sum of |terms|. */
static double sturm_horner(const sturm_poly *p, double x, double *sign,
                           double *m) {
  int n = p->deg;
  double v, s;
  if (fabs(x) <= 1) {
    v = p->c[0], s = fabs(v), *sign = 1;
    for (int i = 1; i <= n; i++)
      v = v * x + p->c[i], s = s * fabs(x) + fabs(p->c[i]);
  } else {
    double u = 1 / x;
    v = p->c[n], s = fabs(v), *sign = (n % 2 && x < 0) ? -1 : 1;
    for (int i = n - 1; i >= 0; i--)
      v = v * u + p->c[i], s = s * fabs(u) + fabs(p->c[i]);
  }
  *m = s;
  return v;
}

/* p(x), scaled as sturm_horner says (the same sums, without |terms|:
 * this is what the counts spend their time in). */
static double sturm_eval(const sturm_poly *p, double x) {
  int n = p->deg;
  if (fabs(x) <= 1) return poly_eval(p->c, n, x, NULL);
  double u = 1 / x, v = p->c[n];
  for (int i = n - 1; i >= 0; i--) v = v * u + p->c[i];
  return (n % 2 && x < 0) ? -v : v;
}

/* Whether |p(x)| is at most tol times the sum of its |terms|: with
 * ROOTS_PAIR_RESIDUAL, whether p vanishes at x; with deg DBL_EPSILON (the
 * rounding of Horner's rule), whether its sign there is noise. */
static bool sturm_small(const sturm_poly *p, double x, double tol) {
  double sign, m, v = sturm_horner(p, x, &sign, &m);
  return fabs(v) <= tol * m;
}

/* w := u mod v in place (w[n - m + 1 .. n], n = u->deg, m = v->deg) by
 * long division, with mag[i] the sum of the magnitudes that cancelled
 * into w[i]; returns max |w_i| / max mag_i over the remainder, and in
 * *noisy the same with big_i instead, where a quotient term counts as
 * the magnitudes that made it (one made of cancellation is itself noise,
 * however small it came out). */
static long double sturm_mod(const sturm_work *u, const sturm_work *v,
                             long double *w, long double *mag,
                             long double *noisy) {
  int n = u->deg, m = v->deg;
  long double top = 0, most = 0, mbig = 0, big[ROOTS_MAX_DEGREE + 1];
  for (int i = 0; i <= n; i++) w[i] = u->c[i], mag[i] = big[i] = fabsl(u->c[i]);
  for (int k = 0; k <= n - m; k++) {
    long double quot = w[k] / v->c[0], qbig = big[k] / fabsl(v->c[0]);
    for (int j = 1; j <= m; j++) {
      w[k + j] -= quot * v->c[j];
      mag[k + j] += fabsl(quot * v->c[j]);
      big[k + j] += qbig * fabsl(v->c[j]);
    }
  }
  for (int i = n - m + 1; i <= n; i++) {
    top = fmaxl(top, fabsl(w[i]));
    most = fmaxl(most, mag[i]), mbig = fmaxl(mbig, big[i]);
  }
  *noisy = mbig > 0 ? top / mbig : 0;
  return most > 0 ? top / most : 0;
}

/* Whether v divides u to within tol. */
static bool sturm_divides(const sturm_work *v, const sturm_work *u,
                          long double tol) {
  long double w[ROOTS_MAX_DEGREE + 1], mag[ROOTS_MAX_DEGREE + 1], noisy;
  return u->deg >= v->deg && sturm_mod(u, v, w, mag, &noisy) <= tol;
}

/* Whether x is a root of p (c, n) of multiplicity more than m as far as
 * the arithmetic can tell: the Taylor coefficients of p at x up to order
 * m (by repeated synthetic division) all within ROOTS_PAIR_RESIDUAL of
 * the sums of the magnitudes of their terms. */
static bool multiple_root(const double *c, int n, double x, int m) {
  double b[ROOTS_MAX_DEGREE + 1], a[ROOTS_MAX_DEGREE + 1], ax = fabs(x);
  for (int i = 0; i <= n; i++) b[i] = c[i], a[i] = fabs(c[i]);
  for (int k = 0; k <= m && k <= n; k++) {
    for (int i = 1; i <= n - k; i++)
      b[i] += x * b[i - 1], a[i] += ax * a[i - 1];
    if (fabs(b[n - k]) > ROOTS_PAIR_RESIDUAL * a[n - k]) return false;
  }
  return true;
}

/* The real roots of v (of degree 4 at most, by the closed forms; a pair
 * that rounding moved off the axis is a double root), grouped where they
 * meet into t with their multiplicities m in v, each then moved to the
 * nearby root of p^(m) (simple there if it is a root of p of multiplicity
 * m + 1, as it must be); returns the number of groups, or -1 when one
 * moved further than STURM_GCD_MOVE. */
static int sturm_critical_roots(const long double *v, int deg, const double *c,
                                int n, double t[4], int mult[4]) {
  double d[5], x[4];
  int k = 0, groups = 0;
  for (int i = 0; i <= deg && deg <= 4; i++) d[i] = (double)v[i];
  if (deg == 1) x[0] = -d[1] / d[0], k = 1;
  if (deg == 2) {
    double disc = d[1] * d[1] - 4 * d[0] * d[2];
    k = roots_quadratic(d[0], d[1], d[2], x);
    if (k == 0 &&
        -disc <= ROOTS_PAIR_RESIDUAL * (d[1] * d[1] + fabs(4 * d[0] * d[2])))
      x[0] = -d[1] / (2 * d[0]), k = 1;
    if (k == 1) x[1] = x[0], k = 2;
  }
  if (deg == 3) k = roots_cubic(d, x);
  if (deg == 4) k = roots_quartic(d, x);
  for (int i = 0; i < k; i++) {
    double lim = STURM_GCD_MOVE * fmax(1, fabs(x[i]));
    if (groups > 0 && fabs(x[i] - t[groups - 1]) <= lim)
      mult[groups - 1]++;
    else
      t[groups] = x[i], mult[groups++] = 1;
  }
  for (int i = 0; i < groups; i++) {
    double y = derivative_root(c, n, t[i], mult[i]);
    if (!(fabs(y - t[i]) <= STURM_GCD_MOVE * fmax(1, fabs(t[i])))) return -1;
    t[i] = y;
  }
  return groups;
}

/* Whether v is the gcd of p and p' (see STURM_SUSPECT): pp holds p and
 * p', c and n p in double. */
static bool sturm_is_gcd(const sturm_work *v, const sturm_work pp[2],
                         const double *c, int n) {
  double t[4];
  int mult[4], found = 0, k = sturm_critical_roots(v->c, v->deg, c, n, t, mult);
  bool checked = k > 0;
  for (int i = 0; i < k; i++) {
    checked = checked && multiple_root(c, n, t[i], mult[i]);
    found += mult[i];
  }
  if (checked && found == v->deg) return true;
  double tol = checked ? STURM_GCD : STURM_GCD_UNCHECKED;
  return sturm_divides(v, &pp[0], tol) && sturm_divides(v, &pp[1], tol);
}

/* r := -(u mod v); false when it is zero (see STURM_SUSPECT), pp being
 * p and p' (c, n: p in double). */
static bool sturm_remainder(const sturm_work *u, const sturm_work *v,
                            const sturm_work pp[2], const double *c, int nc,
                            sturm_work *r) {
  long double w[ROOTS_MAX_DEGREE + 1], mag[ROOTS_MAX_DEGREE + 1];
  int n = u->deg, first = n - v->deg + 1;
  long double size;
  sturm_mod(u, v, w, mag, &size);
  if (size <= STURM_SUSPECT && v->deg > 0 && sturm_is_gcd(v, pp, c, nc))
    return false;
  while (first <= n && fabsl(w[first]) <= STURM_LEAST_ERROR * mag[first])
    first++;
  if (first > n) return false;
  r->deg = n - first;
  for (int i = 0; i <= r->deg; i++) r->c[i] = -w[first + i];
  return true;
}

/* The sequence of c (degree n) into s->p, ending at a constant or at
 * the gcd of c and c' (see STURM_SUSPECT); returns the index of the last
 * element.  Only the last three elements are kept in long double. */
static int sturm_chain(const long double *c, int n, sturm_seq *s) {
  sturm_work w[3], pp[2];
  w[0].deg = n, w[1].deg = n - 1;
  for (int i = 0; i <= n; i++) {
    w[0].c[i] = c[i];
    if (i < n) w[1].c[i] = c[i] * (n - i);
  }
  sturm_store(&w[0], &s->p[0]);
  sturm_store(&w[1], &s->p[1]);
  pp[0] = w[0], pp[1] = w[1];
  int k = 1;
  while (w[k % 3].deg > 0 && sturm_remainder(&w[(k - 1) % 3], &w[k % 3], pp,
                                             s->p[0].c, n, &w[(k + 1) % 3])) {
    k++;
    sturm_store(&w[k % 3], &s->p[k]);
  }
  s->count = k + 1;
  return k;
}

/* q := p / g, g the gcd of p and p' found as the last element v of p's
 * sequence: when v is of degree 4 at most with real roots only, g is
 * rebuilt from them, moved to the critical points of p (v itself is only
 * as accurate as the sequence); the remainder (zero but for rounding) is
 * dropped. */
static void sturm_squarefree(const sturm_seq *s, const sturm_poly *v,
                             sturm_work *q) {
  const sturm_poly *p = &s->p[0];
  long double g[ROOTS_MAX_DEGREE + 1] = {0}, r[ROOTS_MAX_DEGREE + 1];
  double t[4];
  int mult[4], found = 0, deg = 0;
  for (int i = 0; i <= v->deg; i++) g[i] = v->c[i];
  int k = sturm_critical_roots(g, v->deg, p->c, p->deg, t, mult);
  for (int i = 0; i < k; i++) found += mult[i];
  if (found == v->deg) {
    g[0] = 1;
    for (int i = 0; i < k; i++)
      for (int m = 0; m < mult[i]; m++, deg++) {
        g[deg + 1] = 0;
        for (int j = deg + 1; j > 0; j--) g[j] -= t[i] * g[j - 1];
      }
  }
  q->deg = p->deg - v->deg;
  for (int i = 0; i <= p->deg; i++) r[i] = p->c[i];
  for (int i = 0; i <= q->deg; i++) {
    q->c[i] = r[i] / g[0];
    for (int j = 1; j <= v->deg; j++) r[i + j] -= q->c[i] * g[j];
  }
}

/* Sturm's sequence p, p', -(p mod p'), ... down to a constant or to the
 * last non-zero remainder g, the gcd of p and p' when p has multiple
 * roots.  The count of sign changes still counts distinct roots then, but
 * every element vanishes at a multiple root, and near one (out to about
 * 1e-4 for a quadruple root) all their signs are rounding noise and the
 * counts with them; so the counts come instead from the sequence of the
 * square-free part p / g, whose roots are all simple.  (Dividing the
 * elements by g instead spreads the error of g over all their signs.) */
static void sturm_build(const double *c, int n, sturm_seq *s) {
  long double w[ROOTS_MAX_DEGREE + 1];
  for (int i = 0; i <= n; i++) w[i] = c[i];
  int k = sturm_chain(w, n, s);
  s->orig = s->p[0];
  if (s->p[k].deg == 0) return;
  sturm_poly v = s->p[k];
  sturm_work q;
  sturm_squarefree(s, &v, &q);
  sturm_chain(q.c, q.deg, s);
}

/* The sign of p just right of x: p(x), or where that is zero the first
 * non-zero Taylor coefficient p^(k)(x)/k!, k >= 1 (by repeated synthetic
 * division, whose own p(x) may be rounding noise where sturm_eval's is
 * zero). */
static double sturm_eval_right(const sturm_poly *p, double x) {
  double v = sturm_eval(p, x), b[ROOTS_MAX_DEGREE + 1];
  if (v != 0) return v;
  for (int i = 0; i <= p->deg; i++) b[i] = p->c[i];
  for (int k = 0; k <= p->deg; k++) {
    for (int i = 1; i <= p->deg - k; i++) b[i] += x * b[i - 1];
    if (k > 0 && b[p->deg - k] != 0) return b[p->deg - k];
  }
  return 0;
}

/* Sign changes of the sequence just right of x, V(x+): V(a+) - V(b+) is
 * the number of distinct roots in (a, b].  Taking the signs at x itself,
 * skipping zeros, would do for any x but a multiple root, where every
 * element vanishes (bisecting [-1, 1] lands on a double root at 0, and
 * the count would lose every root). */
static int sturm_changes(const sturm_seq *s, double x) {
  int changes = 0;
  double last = 0;
  for (int k = 0; k < s->count; k++) {
    double v = sturm_eval_right(&s->p[k], x);
    if (v == 0) continue;
    if (last != 0 && (v < 0) != (last < 0)) changes++;
    last = v;
  }
  return changes;
}

/* The root in [a, b] where p(a) and p(b) have opposite signs: the
 * Illinois variant of regula falsi (Dowell & Jarratt 1971: the retained
 * end's value is halved when the same end is kept twice), kept inside the
 * bracket, with a bisection whenever the bracket has not halved in
 * STURM_HALVING_PERIOD steps.  Ends at adjacent doubles or p(x) = 0. */
static double sturm_illinois(const sturm_poly *p, double a, double b, double fa,
                             double fb) {
  int side = 0;
  double check = b - a;
  for (int i = 1; i <= STURM_MAX_STEPS; i++) {
    double x = a - fa * (b - a) / (fb - fa), mid = 0.5 * a + 0.5 * b;
    bool slow = i % STURM_HALVING_PERIOD == 0 && b - a > 0.5 * check;
    if (i % STURM_HALVING_PERIOD == 0) check = b - a;
    if (slow || !(x > a && x < b)) x = mid;
    if (x <= a || x >= b) break;
    double fx = sturm_eval(p, x);
    if (fx == 0) return x;
    if ((fx < 0) == (fb < 0)) {
      b = x, fb = fx;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = x, fa = fx;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  return fabs(sturm_eval(p, a)) < fabs(sturm_eval(p, b)) ? a : b;
}

/* Output of the isolation: roots found so far, at most `max`. */
typedef struct sturm_out {
  double *t;
  int n, max;
} sturm_out;

static void sturm_emit(sturm_out *out, double x) {
  if (out->n < out->max) out->t[out->n++] = x;
}

static bool opposite(double u, double v) {
  return u != 0 && v != 0 && (u < 0) != (v < 0);
}

/* One bisection of (a, b] on the root count (fa, fb: p at a and b),
 * keeping the part with the root; a sign change of p over the part
 * dropped is a root all the same (the count can be wrong next to a
 * near-multiple root), refined by Illinois.  False when (a, b] is two
 * adjacent doubles. */
static bool sturm_halve(const sturm_seq *s, double *a, double *b, int *va,
                        double *fa, double *fb, sturm_out *out) {
  const sturm_poly *p = &s->orig;
  double mid = *a + STURM_SPLIT * (*b - *a);
  if (mid <= *a || mid >= *b) return false;
  double fm = sturm_eval(p, mid);
  int vm = sturm_changes(s, mid);
  if (*va - vm >= 1) {
    if (opposite(fm, *fb)) sturm_emit(out, sturm_illinois(p, mid, *b, fm, *fb));
    *b = mid, *fb = fm;
  } else {
    if (opposite(*fa, fm)) sturm_emit(out, sturm_illinois(p, *a, mid, *fa, fm));
    *a = mid, *fa = fm, *va = vm;
  }
  return true;
}

/* Sign changes of p at STURM_SCAN points across [a, b], each refined by
 * Illinois: the last resort where the count says a root is and p shows
 * none (roots hidden in pairs, the count off by a near-multiple root). */
static void sturm_scan(const sturm_poly *p, double a, double b,
                       sturm_out *out) {
  double x0 = a, f0 = sturm_eval(p, a);
  for (int i = 1; i <= STURM_SCAN; i++) {
    double x1 = i == STURM_SCAN ? b : a + (b - a) * i / STURM_SCAN;
    double f1 = sturm_eval(p, x1);
    if (opposite(f0, f1)) sturm_emit(out, sturm_illinois(p, x0, x1, f0, f1));
    x0 = x1, f0 = f1;
  }
}

/* The one distinct root in (a, b] when p has the same sign at both ends:
 * of even multiplicity, or a miscount of rounding in a near-degenerate
 * sequence (a complex pair counted as a real root).  Bisection on the
 * count, which, unlike p's sign, changes there, until p changes sign over
 * the part kept (Illinois takes over) or the part is two adjacent
 * doubles; the root is then kept where p is rounding noise (its value
 * within the rounding of Horner's rule: stricter than the closed forms'
 * ROOTS_PAIR_RESIDUAL, since between two close roots that the count took
 * for one, p can be that small) at the nearby critical point. */
static void sturm_even(const sturm_seq *s, double a, double b, int va,
                       double fa, double fb, sturm_out *out) {
  const sturm_poly *p = &s->orig;
  double a0 = a, b0 = b;
  for (int i = 0; i < STURM_MAX_STEPS; i++) {
    if (opposite(fa, fb)) {
      sturm_emit(out, sturm_illinois(p, a, b, fa, fb));
      return;
    }
    if (fb == 0) {
      sturm_emit(out, b);
      return;
    }
    if (!sturm_halve(s, &a, &b, &va, &fa, &fb, out)) break;
  }
  double x = critical_point(p->c, p->deg, b);
  if (!(x >= a0 && x <= b0)) x = b; /* (in a noise zone, p' is noise too) */
  if (sturm_small(p, x, p->deg * DBL_EPSILON))
    sturm_emit(out, x);
  else
    sturm_scan(p, a0, b0, out);
}

/* The single distinct root in (a, b]: first, bisecting on the count, the
 * ends are moved off any noise zone (roots clustered next to an end,
 * where the sign of p is random: a false sign change would draw Illinois
 * away from the root); then Illinois on a sign change of p, else
 * sturm_even. */
static void sturm_refine(const sturm_seq *s, double a, double b, int va,
                         sturm_out *out) {
  const sturm_poly *p = &s->orig;
  double fa = sturm_eval(p, a), fb = sturm_eval(p, b);
  double tol = p->deg * DBL_EPSILON;
  for (int i = 0; i < STURM_MAX_STEPS; i++)
    if (!(sturm_small(p, a, tol) || sturm_small(p, b, tol)) ||
        !sturm_halve(s, &a, &b, &va, &fa, &fb, out))
      break;
  if (fb == 0)
    sturm_emit(out, b);
  else if (opposite(fa, fb))
    sturm_emit(out, sturm_illinois(p, a, b, fa, fb));
  else
    sturm_even(s, a, b, va, fa, fb, out);
}

/* Isolation by bisection on the count of distinct roots (never on the
 * sign of p, which a double root does not change), left part first so
 * the roots come out ascending.  Distinct roots the arithmetic cannot
 * separate (the interval is two adjacent doubles) come out as one, if p
 * is rounding noise there (an inconsistent count can end there too).  An
 * interval that counts no root but over which p changes sign has one all
 * the same (rounding in a near-degenerate sequence): it is refined. */
static void sturm_isolate(const sturm_seq *s, double a, double b, int va,
                          int vb, int depth, sturm_out *out) {
  const sturm_poly *p = &s->orig;
  if (va - vb <= 0) {
    double fa = sturm_eval(p, a), fb = sturm_eval(p, b);
    if (opposite(fa, fb)) sturm_emit(out, sturm_illinois(p, a, b, fa, fb));
    return;
  }
  if (va - vb == 1) {
    sturm_refine(s, a, b, va, out);
    return;
  }
  double mid = a + STURM_SPLIT * (b - a);
  if (mid <= a || mid >= b || depth >= STURM_MAX_STEPS) {
    if (sturm_small(p, mid, p->deg * DBL_EPSILON)) sturm_emit(out, mid);
    return;
  }
  int vm = sturm_changes(s, mid);
  sturm_isolate(s, a, mid, va, vm, depth + 1, out);
  sturm_isolate(s, mid, b, vm, vb, depth + 1, out);
}

/* Copies the n roots found (sorted) to t, at most max of them, as one
 * root wherever the sign of p between two (at a quarter, half and three
 * quarters of the way) is rounding noise: that is the noise zone of a
 * multiple root, in which the counts flicker and can find it more times
 * than its multiplicity; two roots with p clear of zero between them are
 * distinct.  Of merged roots the one where |p| is smallest is kept. */
static int sturm_merge(const sturm_poly *p, const double *found, int n,
                       double *t, int max) {
  int k = 0;
  for (int i = 0; i < n; i++) {
    bool flat = k > 0;
    for (int j = 1; j <= 3 && flat; j++) {
      double x = t[k - 1] + 0.25 * j * (found[i] - t[k - 1]);
      flat = sturm_small(p, x, p->deg * DBL_EPSILON);
    }
    if (flat) {
      if (fabs(sturm_eval(p, found[i])) < fabs(sturm_eval(p, t[k - 1])))
        t[k - 1] = found[i];
    } else if (k < max) {
      t[k++] = found[i];
    }
  }
  return k;
}

/* roots_sturm on a polynomial with c[0] != 0 and c[degree] != 0. */
static int sturm_solve(const double *c, int degree, double lo, double hi,
                       double *t) {
  if (degree == 1) {
    t[0] = -c[1] / c[0];
    return t[0] >= lo && t[0] <= hi;
  }
  /* Step 1: Cauchy's bound, |root| <= 1 + max |c_i / c_0|, narrows the
   * interval (a quarter of DBL_MAX keeps b - a finite) */
  double m = 0;
  for (int i = 1; i <= degree; i++) m = fmax(m, fabs(c[i] / c[0]));
  double bound = fmin(1 + m, DBL_MAX / 4);
  lo = fmax(lo, -bound), hi = fmin(hi, bound);
  if (!(lo <= hi)) return 0;
  /* Step 2: the sequence; the count V(lo) - V(hi) leaves out lo itself */
  sturm_seq s;
  sturm_build(c, degree, &s);
  double found[2 * ROOTS_MAX_DEGREE + 2];
  sturm_out out = {found, 0, 2 * ROOTS_MAX_DEGREE + 2};
  if (sturm_eval(&s.orig, lo) == 0) sturm_emit(&out, lo);
  /* Step 3: isolate and refine every distinct root in (lo, hi] */
  sturm_isolate(&s, lo, hi, sturm_changes(&s, lo), sturm_changes(&s, hi), 0,
                &out);
  sort_roots(found, out.n);
  return sturm_merge(&s.orig, found, out.n, t, degree);
}

int roots_sturm(const double *c, int degree, double lo, double hi, double *t) {
  /* Step 1: exact zero leading coefficients lower the degree; the zero
   * polynomial (every t a root) has none to report */
  while (degree > 0 && c[0] == 0) c++, degree--;
  if (degree <= 0 || degree > ROOTS_MAX_DEGREE || !(lo <= hi)) return 0;
  /* Step 2: exact zero trailing coefficients are a root at 0 (the ray's
   * origin on the surface), divided out and reported once: near 0, |p|
   * is not small next to its terms, which all vanish there too */
  int zeros = 0;
  while (zeros < degree && c[degree - zeros] == 0) zeros++;
  int n = zeros < degree ? sturm_solve(c, degree - zeros, lo, hi, t) : 0;
  if (zeros == 0 || !(lo <= 0 && 0 <= hi)) return n;
  int k = n;
  for (; k > 0 && t[k - 1] > 0; k--) t[k] = t[k - 1];
  t[k] = 0;
  return n + 1;
}

/* POV-Ray's dispatch --------------------------------------------------- */

/* Whether the non-zero |coefficients| of c span more than
 * ROOTS_QUARTIC_SPAN (POV-Ray's difficult_coeffs, which then uses Sturm
 * sequences for the quartic: the closed form loses the small roots). */
static bool badly_scaled(const double *c, int n) {
  double big = 0, small = HUGE_VAL;
  for (int i = 0; i <= n; i++)
    if (c[i] != 0) big = fmax(big, fabs(c[i])), small = fmin(small, fabs(c[i]));
  return big > ROOTS_QUARTIC_SPAN * small;
}

/* Keeps the roots in [lo, hi], in place and in order. */
static int keep_between(double *t, int n, double lo, double hi) {
  int k = 0;
  for (int i = 0; i < n; i++)
    if (t[i] >= lo && t[i] <= hi) t[k++] = t[i];
  return k;
}

int roots_solve(const double *c, int degree, roots_method method, double lo,
                double hi, double *t) {
  if (degree < 0 || degree > ROOTS_MAX_DEGREE) return 0;
  /* Step 1: POV-Ray drops leading coefficients below ROOTS_LEADING_ZERO
   * in absolute value (not relative to the others: a polynomial scaled
   * down by 1e-11 as a whole loses its leading term) */
  while (degree > 0 && fabs(c[0]) < ROOTS_LEADING_ZERO) c++, degree--;
  int n;
  double sturm_lo = fmax(lo, 0), sturm_hi = fmin(hi, ROOTS_MAX_DISTANCE);
  /* Step 2: closed forms up to the quartic, Sturm sequences over [0,
   * ROOTS_MAX_DISTANCE] above it and for badly scaled quartics */
  switch (degree) {
  case 0: return 0;
  case 1: t[0] = -c[1] / c[0], n = 1; break;
  case 2: n = roots_quadratic(c[0], c[1], c[2], t); break;
  case 3: n = roots_cubic(c, t); break;
  case 4:
    if (method == ROOTS_STURM || (method == ROOTS_AUTO && badly_scaled(c, 4)))
      return roots_sturm(c, 4, sturm_lo, sturm_hi, t);
    n = roots_quartic(c, t);
    break;
  default: return roots_sturm(c, degree, sturm_lo, sturm_hi, t);
  }
  return keep_between(t, n, lo, hi);
}

bool roots_remove_origin_root(double *c, int *degree, double epsilon) {
  int n = *degree;
  if (n < 1 || c[n - 1] == 0 || !(fabs(c[n] / c[n - 1]) < epsilon))
    return false;
  /* c[0] t^n + ... + c[n-1] t is t (c[0] t^(n-1) + ... + c[n-1]) */
  c[n] = 0;
  *degree = n - 1;
  return true;
}
