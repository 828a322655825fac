/* Benchmark of the quartic solvers of src/math/roots.c: the closed form
 * alone (roots_quartic_unpolished), polished (roots_quartic) and Sturm
 * sequences (roots_sturm over the whole line), on ray-torus quartics and
 * on random quartics with four real roots.
 *
 * For each family and solver: nanoseconds per solve (the median of RUNS
 * runs over the whole family), the median and the largest error of a
 * root against a long double reference (relative to max(1, |root|),
 * measured from the ray's own origin), and the number of roots missed
 * (none within MATCH).
 * The reference solves, in long double, the quartic built in long double
 * from the same ray (the random quartics: the same double coefficients)
 * by isolating the roots between the roots of the derivatives (p'' in
 * closed form, then p' and p by bisection on sign changes).  A touching
 * root (the sign does not change: a grazing ray) is one where |p| at a
 * critical point is within TOUCH_ULPS of its terms; those are counted
 * apart, as a ray can miss such a surface by a rounding error either way.
 * torus-far-moved is torus-far with the origin first moved along the ray
 * to the torus' bounding sphere, as POV-Ray's torus does; random-spread
 * has roots of magnitudes from 1e-4 to 1e4.
 *
 *   roots [N [RUNS [SEED [DATA]]]]   the table on stdout; DATA, a file
 *                                    name, gets the numbers for gnuplot */
#define _POSIX_C_SOURCE 199309L
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "math/roots.h"

typedef long double ld;

#define PI 3.14159265358979323846

/* Reference roots are matched by a computed root within this (relative). */
#define MATCH 1e-6
/* A critical point where |p| is within this many double ulps of the sum
 * of its terms is a touching (double) root: the solvers see the
 * coefficients in double, where such a point is a double root (the
 * closed forms accept the same 64 ulps, ROOTS_PAIR_RESIDUAL). */
#define TOUCH_ULPS 64

/* Random numbers: splitmix64. */
static uint64_t rng;
static double uniform(double lo, double hi) {
  uint64_t z = (rng += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  z ^= z >> 31;
  return lo + (hi - lo) * ((z >> 11) * 0x1p-53);
}

typedef struct vec {
  double x, y, z;
} vec;
static vec v_add(vec a, vec b) {
  return (vec){a.x + b.x, a.y + b.y, a.z + b.z};
}
static vec v_scale(vec a, double s) {
  return (vec){a.x * s, a.y * s, a.z * s};
}
static double v_dot(vec a, vec b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
static vec v_unit(vec a) {
  return v_scale(a, 1 / sqrt(v_dot(a, a)));
}
static vec v_random_unit(void) {
  for (;;) {
    vec v = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    double l = v_dot(v, v);
    if (l > 1e-4 && l <= 1) return v_scale(v, 1 / sqrt(l));
  }
}

/* The torus: major radius R, minor radius r, the y axis through the hole. */
static const double R = 1, r = 0.25;

/* The quartic of o + t d (d a unit vector) against the torus, as a ray
 * tracer builds it, in double; and in long double, for the reference. */
#define TORUS_QUARTIC(T, o, d, c)                                              \
  do {                                                                         \
    T ox = (o).x, oy = (o).y, oz = (o).z, dx = (d).x, dy = (d).y, dz = (d).z;  \
    T k = ox * ox + oy * oy + oz * oz + (T)R * R - (T)r * r;                   \
    T b = ox * dx + oy * dy + oz * dz, R2 = (T)R * R;                          \
    (c)[0] = 1;                                                                \
    (c)[1] = 4 * b;                                                            \
    (c)[2] = 2 * k + 4 * b * b - 4 * R2 * (dx * dx + dz * dz);                 \
    (c)[3] = 4 * b * k - 8 * R2 * (ox * dx + oz * dz);                         \
    (c)[4] = k * k - 4 * R2 * (ox * ox + oz * oz);                             \
  } while (0)

/* POV-Ray's remedy for distant rays: the origin moved along the ray to
 * the bounding sphere (radius R + 2r, a margin outside it); returns the
 * distance moved, to add back to the roots. */
static double move_origin(vec *o, vec d) {
  double b = v_dot(*o, d), near = -b - (R + 2 * r);
  if (near <= 0) return 0;
  *o = v_add(*o, v_scale(d, near));
  return near;
}

/* A point on the torus and its outward normal. */
static void torus_point(vec *p, vec *n) {
  double u = uniform(0, 2 * PI), v = uniform(0, 2 * PI);
  vec ring = {cos(u), 0, sin(u)};
  *n = (vec){cos(v) * ring.x, sin(v), cos(v) * ring.z};
  *p = v_add(v_scale(ring, R), v_scale(*n, r));
}

/* Ray families.  hit: from 3 to 6 units away, at a point of the torus
 * (jittered); miss: random rays near the torus, most of which miss;
 * far: from 10,000 units away, at the torus; grazing: along the tangent
 * plane at a point of the torus (a double root, or none, or two close). */
static void ray_hit(vec *o, vec *d) {
  vec p, n;
  torus_point(&p, &n);
  *o = v_scale(v_random_unit(), uniform(3, 6));
  vec jitter = {uniform(-0.05, 0.05), uniform(-0.05, 0.05),
                uniform(-0.05, 0.05)};
  *d = v_unit(v_add(v_add(p, jitter), v_scale(*o, -1)));
}
static void ray_miss(vec *o, vec *d) {
  *o = v_scale(v_random_unit(), uniform(2, 4));
  *d = v_random_unit();
}
static void ray_far(vec *o, vec *d) {
  vec p, n;
  torus_point(&p, &n);
  *o = v_scale(v_random_unit(), 1e4);
  *d = v_unit(v_add(p, v_scale(*o, -1)));
}
static void ray_grazing(vec *o, vec *d) {
  vec p, n, a = v_random_unit();
  torus_point(&p, &n);
  vec t = v_add(a, v_scale(n, -v_dot(a, n))); /* tangent at p */
  *d = v_unit(t);
  *o = v_add(p, v_scale(*d, -uniform(2, 5)));
}

/* Random quartics with four real roots, in [-10, 10] (spread: of both
 * signs and magnitudes from 1e-4 to 1e4), leading coefficient of random
 * size, multiplied out in double. */
static void random_quartic(double c[5], bool spread) {
  c[0] = uniform(0.1, 10) * (uniform(0, 1) < 0.5 ? -1 : 1);
  for (int i = 1; i <= 4; i++) c[i] = 0;
  for (int k = 0; k < 4; k++) {
    double x = spread ? exp(uniform(log(1e-4), log(1e4))) : uniform(-10, 10);
    if (spread && uniform(0, 1) < 0.5) x = -x;
    for (int i = k + 1; i >= 1; i--) c[i] -= x * c[i - 1];
  }
}

/* Reference ----------------------------------------------------------- */

static ld eval(const ld *c, int n, ld x) {
  ld v = c[0];
  for (int i = 1; i <= n; i++) v = v * x + c[i];
  return v;
}
static ld size(const ld *c, int n, ld x) {
  ld v = fabsl(c[0]);
  for (int i = 1; i <= n; i++) v = v * fabsl(x) + fabsl(c[i]);
  return v;
}

/* The root of c (degree n) in [a, b], where c changes sign: bisection,
 * then Newton's method while it improves. */
static ld bracket(const ld *c, int n, ld a, ld b) {
  ld fa = eval(c, n, a);
  for (int i = 0; i < 200; i++) {
    ld m = 0.5L * (a + b);
    if (m <= a || m >= b) break;
    ld fm = eval(c, n, m);
    if ((fm < 0) == (fa < 0))
      a = m, fa = fm;
    else
      b = m;
  }
  return 0.5L * (a + b);
}

/* The real roots of c (degree n <= 4) in (-B, B), ascending, by
 * isolating them between the roots of c' (recursively): one where c
 * changes sign between two of those, or a touching root at one of them
 * (touch[i] set) where c keeps its sign but vanishes to TOUCH_ULPS. */
static int ref_roots(const ld *c, int n, ld B, ld *t, int *touch) {
  if (n == 1) {
    t[0] = -c[1] / c[0], touch[0] = 0;
    return fabsl(t[0]) < B;
  }
  ld d[5], crit[4], pts[6];
  int dt[4], m = 0, k = 0;
  for (int i = 0; i < n; i++) d[i] = c[i] * (n - i);
  int nc = ref_roots(d, n - 1, B, crit, dt);
  pts[m++] = -B;
  for (int i = 0; i < nc; i++) pts[m++] = crit[i];
  pts[m++] = B;
  for (int i = 0; i + 1 < m; i++) {
    ld a = pts[i], b = pts[i + 1], fa = eval(c, n, a), fb = eval(c, n, b);
    if (fa != 0 && fb != 0 && (fa < 0) != (fb < 0))
      t[k] = bracket(c, n, a, b), touch[k++] = 0;
    if (i + 2 >= m) continue; /* b = B */
    ld fn = eval(c, n, pts[i + 2]);
    bool kept = (fa < 0) == (fn < 0);
    if (fb == 0)
      t[k] = b, touch[k++] = kept;
    else if (kept && (fb < 0) == (fa < 0) &&
             fabsl(fb) <= TOUCH_ULPS * DBL_EPSILON * size(c, n, b))
      t[k] = b, touch[k++] = 1;
  }
  return k;
}

/* Solvers ------------------------------------------------------------- */

static int solve_closed(const double *c, double *t) {
  return roots_quartic_unpolished(c, t);
}
static int solve_polished(const double *c, double *t) {
  return roots_quartic(c, t);
}
static int solve_sturm(const double *c, double *t) {
  return roots_sturm(c, 4, -HUGE_VAL, HUGE_VAL, t);
}

static const struct {
  const char *name;
  int (*fn)(const double *c, double *t);
} solvers[] = {
    {"closed", solve_closed},
    {"polished", solve_polished},
    {"sturm", solve_sturm},
};
#define NSOLVERS 3

static const struct {
  const char *name;
  void (*ray)(vec *o, vec *d);
  bool moved; /* origin moved to the bounding sphere first; spread roots */
} families[] = {
    {"torus-hit", ray_hit, false},         {"torus-miss", ray_miss, false},
    {"torus-far", ray_far, false},         {"torus-far-moved", ray_far, true},
    {"torus-grazing", ray_grazing, false}, {"random-4-real", NULL, false},
    {"random-spread", NULL, true},
};
#define NFAMILIES 7

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

typedef struct result {
  double ns, error, *errors; /* errors: of every (not touching) root */
  long nerrors;
  long roots, missed, touching, touching_missed, spurious;
} result;

/* Accuracy of one solver on one polynomial against the reference, the
 * roots taken from the ray's original origin (shift added back). */
static void score(const double *t, int n, const ld *ref, int nref,
                  const int *touch, double shift, result *res) {
  for (int j = 0; j < nref; j++) {
    ld best = HUGE_VALL, x = ref[j] + shift, scale = fmaxl(1, fabsl(x));
    for (int i = 0; i < n; i++)
      best = fminl(best, fabsl(((ld)t[i] + shift) - x) / scale);
    if (touch[j]) {
      res->touching++;
      res->touching_missed += !(best <= MATCH);
      continue;
    }
    res->error = fmax(res->error, (double)best);
    res->errors[res->nerrors++] = (double)best;
    res->missed += !(best <= MATCH);
  }
  for (int i = 0; i < n; i++) {
    ld best = HUGE_VALL, x = (ld)t[i] + shift;
    for (int j = 0; j < nref; j++)
      best = fminl(best, fabsl(x - (ref[j] + shift)) /
                             fmaxl(1, fabsl(ref[j] + shift)));
    res->spurious += !(best <= MATCH);
  }
  res->roots += n;
}

int main(int argc, char **argv) {
  long N = argc > 1 ? atol(argv[1]) : 100000;
  int runs = argc > 2 ? atoi(argv[2]) : 5;
  uint64_t seed = argc > 3 ? strtoull(argv[3], NULL, 0) : 12345;
  double *coef = malloc(sizeof(double) * 5 * N);
  ld *ref = malloc(sizeof(ld) * 4 * N);
  int *nref = malloc(sizeof(int) * N), *touch = malloc(sizeof(int) * 4 * N);
  double *shift = malloc(sizeof(double) * N);
  double *errors = malloc(sizeof(double) * 4 * N);
  FILE *data = argc > 4 ? fopen(argv[4], "w") : NULL;
  printf("quartic solvers, %ld polynomials per family, median of %d runs\n"
         "error: |root - reference| / max(1, |reference|) of the nearest "
         "root, median and largest over the reference roots (touching ones "
         "apart);\nmissed: reference roots "
         "with no root within %.0e of them; touching: grazing double roots "
         "(sign unchanged),\nfound / all; spurious: roots within %.0e of "
         "no reference root\n\n",
         N, runs, MATCH, MATCH);
  printf("%-16s %-9s %9s %10s %10s %7s %11s %9s\n", "family", "solver",
         "ns/solve", "median err", "max error", "missed", "touching",
         "spurious");
  for (int f = 0; f < NFAMILIES; f++) {
    rng = seed + 1000003u * f;
    for (long i = 0; i < N; i++) {
      double *c = coef + 5 * i;
      ld lc[5], B = 1;
      shift[i] = 0;
      if (families[f].ray) {
        vec o, d;
        families[f].ray(&o, &d);
        if (families[f].moved) shift[i] = move_origin(&o, d);
        TORUS_QUARTIC(double, o, d, c);
        TORUS_QUARTIC(ld, o, d, lc);
      } else {
        random_quartic(c, families[f].moved);
        for (int j = 0; j <= 4; j++) lc[j] = c[j];
      }
      for (int j = 1; j <= 4; j++) B = fmaxl(B, 1 + fabsl(lc[j] / lc[0]));
      nref[i] = ref_roots(lc, 4, 2 * B, ref + 4 * i, touch + 4 * i);
    }
    for (int s = 0; s < NSOLVERS; s++) {
      result res = {0};
      res.errors = errors;
      double times[64], out[4];
      volatile double sink = 0;
      for (int run = 0; run < runs && run < 64; run++) {
        double start = now();
        for (long i = 0; i < N; i++) {
          int n = solvers[s].fn(coef + 5 * i, out);
          if (n > 0) sink += out[0];
        }
        times[run] = (now() - start) / N * 1e9;
      }
      qsort(times, runs, sizeof(double), cmp_double);
      res.ns = times[runs / 2];
      for (long i = 0; i < N; i++) {
        int n = solvers[s].fn(coef + 5 * i, out);
        score(out, n, ref + 4 * i, nref[i], touch + 4 * i, shift[i], &res);
      }
      qsort(errors, res.nerrors, sizeof(double), cmp_double);
      double median = res.nerrors ? errors[res.nerrors / 2] : 0;
      char tbuf[32];
      snprintf(tbuf, sizeof tbuf, "%ld/%ld", res.touching - res.touching_missed,
               res.touching);
      printf("%-16s %-9s %9.1f %10.2e %10.2e %7ld %11s %9ld\n",
             families[f].name, solvers[s].name, res.ns, median, res.error,
             res.missed, tbuf, res.spurious);
      /* for the plot: an error of 0 at 1e-17, inf (a root with none
       * near it at all) at 10 */
      if (data)
        fprintf(data, "%s %s %.2f %.3e %ld %.3e\n", families[f].name,
                solvers[s].name, res.ns, fmin(fmax(res.error, 1e-17), 10),
                res.missed, fmax(median, 1e-17));
    }
  }
  if (data) fclose(data);
  free(coef), free(ref), free(nref), free(touch), free(shift), free(errors);
  return 0;
}
