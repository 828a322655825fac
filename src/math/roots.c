#include "math/roots.h"

#include <math.h>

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
