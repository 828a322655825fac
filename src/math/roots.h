/* Polynomial root solvers shared by every shape.
 *
 * Polynomials of degree n are given by their n + 1 coefficients from the
 * highest power down, as POV-Ray writes them:
 *     c[0] t^n + c[1] t^(n-1) + ... + c[n-1] t + c[n]
 * Every solver returns the number of real roots it wrote to t[], in
 * ascending order. */
#ifndef SCRY_MATH_ROOTS_H
#define SCRY_MATH_ROOTS_H

#include <stdbool.h>

/* POV-Ray's poly object goes up to order 35. */
#define ROOTS_MAX_DEGREE 35

/* Real roots of a t^2 + b t + c = 0; returns how many (0, 1 for a double
 * root or a linear equation, or 2).  Uses the form that never subtracts
 * nearly equal numbers: q = -(b + sign(b) sqrt(D))/2, roots q/a and c/q. */
int roots_quadratic(double a, double b, double c, double t[2]);

/* All three below: a zero leading coefficient (or one so small that
 * dividing by it overflows) lowers the degree; a pair of complex roots
 * that rounding moved off the real axis (|p| at its real part within 64
 * ulps of the terms: a ray tangent to the surface) comes out as a double
 * root, once; a double root can also come out as two close roots. */

/* Closed-form cubic (trigonometric when there are three real roots): the
 * root of largest magnitude, polished by Newton's method, is divided out
 * and the other two come from the quotient; all polished on the cubic. */
int roots_cubic(const double c[4], double t[3]);

/* Closed-form quartic: Ferrari's method (resolvent cubic) for the root
 * of largest magnitude, polished by Newton's method and divided out, the
 * others from the cubic quotient (roots_cubic); every root then polished
 * by Newton's method on the original polynomial. */
int roots_quartic(const double c[5], double t[4]);
/* Ferrari's method alone, no polishing (for the accuracy/time
 * comparison: it loses small roots next to large ones). */
int roots_quartic_unpolished(const double c[5], double t[4]);

/* Every real root in [lo, hi] (which may be -HUGE_VAL and HUGE_VAL) of a
 * polynomial of any degree up to ROOTS_MAX_DEGREE, by a Sturm sequence
 * (of the square-free part when there are multiple roots), bisection on
 * the root counts and a safeguarded fast refinement (Illinois).  Zero
 * leading coefficients lower the degree; the zero polynomial, and degrees
 * above ROOTS_MAX_DEGREE, have no roots. */
int roots_sturm(const double *c, int degree, double lo, double hi, double *t);

/* How a shape wants its polynomial solved. */
typedef enum roots_method {
  ROOTS_AUTO,   /* POV-Ray's choice: closed form up to degree 4 unless the
                   coefficients are badly scaled, Sturm above */
  ROOTS_CLOSED, /* closed form up to degree 4 whatever the scaling */
  ROOTS_STURM,  /* Sturm from degree 4 (POV-Ray's sturm keyword; POV-Ray
                   solves quadratics and cubics in closed form anyway) */
} roots_method;

/* Solves the polynomial the way POV-Ray's Solve_Polynomial does
 * (POVRAY-PARITY.md, shapes): leading coefficients below
 * ROOTS_LEADING_ZERO in absolute value (not relative to the others) are
 * dropped; quadratic and cubic in closed form; quartic in closed form
 * unless method is ROOTS_STURM or (ROOTS_AUTO) the non-zero coefficients
 * span more than ROOTS_QUARTIC_SPAN (largest / smallest |c_i|); higher
 * degrees by Sturm sequences over [0, ROOTS_MAX_DISTANCE].  Only roots in
 * [lo, hi] are returned, ascending: Sturm searches [max(lo, 0), min(hi,
 * ROOTS_MAX_DISTANCE)].  (POV-Ray also zeroes the coefficients of a
 * badly scaled quartic that are 1e12 times smaller than the largest
 * before its Sturm sequence; that loss of accuracy is not copied.) */
int roots_solve(const double *c, int degree, roots_method method, double lo,
                double hi, double *t);

/* POV-Ray's own constants for the choices above. */
#define ROOTS_LEADING_ZERO 1e-10
#define ROOTS_QUARTIC_SPAN 1e12
#define ROOTS_MAX_DISTANCE 1e7

/* The root at the ray's origin: when c[n-1] != 0 and |c[n] / c[n-1]| <
 * epsilon the polynomial has a root within about epsilon of t = 0, which
 * is the surface the ray starts on; dividing it out (c[n] := 0, degree -
 * 1: c[0..n-1] is then the polynomial left) removes it before solving.
 * Returns whether it did.  POV-Ray does this with epsilon 1e-4 for the
 * torus and poly shapes, and that is what keeps them free of acne. */
bool roots_remove_origin_root(double *c, int *degree, double epsilon);

#endif
