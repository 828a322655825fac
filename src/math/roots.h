/* Polynomial root solvers shared by every shape. */
#ifndef SCRY_MATH_ROOTS_H
#define SCRY_MATH_ROOTS_H

/* Real roots of a t^2 + b t + c = 0 in ascending order; returns how many
 * (0, 1 for a double root or a linear equation, or 2).  Uses the form
 * that never subtracts nearly equal numbers: q = -(b + sign(b) sqrt(D))/2,
 * roots q/a and c/q. */
int roots_quadratic(double a, double b, double c, double t[2]);

#endif
