/* Unit tests: the polynomial root solvers of src/math/roots.c.
 *
 * Every random polynomial is built from known roots: real roots r_j and
 * complex pairs, multiplied out in long double (L), then rounded to the
 * double coefficients the solver sees (P).  Each solver is checked
 * against those known roots, in long double, by the rule below.
 *
 * The rule.  A computed root x has backward error |P(x)| / S(x), with
 * S(x) = sum |c_i| |x|^(n-i), evaluated in long double; it must be at most
 * the solver's ETA (a few ulps for the polished solvers: x is then an
 * exact root of a polynomial within ETA of P, coefficient by coefficient).
 * The known real roots are grouped into clusters: each cluster C of m
 * roots around its mean c gets the radius
 *     rad(C) = max |r_j - c| + 2 ((ETA + eps) S(c) / Q(c))^(1/m),
 * Q(c) = |lead| times the distances from c to the roots outside C (the
 * perturbation bound for a root of multiplicity m; eps for the rounding
 * of L to P); clusters start as the groups of equal roots and merge while
 * their intervals overlap.  Then:
 *   - every computed root lies within rad(C) of the mean of some C (no
 *     root is wrong or spurious), so its error relative to max(1, |r|) is
 *     bounded by rad(C) / max(1, |r|);
 *   - a cluster of m roots holds at most m computed roots, a single root
 *     exactly one (none is missed);
 *   - a cluster of m > 1 roots (double, triple, near-double roots) may come
 *     out as any number of roots from 1 to m, and may come out as none only
 *     when rounding L to P can itself make its roots complex: m is even,
 *     P != L, and with ETA = 0 the roots still form a cluster of even size.
 * For Sturm on [lo, hi], clusters whose interval crosses lo or hi need no
 * root, and every root must lie in [lo, hi].
 *
 * The random seed is ROOTS_SEED from the environment (a fixed default
 * otherwise); every failure prints it with the family and the index of
 * the polynomial, which reproduce it. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "math/roots.h"

#define MAXD 8
#define EPS DBL_EPSILON
#define RANDOM_COUNT 100000 /* random polynomials per degree and solver */
#define FAMILY_COUNT 10000  /* polynomials per adversarial family */

typedef long double ld;

/* Random numbers ------------------------------------------------------- */

static uint64_t base_seed = 20240601;
static uint64_t rng;

static uint64_t rng_next(void) { /* splitmix64 */
  uint64_t z = (rng += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}
static double uniform(double lo, double hi) {
  return lo + (hi - lo) * ((rng_next() >> 11) * 0x1p-53);
}
static double log_uniform(double lo, double hi) {
  return exp(uniform(log(lo), log(hi)));
}
static double random_sign(void) {
  return rng_next() & 1 ? 1 : -1;
}
static int random_int(int lo, int hi) {
  return lo + (int)(rng_next() % (uint64_t)(hi - lo + 1));
}

/* Test polynomials ----------------------------------------------------- */

typedef struct tpoly {
  int deg, nreal, npair;
  ld real[MAXD], re[MAXD], im[MAXD], lead;
  ld L[MAXD + 1];
  double c[MAXD + 1];
  bool exact; /* P == L: the multiplicities are P's own */
} tpoly;

/* L := L * (t^2 + b t + c) (b = 0 for a linear factor t + c). */
static void times(ld *L, int n, ld b, ld c, bool quadratic) {
  int up = quadratic ? 2 : 1;
  for (int i = n + up; i >= 0; i--) {
    ld v = i <= n ? L[i] : 0;
    if (quadratic) {
      if (i >= 1 && i - 1 <= n) v += b * L[i - 1];
      if (i >= 2 && i - 2 <= n) v += c * L[i - 2];
    } else if (i >= 1 && i - 1 <= n) {
      v += c * L[i - 1];
    }
    L[i] = v;
  }
}

static int cmp_ld(const void *a, const void *b) {
  ld x = *(const ld *)a, y = *(const ld *)b;
  return (x > y) - (x < y);
}

static void expand(tpoly *p) {
  int n = 0;
  p->L[0] = p->lead;
  for (int j = 0; j < p->nreal; j++) times(p->L, n++, 0, -p->real[j], false);
  for (int j = 0; j < p->npair; j++, n += 2)
    times(p->L, n, -2 * p->re[j], p->re[j] * p->re[j] + p->im[j] * p->im[j],
          true);
  p->deg = n;
  p->exact = true;
  for (int i = 0; i <= n; i++) {
    p->c[i] = (double)p->L[i];
    if ((ld)p->c[i] != p->L[i]) p->exact = false;
  }
  qsort(p->real, p->nreal, sizeof(ld), cmp_ld);
}

static ld eval_ld(const double *c, int n, ld x) {
  ld v = c[0];
  for (int i = 1; i <= n; i++) v = v * x + c[i];
  return v;
}
static ld size_ld(const double *c, int n, ld x) {
  ld v = fabsl((ld)c[0]), ax = fabsl(x);
  for (int i = 1; i <= n; i++) v = v * ax + fabsl((ld)c[i]);
  return v;
}

/* Clusters ------------------------------------------------------------- */

typedef struct cluster {
  int first, m; /* p->real[first .. first + m - 1] */
  ld center, radius;
  bool need; /* must produce at least one root */
} cluster;

/* |lead| times the distances from x to the roots outside the cluster. */
static ld outside(const tpoly *p, const cluster *k, ld x) {
  ld q = fabsl(p->lead);
  for (int j = 0; j < p->nreal; j++)
    if (j < k->first || j >= k->first + k->m) q *= fabsl(x - p->real[j]);
  for (int j = 0; j < p->npair; j++)
    q *= (x - p->re[j]) * (x - p->re[j]) + p->im[j] * p->im[j];
  return q;
}

static void fit(const tpoly *p, ld eta, cluster *k) {
  ld sum = 0, rho = 0;
  for (int j = k->first; j < k->first + k->m; j++) sum += p->real[j];
  k->center = sum / k->m;
  for (int j = k->first; j < k->first + k->m; j++)
    rho = fmaxl(rho, fabsl(p->real[j] - k->center));
  ld s = size_ld(p->c, p->deg, k->center), q = outside(p, k, k->center);
  k->radius = rho + 2 * powl(eta * s / q, 1.0L / k->m);
}

static int make_clusters(const tpoly *p, ld eta, cluster *k) {
  int n = 0;
  for (int j = 0; j < p->nreal; j++) {
    if (n > 0 && p->real[j] == p->real[k[n - 1].first])
      k[n - 1].m++;
    else
      k[n++] = (cluster){j, 1, 0, 0, true};
  }
  for (int i = 0; i < n; i++) fit(p, eta, &k[i]);
  for (int i = 0; i + 1 < n;) {
    if (k[i].center + k[i].radius < k[i + 1].center - k[i + 1].radius) {
      i++;
      continue;
    }
    k[i].m += k[i + 1].m;
    memmove(&k[i + 1], &k[i + 2], (n - i - 2) * sizeof *k);
    n--;
    fit(p, eta, &k[i]);
    i = 0;
  }
  return n;
}

/* Which clusters must produce a root (the rule in the file comment). */
static void mark_needed(const tpoly *p, cluster *k, int n, double lo,
                        double hi) {
  cluster e[MAXD];
  int ne = make_clusters(p, p->exact ? 0 : EPS, e);
  for (int i = 0; i < n; i++) {
    k[i].need = false;
    for (int j = 0; j < ne; j++)
      if (e[j].first >= k[i].first && e[j].first < k[i].first + k[i].m &&
          (e[j].m % 2 == 1 || p->exact))
        k[i].need = true;
    if (k[i].center - k[i].radius < lo || k[i].center + k[i].radius > hi)
      k[i].need = false;
  }
}

/* Solvers under test --------------------------------------------------- */

typedef int (*solver_fn)(const double *c, int deg, double lo, double hi,
                         double *t);

static int solve_quadratic(const double *c, int deg, double lo, double hi,
                           double *t) {
  (void)deg, (void)lo, (void)hi;
  return roots_quadratic(c[0], c[1], c[2], t);
}
static int solve_cubic(const double *c, int deg, double lo, double hi,
                       double *t) {
  (void)deg, (void)lo, (void)hi;
  return roots_cubic(c, t);
}
static int solve_quartic(const double *c, int deg, double lo, double hi,
                         double *t) {
  (void)deg, (void)lo, (void)hi;
  return roots_quartic(c, t);
}
static int solve_unpolished(const double *c, int deg, double lo, double hi,
                            double *t) {
  (void)deg, (void)lo, (void)hi;
  return roots_quartic_unpolished(c, t);
}

typedef struct solver {
  const char *name;
  solver_fn fn;
  ld eta; /* the backward error bound asserted */
  bool interval;
} solver;

/* ETA: the polished solvers stop at rounding level (a few ulps); a
 * double root accepted from a near-real pair is within 64 ulps by
 * construction (ROOTS_PAIR_RESIDUAL). */
static const solver QUADRATIC = {"quadratic", solve_quadratic, 8 * EPS, 0};
static const solver CUBIC = {"cubic", solve_cubic, 64 * EPS, 0};
static const solver QUARTIC = {"quartic", solve_quartic, 64 * EPS, 0};
static const solver STURM = {"sturm", roots_sturm, 64 * EPS, 1};
/* the unpolished closed form is not backward stable: only a loose bound */
static const solver UNPOLISHED = {"unpolished", solve_unpolished, 1e-2, 0};

/* Checking one polynomial ---------------------------------------------- */

typedef struct stats {
  long polys, roots, merged;
  ld backward, forward, ratio; /* worst |P|/S, error / max(1,|r|), / rad */
} stats;

typedef struct family {
  const char *name;
  void (*gen)(tpoly *p, int deg);
  int count;
} family;

static void report(const char *why, const solver *s, const family *f,
                   long index, const tpoly *p, const double *t, int n) {
  char buf[4096];
  int len = snprintf(buf, sizeof buf,
                     "%s: solver %s, family %s, polynomial %ld, ROOTS_SEED=%llu"
                     "\n  coefficients:",
                     why, s->name, f->name, index,
                     (unsigned long long)base_seed);
  for (int i = 0; i <= p->deg; i++)
    len += snprintf(buf + len, sizeof buf - len, " %.17g", p->c[i]);
  len += snprintf(buf + len, sizeof buf - len, "\n  known real roots:");
  for (int j = 0; j < p->nreal; j++)
    len += snprintf(buf + len, sizeof buf - len, " %.17Lg", p->real[j]);
  len += snprintf(buf + len, sizeof buf - len, "\n  computed:");
  for (int i = 0; i < n; i++)
    len += snprintf(buf + len, sizeof buf - len, " %.17g", t[i]);
  fail_msg("%s", buf);
}

static void check(const solver *s, const family *f, long index,
                  const tpoly *p, double lo, double hi, stats *st) {
  double t[ROOTS_MAX_DEGREE];
  int n = s->fn(p->c, p->deg, lo, hi, t), found[MAXD] = {0};
  cluster k[MAXD];
  int nk = make_clusters(p, s->eta + EPS, k);
  mark_needed(p, k, nk, lo, hi);
  if (n < 0 || n > p->deg) report("root count", s, f, index, p, t, n);
  for (int i = 0; i < n; i++) {
    if (i > 0 && t[i] < t[i - 1]) report("not ascending", s, f, index, p, t, n);
    if (!(t[i] >= lo && t[i] <= hi))
      report("outside [lo, hi]", s, f, index, p, t, n);
    ld back = fabsl(eval_ld(p->c, p->deg, t[i])) / size_ld(p->c, p->deg, t[i]);
    st->backward = fmaxl(st->backward, back);
    if (back > s->eta) report("backward error", s, f, index, p, t, n);
    int j = 0;
    while (j < nk && fabsl(t[i] - k[j].center) > k[j].radius) j++;
    if (j == nk) report("no known root near", s, f, index, p, t, n);
    found[j]++;
    ld err = HUGE_VALL;
    for (int r = k[j].first; r < k[j].first + k[j].m; r++)
      err = fminl(err, fabsl(t[i] - p->real[r]) / fmaxl(1, fabsl(p->real[r])));
    st->forward = fmaxl(st->forward, err);
    st->ratio = fmaxl(st->ratio, fabsl(t[i] - k[j].center) / k[j].radius);
  }
  for (int j = 0; j < nk; j++) {
    if (found[j] > k[j].m) report("too many roots", s, f, index, p, t, n);
    if (k[j].need && found[j] == 0) report("missed root", s, f, index, p, t, n);
    if (k[j].need && k[j].m == 1 && found[j] != 1)
      report("simple root count", s, f, index, p, t, n);
    if (found[j] < k[j].m) st->merged++;
  }
  st->polys++;
  st->roots += n;
}

/* Families ------------------------------------------------------------- */

static void add_real(tpoly *p, ld r) {
  p->real[p->nreal++] = r;
}
static void add_pair(tpoly *p, ld re, ld im) {
  p->re[p->npair] = re, p->im[p->npair++] = im;
}
static void start(tpoly *p, ld lead) {
  memset(p, 0, sizeof *p);
  p->lead = lead;
}

/* Real roots uniform in [-10, 10], half the time with complex pairs. */
static void gen_random(tpoly *p, int deg) {
  start(p, random_sign() * log_uniform(0.1, 10));
  int pairs = rng_next() & 1 ? random_int(0, deg / 2) : 0;
  for (int j = 0; j < pairs; j++)
    add_pair(p, uniform(-10, 10), log_uniform(0.01, 10));
  while (p->nreal + 2 * p->npair < deg) add_real(p, uniform(-10, 10));
}
/* Roots of both signs spanning ten orders of magnitude, 1e-5 .. 1e5. */
static void gen_spread(tpoly *p, int deg) {
  start(p, 1);
  for (int j = 0; j < deg; j++) add_real(p, random_sign() * log_uniform(1e-5, 1e5));
}
static ld dyadic(void) { /* k/4, few enough bits to multiply out exactly */
  return random_int(-40, 40) / 4.0L;
}
/* An exact double (or triple) root among exact others: P == L. */
static void gen_multiple(tpoly *p, int deg, int mult) {
  start(p, 1);
  ld r = dyadic();
  for (int j = 0; j < mult && j < deg; j++) add_real(p, r);
  while (p->nreal < deg) add_real(p, deg > 6 ? random_int(-16, 16) / 4.0L : dyadic());
}
static void gen_double(tpoly *p, int deg) {
  gen_multiple(p, deg, 2);
}
static void gen_triple(tpoly *p, int deg) {
  gen_multiple(p, deg, 3);
}
/* A double root anywhere: rounding makes it two close roots or a pair. */
static void gen_near_double(tpoly *p, int deg) {
  start(p, random_sign() * log_uniform(0.1, 10));
  ld r = uniform(-10, 10);
  add_real(p, r);
  add_real(p, r);
  while (p->nreal < deg) add_real(p, uniform(-10, 10));
}
/* 1, 1 + 1e-6, 1 + 2e-6 (as many as the degree allows, up to 4). */
static void gen_cluster(tpoly *p, int deg) {
  start(p, random_sign() * log_uniform(0.1, 10));
  for (int j = 0; j < deg && j < 4; j++) add_real(p, 1 + j * 1e-6L);
  while (p->nreal < deg) add_real(p, uniform(-10, 10));
}
/* The random family with the whole polynomial scaled by 1e150 or 1e-150. */
static void gen_scaled(tpoly *p, int deg) {
  gen_random(p, deg);
  p->lead *= rng_next() & 1 ? 1e150L : 1e-150L;
}

static const family RANDOM = {"random", gen_random, RANDOM_COUNT};
static const family FAMILIES[] = {
    {"spread 1e-5..1e5", gen_spread, FAMILY_COUNT},
    {"double (exact)", gen_double, FAMILY_COUNT},
    {"triple (exact)", gen_triple, FAMILY_COUNT},
    {"near-double", gen_near_double, FAMILY_COUNT},
    {"cluster 1e-6", gen_cluster, FAMILY_COUNT},
    {"scaled 1e+-150", gen_scaled, FAMILY_COUNT},
};
#define NFAMILIES (int)(sizeof FAMILIES / sizeof FAMILIES[0])

static uint64_t family_seed(const family *f, int deg, long index) {
  uint64_t h = base_seed * 0x100000001b3u;
  for (const char *c = f->name; *c; c++) h = (h ^ (uint8_t)*c) * 0x100000001b3u;
  return h ^ ((uint64_t)deg << 56) ^ (uint64_t)index * 0x9e3779b97f4a7c15u;
}

/* Sturm: the whole line half the time, else a random window. */
static void pick_interval(const solver *s, double *lo, double *hi) {
  *lo = -HUGE_VAL, *hi = HUGE_VAL;
  if (!s->interval || rng_next() & 1) return;
  double a = uniform(-12, 12), b = uniform(-12, 12);
  *lo = fmin(a, b), *hi = fmax(a, b);
}

static stats run(const solver *s, const family *f, int deg) {
  stats st = {0};
  tpoly p;
  for (long i = 0; i < f->count; i++) {
    rng = family_seed(f, deg, i);
    f->gen(&p, deg);
    expand(&p);
    double lo, hi;
    pick_interval(s, &lo, &hi);
    check(s, f, i, &p, lo, hi, &st);
  }
  printf("  %-10s deg %d  %-17s %7ld polys  backward %8.2Le  error %8.2Le  "
         "(%.2Lf of bound)  clusters merged %ld\n",
         s->name, deg, f->name, st.polys, st.backward, st.forward, st.ratio,
         st.merged);
  return st;
}

static void run_all(const solver *s, int deg) {
  run(s, &RANDOM, deg);
  for (int i = 0; i < NFAMILIES; i++) run(s, &FAMILIES[i], deg);
}

/* Tests ---------------------------------------------------------------- */

static void quadratic_random(void **state) {
  (void)state;
  run_all(&QUADRATIC, 2);
}
static void cubic_random(void **state) {
  (void)state;
  run_all(&CUBIC, 3);
}
static void quartic_random(void **state) {
  (void)state;
  run_all(&QUARTIC, 4);
}
static void sturm_random(void **state) {
  (void)state;
  for (int deg = 4; deg <= MAXD; deg++) run_all(&STURM, deg);
}

int main(void) {
  const char *env = getenv("ROOTS_SEED");
  if (env) base_seed = strtoull(env, NULL, 0);
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(quadratic_random),
      cmocka_unit_test(cubic_random),
      cmocka_unit_test(quartic_random),
      cmocka_unit_test(sturm_random),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
