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
 * exact root of a polynomial within ETA of P, coefficient by coefficient),
 * unless x is within ETA (relative to max(1, |r|)) of a known root r
 * (near 0 with vanishing low coefficients, |P| / S is of order 1 however
 * close x is).  The known roots are grouped into clusters: the real ones,
 * and the complex pairs close enough to the axis for a perturbation
 * within ETA to make them real (im^2 <= 4 ETA S / Q, Q as below, the
 * pair counting as two roots).  Each cluster C of m roots around the mean
 * c of their real parts gets the radius
 *     rad(C) = max |z_j - c| + 2 ((ETA + eps) S(c) / Q(c))^(1/m),
 * Q(c) = |lead| times the distances from c to the roots outside C (the
 * perturbation bound for a root of multiplicity m; eps for the rounding
 * of L to P); clusters start as the groups of equal roots and merge while
 * their intervals overlap, closest first.  Then:
 *   - every computed root lies within rad(C) of the mean of some C (no
 *     root is wrong or spurious), so its error relative to max(1, |r|) is
 *     bounded by rad(C) / max(1, |r|); or else P is within ETA of zero
 *     there (|P(x)| <= ETA S(x)), far from any real root: a stretch so
 *     flat (complex roots close to each other and to the axis) that x is a
 *     root of a polynomial within ETA of P (counted as "flat");
 *   - a cluster of m roots holds at most m computed roots, a single real
 *     root exactly one (none is missed);
 *   - a cluster of m > 1 roots (double, triple, near-double roots) may come
 *     out as any number of roots from 1 to m, and as none only when it has
 *     an even number of real roots and P != L: a perturbation within
 *     ETA + eps can then make all its roots complex (an odd number of real
 *     roots cannot all go complex; when P == L a multiple root is exact and
 *     must be found: it is a ray tangent to a surface).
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

#define MAXD         8
#define EPS          DBL_EPSILON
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

/* A known root, real (im = 0, one root) or a complex pair (two roots);
 * index: into p->real, or p->re/im. */
typedef struct member {
  ld re, im;
  int index;
} member;

typedef struct cluster {
  int first, n; /* members first .. first + n - 1 */
  int m, nreal; /* roots, and real ones among them */
  ld center, radius;
  bool need; /* must produce at least one root */
} cluster;

typedef struct clustering {
  member mem[MAXD];
  int nmem, nk;
  cluster k[MAXD];
} clustering;

/* |lead| times the distances from x to the roots outside members [first,
 * first + n). */
static ld outside(const tpoly *p, const clustering *c, int first, int n, ld x) {
  bool in_real[MAXD] = {0}, in_pair[MAXD] = {0};
  for (int j = first; j < first + n; j++)
    (c->mem[j].im == 0 ? in_real : in_pair)[c->mem[j].index] = true;
  ld q = fabsl(p->lead);
  for (int j = 0; j < p->nreal; j++)
    if (!in_real[j]) q *= fabsl(x - p->real[j]);
  for (int j = 0; j < p->npair; j++)
    if (!in_pair[j]) q *= (x - p->re[j]) * (x - p->re[j]) + p->im[j] * p->im[j];
  return q;
}

static void fit(const tpoly *p, ld eta, const clustering *c, cluster *k) {
  ld sum = 0, rho = 0;
  k->m = k->nreal = 0;
  for (int j = k->first; j < k->first + k->n; j++) {
    int mult = c->mem[j].im == 0 ? 1 : 2;
    sum += mult * c->mem[j].re, k->m += mult, k->nreal += mult == 1;
  }
  k->center = sum / k->m;
  for (int j = k->first; j < k->first + k->n; j++)
    rho = fmaxl(rho, hypotl(c->mem[j].re - k->center, c->mem[j].im));
  ld s = size_ld(p->c, p->deg, k->center);
  ld q = outside(p, c, k->first, k->n, k->center);
  k->radius = rho + 2 * powl(eta * s / q, 1.0L / k->m);
}

static int cmp_member(const void *a, const void *b) {
  ld x = ((const member *)a)->re, y = ((const member *)b)->re;
  return (x > y) - (x < y);
}

/* The real roots, and the complex pairs close enough to the axis that a
 * perturbation within eta can make them real (im^2 <= 4 eta S / Q), as
 * clusters: first the groups of equal roots, merged while their
 * intervals overlap, closest first (a tight cluster's first-order radii
 * are huge; merged, its radius is small). */
static void make_clusters(const tpoly *p, ld eta, clustering *c) {
  c->nmem = c->nk = 0;
  for (int j = 0; j < p->nreal; j++)
    c->mem[c->nmem++] = (member){p->real[j], 0, j};
  for (int j = 0; j < p->npair; j++) {
    member e = {p->re[j], p->im[j], j};
    c->mem[c->nmem] = e;
    ld q = outside(p, c, c->nmem, 1, e.re), s = size_ld(p->c, p->deg, e.re);
    if (e.im * e.im <= 4 * eta * s / q) c->nmem++;
  }
  qsort(c->mem, c->nmem, sizeof(member), cmp_member);
  for (int j = 0; j < c->nmem; j++) {
    cluster *last = &c->k[c->nk - 1];
    if (c->nk > 0 && c->mem[j].im == 0 && c->mem[last->first].im == 0 &&
        c->mem[j].re == c->mem[last->first].re)
      last->n++;
    else
      c->k[c->nk++] = (cluster){j, 1, 0, 0, 0, 0, true};
  }
  for (int i = 0; i < c->nk; i++) fit(p, eta, c, &c->k[i]);
  for (;;) {
    cluster *k = c->k;
    int best = -1;
    for (int i = 0; i + 1 < c->nk; i++)
      if (k[i].center + k[i].radius >= k[i + 1].center - k[i + 1].radius &&
          (best < 0 ||
           k[i + 1].center - k[i].center < k[best + 1].center - k[best].center))
        best = i;
    if (best < 0) return;
    k[best].n += k[best + 1].n;
    memmove(&k[best + 1], &k[best + 2], (c->nk - best - 2) * sizeof *k);
    c->nk--;
    fit(p, eta, c, &k[best]);
  }
}

/* Which clusters must produce a root (the rule in the file comment). */
static void mark_needed(const tpoly *p, clustering *c, double lo, double hi) {
  for (int i = 0; i < c->nk; i++) {
    cluster *k = &c->k[i];
    k->need = k->nreal % 2 == 1 || (p->exact && k->nreal > 0);
    if (k->center - k->radius < lo || k->center + k->radius > hi)
      k->need = false;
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

/* Checking one polynomial ---------------------------------------------- */

typedef struct stats {
  long polys, roots, merged, flat;
  ld backward, forward, ratio; /* worst |P|/S, error / max(1,|r|), / rad */
} stats;

typedef struct family {
  const char *name;
  void (*gen)(tpoly *p, int deg);
  int count;
} family;

static double cur_lo, cur_hi;   /* the interval of the polynomial checked */
static const clustering *cur_c; /* and its clusters */

static void report(const char *why, const solver *s, const family *f,
                   long index, const tpoly *p, const double *t, int n) {
  char buf[4096];
  int len =
      snprintf(buf, sizeof buf,
               "%s: solver %s, family %s, polynomial %ld, ROOTS_SEED=%llu"
               "\n  coefficients:",
               why, s->name, f->name, index, (unsigned long long)base_seed);
  for (int i = 0; i <= p->deg; i++)
    len += snprintf(buf + len, sizeof buf - len, " %.17g", p->c[i]);
  len += snprintf(buf + len, sizeof buf - len, "\n  known real roots:");
  for (int j = 0; j < p->nreal; j++)
    len += snprintf(buf + len, sizeof buf - len, " %.17Lg", p->real[j]);
  for (int j = 0; j < p->npair; j++)
    len += snprintf(buf + len, sizeof buf - len, " (%.17Lg +- %.17Lgi)",
                    p->re[j], p->im[j]);
  if (s->interval)
    len += snprintf(buf + len, sizeof buf - len, "\n  interval: [%.17g, %.17g]",
                    cur_lo, cur_hi);
  len += snprintf(buf + len, sizeof buf - len, "\n  clusters:");
  for (int j = 0; j < cur_c->nk; j++)
    len += snprintf(buf + len, sizeof buf - len,
                    " [%d roots (%d real) at %.17Lg +- %.3Lg%s]", cur_c->k[j].m,
                    cur_c->k[j].nreal, cur_c->k[j].center, cur_c->k[j].radius,
                    cur_c->k[j].need ? ", needed" : "");
  len += snprintf(buf + len, sizeof buf - len, "\n  computed:");
  for (int i = 0; i < n; i++)
    len += snprintf(buf + len, sizeof buf - len, " %.17g", t[i]);
  fail_msg("%s", buf);
}

static void check(const solver *s, const family *f, long index, const tpoly *p,
                  double lo, double hi, stats *st) {
  double t[ROOTS_MAX_DEGREE];
  int n = s->fn(p->c, p->deg, lo, hi, t), found[MAXD] = {0};
  clustering c;
  make_clusters(p, s->eta + EPS, &c);
  mark_needed(p, &c, lo, hi);
  const cluster *k = c.k;
  int nk = c.nk;
  cur_lo = lo, cur_hi = hi, cur_c = &c;
  if (n < 0 || n > p->deg) report("root count", s, f, index, p, t, n);
  for (int i = 0; i < n; i++) {
    if (i > 0 && t[i] < t[i - 1]) report("not ascending", s, f, index, p, t, n);
    if (!(t[i] >= lo && t[i] <= hi))
      report("outside [lo, hi]", s, f, index, p, t, n);
    ld back = fabsl(eval_ld(p->c, p->deg, t[i])) / size_ld(p->c, p->deg, t[i]);
    int j = 0;
    while (j < nk && fabsl(t[i] - k[j].center) > k[j].radius) j++;
    if (j == nk && back <= s->eta) { /* a flat stretch of P: see above */
      st->flat++;
      continue;
    }
    if (j == nk) report("no known root near", s, f, index, p, t, n);
    found[j]++;
    ld err = HUGE_VALL;
    for (int r = k[j].first; r < k[j].first + k[j].n; r++) {
      ld re = c.mem[r].re;
      if (c.mem[r].im == 0 || k[j].nreal == 0)
        err = fminl(err, fabsl(t[i] - re) / fmaxl(1, fabsl(re)));
    }
    /* (a root within ETA of a known one, relative to max(1, |r|), needs no
     * backward check: near 0 with vanishing low coefficients, |P| / S is
     * of order 1 at any x however close) */
    if (err > s->eta) st->backward = fmaxl(st->backward, back);
    if (err > s->eta && back > s->eta)
      report("backward error", s, f, index, p, t, n);
    st->forward = fmaxl(st->forward, err);
    st->ratio = fmaxl(st->ratio, fabsl(t[i] - k[j].center) / k[j].radius);
  }
  for (int j = 0; j < nk; j++) {
    if (found[j] > k[j].m) report("too many roots", s, f, index, p, t, n);
    if (k[j].need && found[j] == 0) report("missed root", s, f, index, p, t, n);
    if (k[j].need && k[j].m == 1 && found[j] != 1)
      report("simple root count", s, f, index, p, t, n);
    if (k[j].m > 1 && found[j] < k[j].m) st->merged++;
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
  for (int j = 0; j < deg; j++)
    add_real(p, random_sign() * log_uniform(1e-5, 1e5));
}
static ld dyadic(void) { /* k/4, few enough bits to multiply out exactly */
  return random_int(-40, 40) / 4.0L;
}
/* An exact double (or triple) root among exact others: P == L. */
static void gen_multiple(tpoly *p, int deg, int mult) {
  start(p, 1);
  ld r = dyadic();
  for (int j = 0; j < mult && j < deg; j++) add_real(p, r);
  while (p->nreal < deg)
    add_real(p, deg > 6 ? random_int(-16, 16) / 4.0L : dyadic());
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
         "(%.2Lf of bound)  clusters merged %ld  flat %ld\n",
         s->name, deg, f->name, st.polys, st.backward, st.forward, st.ratio,
         st.merged, st.flat);
  return st;
}

static void run_all(const solver *s, int deg) {
  run(s, &RANDOM, deg);
  for (int i = 0; i < NFAMILIES; i++) run(s, &FAMILIES[i], deg);
}

/* Worst backward error, worst error relative to max(1, |r|) (to the
 * nearest known real root) and number of missed roots (clusters needing a
 * root, by the rule above with the polished quartic's ETA, without one)
 * of a solver over count polynomials of a family, without failing. */
typedef struct quality {
  ld backward, forward;
  long missed;
} quality;

static quality measure(solver_fn fn, const family *f, int deg, long count) {
  quality q = {0, 0, 0};
  tpoly p;
  clustering c;
  for (long i = 0; i < count; i++) {
    rng = family_seed(f, deg, i);
    f->gen(&p, deg);
    expand(&p);
    double t[ROOTS_MAX_DEGREE];
    int n = fn(p.c, deg, -HUGE_VAL, HUGE_VAL, t), found[MAXD] = {0};
    make_clusters(&p, QUARTIC.eta + EPS, &c);
    mark_needed(&p, &c, -HUGE_VAL, HUGE_VAL);
    for (int r = 0; r < n; r++) {
      ld x = t[r], err = HUGE_VALL;
      q.backward =
          fmaxl(q.backward, fabsl(eval_ld(p.c, deg, x)) / size_ld(p.c, deg, x));
      for (int j = 0; j < p.nreal; j++)
        err = fminl(err, fabsl(x - p.real[j]) / fmaxl(1, fabsl(p.real[j])));
      if (p.nreal > 0) q.forward = fmaxl(q.forward, err);
      for (int j = 0; j < c.nk; j++)
        if (fabsl(x - c.k[j].center) <= c.k[j].radius) found[j]++;
    }
    for (int j = 0; j < c.nk; j++) q.missed += c.k[j].need && !found[j];
  }
  return q;
}

/* Tests ---------------------------------------------------------------- */

/* The closed form alone (Ferrari's method, no polishing) against the
 * polished solver on the same polynomials: Newton's method and the
 * deflation are what make the quartic backward stable and keep the small
 * roots of a quartic whose roots differ in size. */
static void quartic_polishing_helps(void **state) {
  (void)state;
  const family *fams[] = {&RANDOM, &FAMILIES[0]};
  for (int i = 0; i < 2; i++) {
    quality raw = measure(solve_unpolished, fams[i], 4, FAMILY_COUNT);
    quality pol = measure(solve_quartic, fams[i], 4, FAMILY_COUNT);
    printf("  %-17s unpolished: backward %8.2Le error %8.2Le missed %ld\n"
           "  %-17s polished:   backward %8.2Le error %8.2Le missed %ld\n",
           fams[i]->name, raw.backward, raw.forward, raw.missed, "",
           pol.backward, pol.forward, pol.missed);
    assert_true(pol.backward <= QUARTIC.eta && pol.missed == 0);
    /* measurably worse: a hundred times the backward error, and roots
     * lost (random: where rounding turns a close pair complex; spread:
     * the small roots, under the shift by -a/4) */
    assert_true(raw.backward >= 100 * pol.backward);
    assert_true(raw.missed > 0);
  }
}

/* Polynomials with given coefficients, and the roots expected. */
static void expect_roots(const double *t, int n, const double *want, int m,
                         double tol) {
  if (n != m) fail_msg("%d roots, expected %d", n, m);
  for (int i = 0; i < n; i++)
    if (!(fabs(t[i] - want[i]) <= tol * fmax(1, fabs(want[i]))))
      fail_msg("root %d: %.17g, expected %.17g", i, t[i], want[i]);
}

/* A zero leading coefficient lowers the degree; the zero polynomial has
 * no roots to report (every t is one), nor has a non-zero constant. */
static void degenerate_inputs(void **state) {
  (void)state;
  double t[ROOTS_MAX_DEGREE], zero[ROOTS_MAX_DEGREE + 1] = {0};
  const double c3[] = {0, 1, -3, 2}, w12[] = {1, 2}, w123[] = {1, 2, 3};
  const double c4[] = {0, 1, -6, 11, -6}, c44[] = {0, 0, 1, -3, 2};
  expect_roots(t, roots_cubic(c3, t), w12, 2, 1e-15);
  expect_roots(t, roots_quartic(c4, t), w123, 3, 1e-15);
  expect_roots(t, roots_quartic_unpolished(c4, t), w123, 3, 1e-14);
  expect_roots(t, roots_quartic(c44, t), w12, 2, 1e-15);
  expect_roots(t, roots_sturm(c4, 4, -HUGE_VAL, HUGE_VAL, t), w123, 3, 1e-15);
  const double k3[] = {0, 0, 0, 5}, k4[] = {0, 0, 0, 0, 5};
  assert_int_equal(roots_cubic(k3, t), 0);
  assert_int_equal(roots_quartic(k4, t), 0);
  assert_int_equal(roots_cubic(zero, t), 0);
  assert_int_equal(roots_quartic(zero, t), 0);
  assert_int_equal(roots_quartic_unpolished(zero, t), 0);
  for (int deg = 1; deg <= ROOTS_MAX_DEGREE; deg++) {
    assert_int_equal(roots_sturm(zero, deg, -HUGE_VAL, HUGE_VAL, t), 0);
    assert_int_equal(roots_solve(zero, deg, ROOTS_AUTO, -HUGE_VAL, HUGE_VAL, t),
                     0);
  }
  /* t^6 (t - 1)(t - 2): the root at 0 once, then 1 and 2 */
  const double c8[] = {1, -3, 2, 0, 0, 0, 0, 0, 0}, w012[] = {0, 1, 2};
  expect_roots(t, roots_sturm(c8, 8, -HUGE_VAL, HUGE_VAL, t), w012, 3, 1e-15);
  expect_roots(t, roots_sturm(c8, 8, 0.5, 1.5, t), w012 + 1, 1, 1e-15);
  /* [lo, hi] empty or reversed */
  assert_int_equal(roots_sturm(c4, 4, 5, 4, t), 0);
  assert_int_equal(roots_sturm(c4, 4, NAN, 4, t), 0);
}

/* Ray-torus polynomials have a root at the ray's origin when the ray
 * starts on the surface; dividing it out leaves the others. */
static void remove_origin_root(void **state) {
  (void)state;
  /* (t - 1e-6)(t - 1)(t - 2)(t + 3), expanded exactly enough */
  double r[] = {1e-6, 1, 2, -3}, c[5] = {1, 0, 0, 0, 0}, t[4];
  for (int k = 0; k < 4; k++)
    for (int i = k + 1; i >= 1; i--) c[i] -= r[k] * c[i - 1];
  int deg = 4;
  assert_true(roots_remove_origin_root(c, &deg, 1e-4));
  assert_int_equal(deg, 3);
  assert_true(c[4] == 0);
  const double want[] = {-3, 1, 2};
  expect_roots(t, roots_cubic(c, t), want, 3, 2e-6);
  /* |c[n] / c[n-1]| = 0.5 is no root at the origin */
  double d[] = {1, -3, 2, -1};
  deg = 3;
  assert_false(roots_remove_origin_root(d, &deg, 1e-4));
  assert_int_equal(deg, 3);
  assert_true(d[3] == -1);
  /* c[n-1] == 0: nothing to divide by; degree 0: nothing to remove */
  double e[] = {1, 0, 0, 1e-12};
  deg = 3;
  assert_false(roots_remove_origin_root(e, &deg, 1e-4));
  deg = 0;
  assert_false(roots_remove_origin_root(e, &deg, 1e-4));
  /* a linear one: 1e-9 / 1 is below epsilon, leaving the constant */
  double f[] = {1, 1e-9};
  deg = 1;
  assert_true(roots_remove_origin_root(f, &deg, 1e-4));
  assert_int_equal(deg, 0);
  /* the epsilon is a strict bound */
  double g[] = {1, 2, 1e-4};
  deg = 2;
  assert_false(roots_remove_origin_root(g, &deg, 0.5e-4));
}

/* roots_solve follows POV-Ray's Solve_Polynomial. */
static void solve_dispatch(void **state) {
  (void)state;
  double t[ROOTS_MAX_DEGREE];
  /* a leading coefficient below 1e-10 in absolute value is dropped: the
   * cubic's root near -1e11 goes with it */
  const double tiny[] = {1e-11, 1, -3, 2}, w12[] = {1, 2};
  expect_roots(t, roots_solve(tiny, 3, ROOTS_AUTO, -HUGE_VAL, HUGE_VAL, t), w12,
               2, 1e-15);
  assert_int_equal(roots_cubic(tiny, t), 3);
  assert_true(fabs(t[0] + 1e11) < 1e-4 * 1e11);
  /* 1e-10 itself is kept */
  const double small[] = {1e-10, 1, -3, 2};
  assert_int_equal(roots_solve(small, 3, ROOTS_AUTO, -HUGE_VAL, HUGE_VAL, t),
                   3);
  assert_true(fabs(t[0] + 1e10) < 1e-4 * 1e10);
  /* absolute, not relative: the whole polynomial scaled by 1e-11 is gone */
  const double scaled[] = {1e-11, -3e-11, 2e-11};
  assert_int_equal(roots_solve(scaled, 2, ROOTS_AUTO, -HUGE_VAL, HUGE_VAL, t),
                   0);
  /* only [lo, hi], ascending; linear and constant */
  const double quad[] = {1, 1, -6}, w2[] = {2}, wm3[] = {-3, 2};
  expect_roots(t, roots_solve(quad, 2, ROOTS_AUTO, 0, 10, t), w2, 1, 0);
  expect_roots(t, roots_solve(quad, 2, ROOTS_AUTO, -10, 10, t), wm3, 2, 0);
  const double lin[] = {2, -1}, half[] = {0.5}, konst[] = {3};
  expect_roots(t, roots_solve(lin, 1, ROOTS_AUTO, 0, 1, t), half, 1, 0);
  assert_int_equal(roots_solve(lin, 1, ROOTS_AUTO, 0.6, 1, t), 0);
  assert_int_equal(roots_solve(konst, 0, ROOTS_AUTO, -HUGE_VAL, HUGE_VAL, t),
                   0);
  /* a well-scaled quartic, (t + 1)(t - 2)(t - 3)(t - 4): closed form,
   * negative roots included, unless Sturm is asked for, which searches
   * [0, 1e7] only */
  const double q[] = {1, -8, 17, 2, -24}, wq[] = {-1, 2, 3, 4};
  expect_roots(t, roots_solve(q, 4, ROOTS_AUTO, -10, 10, t), wq, 4, 1e-14);
  expect_roots(t, roots_solve(q, 4, ROOTS_CLOSED, -10, 10, t), wq, 4, 1e-14);
  expect_roots(t, roots_solve(q, 4, ROOTS_STURM, -10, 10, t), wq + 1, 3, 1e-14);
  /* (t + 1)(t - 2)(t - 1e6)(t - 2e6): coefficients spanning 4e12 > 1e12,
   * so POV-Ray's choice is Sturm; ROOTS_CLOSED keeps the closed form */
  double b[5] = {1, 0, 0, 0, 0};
  const double br[] = {-1, 2, 1e6, 2e6};
  for (int k = 0; k < 4; k++)
    for (int i = k + 1; i >= 1; i--) b[i] -= br[k] * b[i - 1];
  expect_roots(t, roots_solve(b, 4, ROOTS_AUTO, -10, 1e8, t), br + 1, 3, 1e-12);
  expect_roots(t, roots_solve(b, 4, ROOTS_CLOSED, -10, 1e8, t), br, 4, 1e-12);
  /* degree 5 and above: Sturm over [0, 1e7] whatever lo and hi say:
   * (t + 1)(t - 1)(t - 2)(t - 3)(t - 2e7) */
  double h[6] = {1, 0, 0, 0, 0, 0};
  const double hr[] = {-1, 1, 2, 3, 2e7};
  for (int k = 0; k < 5; k++)
    for (int i = k + 1; i >= 1; i--) h[i] -= hr[k] * h[i - 1];
  expect_roots(t, roots_solve(h, 5, ROOTS_AUTO, -10, 1e8, t), hr + 1, 3, 1e-12);
  expect_roots(t, roots_solve(h, 5, ROOTS_AUTO, 1.5, 2.5, t), hr + 2, 1, 1e-12);
  /* a dropped leading coefficient can make a quintic a quartic, solved in
   * closed form over [lo, hi] */
  double g[6] = {1e-12, 1, -8, 17, 2, -24};
  expect_roots(t, roots_solve(g, 5, ROOTS_AUTO, -10, 10, t), wq, 4, 1e-14);
}

/* Tangent rays: exact double roots must come out (the closed forms keep
 * a pair rounding moved off the axis when p vanishes there). */
static void double_roots_found(void **state) {
  (void)state;
  double t[4];
  /* (t - 1/3)^2 (t - 2)(t + 5): 1/3 is not a double, so rounding decides
   * whether the pair is real; either way one or two roots come out */
  double c[5] = {1, 0, 0, 0, 0};
  const double r[] = {1.0 / 3, 1.0 / 3, 2, -5};
  for (int k = 0; k < 4; k++)
    for (int i = k + 1; i >= 1; i--) c[i] -= r[k] * c[i - 1];
  int n = roots_quartic(c, t);
  assert_true(n == 3 || n == 4);
  assert_true(fabs(t[0] + 5) < 1e-14 && fabs(t[n - 1] - 2) < 1e-14);
  for (int i = 1; i < n - 1; i++) assert_true(fabs(t[i] - 1.0 / 3) < 1e-7);
  n = roots_sturm(c, 4, -10, 10, t);
  assert_true(n == 3 || n == 4);
  for (int i = 1; i < n - 1; i++) assert_true(fabs(t[i] - 1.0 / 3) < 1e-7);
  const double c3[] = {1, -5, 7, -3}; /* (t - 1)^2 (t - 3) */
  n = roots_cubic(c3, t);
  assert_true(n == 2 || n == 3);
  assert_true(fabs(t[0] - 1) < 1e-7 && fabs(t[n - 1] - 3) < 1e-14);
}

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
      cmocka_unit_test(quartic_polishing_helps),
      cmocka_unit_test(degenerate_inputs),
      cmocka_unit_test(remove_origin_root),
      cmocka_unit_test(solve_dispatch),
      cmocka_unit_test(double_roots_found),
      cmocka_unit_test(sturm_random),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
