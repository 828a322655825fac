/* The pattern functions of POV-Ray 3.7 (reference 3.4.9, "Patterns").
 * Each raw function below follows the formula POV-Ray documents and
 * uses, with its constants; the noise-based ones use scry's noise
 * (noise.h), so they match POV-Ray in character, not pixel for pixel.
 * Every other pattern matches exactly. */
#include "texture/pattern.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/fn.h"
#include "scene/scene.h"
#include "shapes/shape.h"
#include "texture/image_map.h"
#include "texture/pigment.h"

const char *const pattern_kind_names[PAT_KIND_COUNT] = {
#define PATTERN_NAME(id, name) name,
    PATTERN_KINDS(PATTERN_NAME)
#undef PATTERN_NAME
};

/* POV-Ray's EPSILON: the nudge checker, cells and brick give points on
 * cell boundaries so that a plane at y = 0 does not flicker between two
 * cells. */
#define PAT_EPSILON 1.0e-10
/* POV-Ray takes wave values modulo this, not 1, so that a value of
 * exactly 1 (the end of a colour map) survives a frequency of 1. */
#define WAVE_MODULUS 1.00001
/* radial: points this close to the y axis get the value of angle 0 */
#define RADIAL_AXIS 0.001
/* hexagon: the grid's cell size, half a triangle wide and sqrt(3)/2 high
 * (POV-Ray's constants, with its rounding of sqrt(3)/2 and of six times
 * it) */
#define HEX_X      0.5
#define HEX_Z      0.866025404
#define HEX_Z_WRAP 5.196152424
/* quilted: POV-Ray's normalising factor, 2/sqrt(3) */
#define QUILT_NORM 1.154700538
/* mandel, julia: an orbit escapes beyond this squared radius; magnet's
 * orbits escape farther, or converge to 1 within the second bound */
#define FRACTAL_ESCAPE  4.0
#define MAGNET_ESCAPE   10000.0
#define MAGNET_CONVERGE (1.0 / 10000.0)

/* POV-Ray's FLOOR: floor for all but negative integers, which it puts
 * one lower (quilted and hexagon depend on that). */
static double pov_floor(double x) {
  return x >= 0 ? floor(x) : -floor(-x) - 1;
}

/* 1 at the centre, falling to 0 at distance 1, 0 beyond (POV-Ray's
 * CLIP_DENSITY, for boxed, cylindrical, planar and spherical). */
static double clip_density(double r) {
  return r < 0 ? 1 : r > 1 ? 0 : 1 - r;
}

bool pattern_is_discrete(pattern_kind k) {
  return pattern_list_size(k) > 0 || k == PAT_OBJECT;
}

int pattern_list_size(pattern_kind k) {
  switch (k) {
  case PAT_CHECKER:
  case PAT_BRICK: return 2;
  case PAT_HEXAGON: return 3;
  case PAT_SQUARE: return 4;
  case PAT_TRIANGULAR:
  case PAT_CUBIC: return 6;
  default: return 0;
  }
}

bool pattern_normal_only(pattern_kind k) {
  return k == PAT_FACETS;
}

void pattern_init(pattern *p, pattern_kind kind) {
  memset(p, 0, sizeof *p);
  p->kind = kind;
  p->frequency = 1;
  p->exponent = 1;
  p->turb.octaves = TURB_OCTAVES_DEFAULT;
  p->turb.omega = TURB_OMEGA_DEFAULT;
  p->turb.lambda = TURB_LAMBDA_DEFAULT;
  if (pattern_is_discrete(kind) || kind == PAT_QUILTED || kind == PAT_IMAGE ||
      kind == PAT_IMAGE_PATTERN)
    p->frequency = 0;
  switch (kind) {
  case PAT_MARBLE:
  case PAT_WOOD:
  case PAT_SPIRAL1:
  case PAT_SPIRAL2: p->wave = WAVE_TRIANGLE; break;
  case PAT_AGATE:
    /* agate always reads turbulence parameters (POV-Ray adds them) */
    p->has_turb = true;
    p->u.agate_turb = 1;
    break;
  case PAT_BRICK:
    p->u.brick.size = v3(8, 3, 4.5);
    p->u.brick.mortar = 0.5 - PAT_EPSILON * 2;
    break;
  case PAT_QUILTED: p->u.quilted.control0 = p->u.quilted.control1 = 1; break;
  case PAT_CRACKLE:
    p->u.crackle.form = v3(-1, 1, 0);
    p->u.crackle.metric = 2;
    break;
  case PAT_FACETS:
    p->u.facets.size = 0.1;
    p->u.facets.metric = 2;
    break;
  case PAT_MANDEL:
  case PAT_JULIA:
  case PAT_MAGNET:
    p->u.fractal.exponent = 2;
    p->u.fractal.exterior = 1;
    p->u.fractal.exterior_factor = 1;
    p->u.fractal.interior_factor = 1;
    break;
  default: break;
  }
}

/* ---- Regular patterns (exact) -------------------------------------- */

static double checker(vec3 p) {
  int v = (int)(floor(p.x + PAT_EPSILON) + floor(p.y + PAT_EPSILON) +
                floor(p.z + PAT_EPSILON));
  return v & 1 ? 1 : 0;
}

/* The fraction of v, by truncation, made non-negative (POV-Ray's brick
 * arithmetic). */
static double brick_frac(double v) {
  double f = v - (double)(int)v;
  return f < 0 ? f + 1 : f;
}

/* brick: 0 in the mortar, 1 in the bricks; courses alternate their
 * offset by half a brick. */
static double brick(vec3 p, const pattern *pat) {
  double mortar = pat->u.brick.mortar;
  vec3 size = pat->u.brick.size;
  double fudge = PAT_EPSILON + mortar;
  double x = p.x + fudge, y = p.y + fudge, z = p.z + fudge;
  double mw = mortar / size.x, mh = mortar / size.y, md = mortar / size.z;
  if (brick_frac(y / size.y) <= mh) return 0;
  double course = brick_frac(y / size.y * 0.5);
  bool odd = course <= 0.5;
  if (brick_frac(x / size.x) <= mw && odd) return 0;
  if (brick_frac(x / size.x + 0.5) <= mw && !odd) return 0;
  if (brick_frac(z / size.z) <= md && !odd) return 0;
  if (brick_frac(z / size.z + 0.5) <= md && odd) return 0;
  return 1;
}

/* hexagon: which of three interlocking hexagon colours a point of the xz
 * plane is in, by a 6 x 6 grid of half-triangle cells (Campbell's
 * method, as POV-Ray implements it). */
static const int hex_easy[2][6] = {
    {0, 1, 1, 2, 2, 0}, /* columns 0 and 5, by row */
    {2, 2, 0, 0, 1, 1}, /* columns 2 and 3 */
};
static const int hex_below[6] = {0, 2, 1, 0, 2, 1};
static const int hex_above[6] = {2, 1, 0, 2, 1, 0};

static double hexagon(vec3 p) {
  double x = fabs(p.x);
  double z = p.z < 0 ? HEX_Z_WRAP - fabs(p.z) : p.z;
  double xs = x / HEX_X, zs = z / HEX_Z;
  xs -= floor(xs / 6.0) * 6.0;
  zs -= floor(zs / 6.0) * 6.0;
  int xm = (int)pov_floor(xs) % 6, zm = (int)pov_floor(zs) % 6;
  if (xm == 0 || xm == 5) return hex_easy[0][zm];
  if (xm == 2 || xm == 3) return hex_easy[1][zm];
  double xl = xs - xm, zl = zs - zm;
  if ((xm + zm) % 2 == 1) xl = 1.0 - xl;
  if (xl == 0) xl = 0.0001; /* POV-Ray's guard against dividing by 0 */
  return zl / xl < 1.0 ? hex_below[zm] : hex_above[zm];
}

static double square(vec3 p) {
  int vx = (int)floor(p.x), vz = (int)floor(p.z);
  if (vx & 1) return vz & 1 ? 2 : 3;
  return vz & 1 ? 1 : 0;
}

static double triangular(vec3 p) {
  const double s3 = 1.7320508075688772935, s3_2 = 0.86602540378443864676;
  double xs = p.x - 3.0 * floor(p.x / 3.0);
  double zs = p.z - s3 * floor(p.z / s3);
  int a = (int)floor(xs);
  xs -= a;
  int b = zs < s3_2 ? 0 : 1;
  if (b) zs = s3 - zs;
  double k = 1.0 - xs, answer = 1;
  if (xs != 0 && k != 0) {
    int sel = (zs / xs < s3 ? 1 : 0) + (zs / k < s3 ? 2 : 0);
    answer = sel == 3 ? 0 : sel == 2 ? 1 : 3;
  }
  int mask = (int)answer;
  answer = mask & 1 ? fmod(answer + 2.0 * a, 6.0)
                    : fmod(6.0 + answer - 2.0 * a, 6.0);
  return b ? 5.0 - answer : answer;
}

static double cubic(vec3 p) {
  double ax = fabs(p.x), ay = fabs(p.y), az = fabs(p.z);
  if (p.x >= 0 && p.x >= ay && p.x >= az) return 0;
  if (p.y >= 0 && p.y >= ax && p.y >= az) return 1;
  if (p.z >= 0 && p.z >= ax && p.z >= ay) return 2;
  if (p.x < 0 && p.x <= -ay && p.x <= -az) return 3;
  if (p.y < 0 && p.y <= -ax && p.y <= -az) return 4;
  return 5;
}

static double gradient(vec3 p, vec3 g) {
  double r = v3_dot(p, g);
  return r > 1 ? fmod(r, 1.0) : r;
}

static double radial(vec3 p) {
  if (fabs(p.x) < RADIAL_AXIS && fabs(p.z) < RADIAL_AXIS) return 0.25;
  return 0.25 + (atan2(p.x, p.z) + M_PI) / (2 * M_PI);
}

static double leopard(vec3 p) {
  double v = (sin(p.x) + sin(p.y) + sin(p.z)) / 3.0;
  return v * v;
}

double pattern_quilt_cubic(double t, double p1, double p2) {
  double it = 1 - t;
  return (t * t * t + 3.0 * t * it * it * p1 + 3.0 * t * t * it * p2) *
         QUILT_NORM;
}

static double quilted(vec3 p, const pattern *pat) {
  vec3 v = v3(p.x - pov_floor(p.x) - 0.5, p.y - pov_floor(p.y) - 0.5,
              p.z - pov_floor(p.z) - 0.5);
  double t = pattern_quilt_cubic(v3_len(v), pat->u.quilted.control0,
                                 pat->u.quilted.control1);
  v = v3_scale(v, t);
  return (fabs(v.x) + fabs(v.y) + fabs(v.z)) / 3.0;
}

/* The angle of (x, y) about the z axis, 0..2 pi, as the spirals take it
 * (from the -y axis, through +x). */
static double spiral_angle(double x, double y, double rad) {
  if (rad == 0) return 0;
  return x < 0 ? 3.0 * M_PI_2 - asin(y / rad) : M_PI_2 + asin(y / rad);
}

/* The pattern's own turbulence value, scaled by its x amount (marble
 * and the spirals bend their value with it). */
static double own_turbulence(vec3 p, const pattern *pat,
                             const pattern_ctx *ctx) {
  if (!pat->has_turb) return 0;
  return pat->turb.amount.x *
         noise_turbulence(p, &pat->turb, pattern_noise_gen(pat, ctx));
}

static double spiral1(vec3 p, const pattern *pat, const pattern_ctx *ctx) {
  double rad = sqrt(p.x * p.x + p.y * p.y);
  double phi = spiral_angle(p.x, p.y, rad);
  return p.z + rad + pat->u.arms * phi / (2 * M_PI) +
         own_turbulence(p, pat, ctx);
}

static double spiral2(vec3 p, const pattern *pat, const pattern_ctx *ctx) {
  double rad = sqrt(p.x * p.x + p.y * p.y);
  double phi = spiral_angle(p.x, p.y, rad);
  double t = noise_triangle_wave(p.z + rad + pat->u.arms * phi / (2 * M_PI) +
                                 own_turbulence(p, pat, ctx));
  return noise_triangle_wave(rad) + t;
}

/* ---- Noise-based patterns (scry's noise) --------------------------- */

static double marble(vec3 p, const pattern *pat, const pattern_ctx *ctx) {
  return p.x + own_turbulence(p, pat, ctx);
}

static double wood(vec3 p, const pattern *pat) {
  double x = p.x, y = p.y;
  if (pat->has_turb) {
    vec3 t = noise_dturbulence(p, &pat->turb);
    x += noise_cycloidal((p.x + t.x) * pat->turb.amount.x);
    y += noise_cycloidal((p.y + t.y) * pat->turb.amount.y);
  }
  return sqrt(x * x + y * y);
}

static double agate(vec3 p, const pattern *pat, const pattern_ctx *ctx) {
  double t = pat->u.agate_turb *
             noise_turbulence(p, &pat->turb, pattern_noise_gen(pat, ctx));
  double n = 0.5 * (noise_cycloidal(1.3 * t + 1.1 * p.z) + 1.0);
  if (n < 0) return 0;
  return pow(fmin(1.0, n), 0.77);
}

/* granite: six octaves of folded noise, each twice the frequency and
 * half the weight of the one before, at four times the scale. */
static double granite(vec3 p, int gen) {
  double sum = 0, freq = 1;
  for (int i = 0; i < 6; i++, freq *= 2) {
    double n = noise_value(v3_scale(p, 4.0 * freq), gen), t;
    if (gen == NOISE_ORIGINAL) {
      t = fabs(0.5 - n);
    } else {
      t = fabs(1.0 - 2.0 * n);
      if (t > 0.5) t = 0.5;
    }
    sum += t / freq;
  }
  return sum;
}

/* wrinkles: ten octaves of noise (lambda 2, omega 0.5), halved. */
static double wrinkles(vec3 p, int gen) {
  bool stretch = gen > NOISE_ORIGINAL;
  double n = noise_value(p, gen);
  double v = stretch ? fmin(fmax(2 * n - 0.5, 0), 1) : n;
  double lambda = 2, omega = 0.5;
  for (int i = 1; i < 10; i++) {
    n = noise_value(v3_scale(p, lambda), gen);
    v += omega * (stretch ? fmin(fmax(2 * n - 0.5, 0), 1) : n);
    lambda *= 2;
    omega *= 0.5;
  }
  return v / 2.0;
}

static double cells(vec3 p) {
  return noise_cell_value((int)floor(p.x + PAT_EPSILON),
                          (int)floor(p.y + PAT_EPSILON),
                          (int)floor(p.z + PAT_EPSILON));
}

vec3 pattern_cell_point(int ix, int iy, int iz) {
  return noise_cell_nucleus(ix, iy, iz);
}

/* The distance of a difference vector in crackle's metric, before the
 * final root. */
static double metric_sum(vec3 d, double m) {
  if (m == 2) return v3_dot(d, d);
  if (m == 1) return fabs(d.x) + fabs(d.y) + fabs(d.z);
  return pow(fabs(d.x), m) + pow(fabs(d.y), m) + pow(fabs(d.z), m);
}

static double metric_root(double s, double m) {
  return m == 2 ? sqrt(s) : m == 1 ? s : pow(s, 1.0 / m);
}

/* crackle: the Voronoi diagram of one random point per unit cell.  The
 * three nearest points are looked for among the 81 cells a "knight's
 * move" away (POV-Ray's neighbourhood); form weighs their distances. */
static double crackle(vec3 p, const pattern *pat, const pattern_ctx *ctx) {
  int fx = (int)floor(p.x - PAT_EPSILON), fy = (int)floor(p.y - PAT_EPSILON),
      fz = (int)floor(p.z - PAT_EPSILON);
  double m = pat->u.crackle.metric;
  double d[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  vec3 nearest = v3(0, 0, 0);
  for (int ax = -2; ax <= 2; ax++)
    for (int ay = -2; ay <= 2; ay++)
      for (int az = -2; az <= 2; az++) {
        if ((abs(ax) == 2) + (abs(ay) == 2) + (abs(az) == 2) > 1) continue;
        vec3 c = pattern_cell_point(fx + ax, fy + ay, fz + az);
        double s = metric_sum(v3_sub(c, p), m);
        if (s < d[0]) {
          d[2] = d[1], d[1] = d[0], d[0] = s, nearest = c;
        } else if (s < d[1]) {
          d[2] = d[1], d[1] = s;
        } else if (s < d[2]) {
          d[2] = s;
        }
      }
  double off = pat->u.crackle.offset;
  if (off != 0) {
    double add = m == 2 ? off * off : m == 1 ? off : pow(off, m);
    for (int i = 0; i < 3; i++) d[i] += add;
  }
  double tf;
  if (pat->u.crackle.solid) {
    tf = noise_value(nearest, pattern_noise_gen(pat, ctx));
  } else {
    vec3 f = pat->u.crackle.form;
    tf = f.x * metric_root(d[0], m) + f.y * metric_root(d[1], m) +
         f.z * metric_root(d[2], m);
  }
  return fmax(fmin(tf, 1.0), 0.0);
}

static int n_waves(const pattern_ctx *c) {
  return c && c->n_waves > 0 ? c->n_waves : NOISE_WAVES_DEFAULT;
}

static double ripples(vec3 p, const pattern *pat, const pattern_ctx *c) {
  double sum = 0;
  int n = n_waves(c);
  for (int i = 0; i < n; i++) {
    double len = v3_len(v3_sub(p, noise_wave_source(i)));
    if (len == 0) len = 1;
    sum += noise_cycloidal(len * pat->frequency + pat->phase);
  }
  return 0.5 * (1.0 + sum / n);
}

static double waves(vec3 p, const pattern *pat, const pattern_ctx *c) {
  double sum = 0;
  int n = n_waves(c);
  for (int i = 0; i < n; i++) {
    double len = v3_len(v3_sub(p, noise_wave_source(i)));
    if (len == 0) len = 1;
    double f = noise_wave_frequency(i);
    sum += noise_cycloidal(len * pat->frequency * f + pat->phase) / f;
  }
  return 0.2 * (2.5 + sum / n);
}

/* ---- Fractals ------------------------------------------------------- */

static double fractal_exterior(const fractal_params *f, int iters, double a,
                               double b) {
  double k = f->exterior_factor;
  switch (f->exterior) {
  case 0: return k;
  case 1: return (double)iters / f->iterations;
  case 2: return a * k;
  case 3: return b * k;
  case 4: return a * a * k;
  case 5: return b * b * k;
  case 6: return sqrt(a * a + b * b) * k;
  case 7: return (double)(iters % (unsigned)k) / k;
  case 8: return (double)(iters % (unsigned)(1 + k)) / k;
  }
  return 0;
}

static double fractal_interior(const fractal_params *f, double a, double b,
                               double mindist2) {
  double k = f->interior_factor;
  switch (f->interior) {
  case 0: return k;
  case 1: return sqrt(mindist2) * k;
  case 2: return a * k;
  case 3: return b * k;
  case 4: return a * a * k;
  case 5: return b * b * k;
  case 6: return a * a + b * b * k; /* sic: POV-Ray's precedence */
  }
  return 0;
}

/* (a + bi)^n for n >= 2, by repeated multiplication. */
static void complex_pow(double *a, double *b, int n) {
  double ra = *a, rb = *b;
  for (int i = 1; i < n; i++) {
    double t = ra * *a - rb * *b;
    rb = ra * *b + rb * *a;
    ra = t;
  }
  *a = ra, *b = rb;
}

/* mandel z -> z^n + c with c the point, julia z -> z^n + c with c fixed
 * and z starting at the point. */
static double mandel_julia(vec3 p, const fractal_params *f, bool julia) {
  double a = p.x, b = p.y;
  double cr = julia ? f->cr : p.x, ci = julia ? f->ci : p.y;
  double mindist2 = a * a + b * b;
  int col;
  for (col = 0; col < f->iterations; col++) {
    if (f->exponent == 2) {
      double a2 = a * a, b2 = b * b;
      b = 2.0 * a * b + ci;
      a = a2 - b2 + cr;
    } else {
      complex_pow(&a, &b, f->exponent);
      a += cr;
      b += ci;
    }
    double d2 = a * a + b * b;
    if (d2 < mindist2) mindist2 = d2;
    if (d2 > FRACTAL_ESCAPE) return fractal_exterior(f, col, a, b);
  }
  return fractal_interior(f, a, b, mindist2);
}

/* magnet 1 and 2 (mandel or julia type): POV-Ray's rational iterations. */
static void magnet_step(int type, double *a, double *b, double cr, double ci) {
  double a0 = *a, b0 = *b, a2 = a0 * a0, b2 = b0 * b0;
  double t1r, t1i, t2r, t2i;
  if (type == 1) {
    t1r = a2 - b2 + cr - 1;
    t1i = 2 * a0 * b0 + ci;
    t2r = 2 * a0 + cr - 2;
    t2i = 2 * b0 + ci;
  } else {
    double c1r = cr - 1, c2r = cr - 2;
    double c1c2r = c1r * c2r - ci * ci, c1c2i = (c1r + c2r) * ci;
    t1r = a2 * a0 - 3 * a0 * b2 + 3 * (a0 * c1r - b0 * ci) + c1c2r;
    t1i = 3 * a2 * b0 - b2 * b0 + 3 * (a0 * ci + b0 * c1r) + c1c2i;
    t2r = 3 * (a2 - b2) + 3 * (a0 * c2r - b0 * ci) + c1c2r + 1;
    t2i = 6 * a0 * b0 + 3 * (a0 * ci + b0 * c2r) + c1c2i;
  }
  double d = t2r * t2r + t2i * t2i;
  double qa = (t1r * t2r + t1i * t2i) / d, qb = (t1i * t2r - t1r * t2i) / d;
  *b = 2 * qa * qb;
  *a = qa * qa - qb * qb;
}

static double magnet(vec3 p, const fractal_params *f) {
  double a = 0, b = 0, cr = p.x, ci = p.y, mindist2 = MAGNET_ESCAPE;
  if (f->magnet_julia) {
    a = p.x, b = p.y, cr = f->cr, ci = f->ci;
    mindist2 = a * a + b * b;
  }
  for (int col = 0; col < f->iterations; col++) {
    magnet_step(f->magnet, &a, &b, cr, ci);
    double d2 = a * a + b * b;
    if (d2 < mindist2) mindist2 = d2;
    double am1 = a - 1;
    if (d2 > MAGNET_ESCAPE || am1 * am1 + b * b < MAGNET_CONVERGE)
      return fractal_exterior(f, col, a, b);
  }
  return fractal_interior(f, a, b, mindist2);
}

/* ---- Patterns that look at the surface ----------------------------- */

/* slope: the angle of the normal against a direction, 0 (facing away)
 * to 1 (facing along it), mixed with an altitude gradient.  point_at
 * aims at a point given in world space: POV-Ray measures from the
 * world hit point, whatever the texture's transformations. */
static double slope(vec3 p, const pattern *pat, const pattern_ctx *ctx) {
  if (!ctx) return 0;
  double v1 = pat->u.slope.point_at
                  ? v3_dot(ctx->normal,
                           v3_norm(v3_sub(pat->u.slope.direction, ctx->world)))
                  : v3_dot(ctx->normal, pat->u.slope.direction);
  v1 = fmax(-1.0, fmin(1.0, v1));
  v1 = (asin(v1) / M_PI * 2 + 1.0) * 0.5;
  if (pat->u.slope.width != 0)
    v1 = (v1 - pat->u.slope.low) / pat->u.slope.width;
  if (pat->u.slope.alt_len == 0) {
    if (v1 == 1.0) return v1 - PAT_EPSILON;
    return v1 < 0 ? 1.0 + fmod(v1, 1.0) : fmod(v1, 1.0);
  }
  double v2 = v3_dot(p, pat->u.slope.altitude);
  if (pat->u.slope.alt_width != 0)
    v2 = (v2 - pat->u.slope.alt_low) / pat->u.slope.alt_width;
  double v = pat->u.slope.slope_len * v1 + pat->u.slope.alt_len * v2;
  if (v - 1.0 < PAT_EPSILON && v >= 1.0) return v - PAT_EPSILON;
  return v < 0 ? 1.0 + fmod(v, 1.0) : fmod(v, 1.0);
}

static double aoi(const pattern_ctx *ctx) {
  if (!ctx) return 0;
  double c = v3_dot(v3_norm(ctx->normal), v3_norm(ctx->dir));
  return acos(fmax(-1.0, fmin(1.0, c))) / M_PI;
}

static double function_pattern(vec3 p, const pattern *pat) {
  double args[FN_MAX_PARAMS] = {p.x, p.y, p.z};
  double v = fn_eval(pat->u.fn, args);
  return v > 1 ? fmod(v, 1.0) : v;
}

static double pigment_pattern(vec3 p, const pattern *pat,
                              const pattern_ctx *ctx) {
  bool found;
  rgbft c = pigment_eval(pat->u.pigment, p, ctx, &found);
  return found ? rgbft_grey(c) : 0;
}

/* Dispatch: one line per pattern (POV-Ray's Evaluate_TPat). */
double pattern_raw(const pattern *pat, vec3 p, const pattern_ctx *ctx) {
  int gen = pattern_noise_gen(pat, ctx);
  switch (pat->kind) {
  case PAT_AGATE: return agate(p, pat, ctx);
  case PAT_AOI: return aoi(ctx);
  case PAT_BOXED:
    return clip_density(fmax(fabs(p.x), fmax(fabs(p.y), fabs(p.z))));
  case PAT_BOZO:
  case PAT_SPOTTED:
  case PAT_BUMPS: return noise_value(p, gen);
  case PAT_BRICK: return brick(p, pat);
  case PAT_CELLS: return cells(p);
  case PAT_CHECKER: return checker(p);
  case PAT_CRACKLE: return crackle(p, pat, ctx);
  case PAT_CUBIC: return cubic(p);
  case PAT_CYLINDRICAL: return clip_density(sqrt(p.x * p.x + p.z * p.z));
  case PAT_DENTS: {
    double n = noise_value(p, gen);
    return n * n * n;
  }
  case PAT_FUNCTION: return function_pattern(p, pat);
  case PAT_GRADIENT: return gradient(p, pat->u.gradient);
  case PAT_GRANITE: return granite(p, gen);
  case PAT_HEXAGON: return hexagon(p);
  case PAT_IMAGE_PATTERN: return image_map_value(pat->u.image, p);
  case PAT_JULIA: return mandel_julia(p, &pat->u.fractal, true);
  case PAT_LEOPARD: return leopard(p);
  case PAT_MAGNET: return magnet(p, &pat->u.fractal);
  case PAT_MANDEL: return mandel_julia(p, &pat->u.fractal, false);
  case PAT_MARBLE: return marble(p, pat, ctx);
  case PAT_OBJECT:
    return pat->u.object && object_inside(pat->u.object, p) ? 1 : 0;
  case PAT_ONION: return fmod(v3_len(p), 1.0);
  case PAT_PIGMENT_PATTERN: return pigment_pattern(p, pat, ctx);
  case PAT_PLANAR: return clip_density(fabs(p.y));
  case PAT_QUILTED: return quilted(p, pat);
  case PAT_RADIAL: return radial(p);
  case PAT_RIPPLES: return ripples(p, pat, ctx);
  case PAT_SLOPE: return slope(p, pat, ctx);
  case PAT_SPHERICAL: return clip_density(v3_len(p));
  case PAT_SPIRAL1: return spiral1(p, pat, ctx);
  case PAT_SPIRAL2: return spiral2(p, pat, ctx);
  case PAT_SQUARE: return square(p);
  case PAT_TRIANGULAR: return triangular(p);
  case PAT_WAVES: return waves(p, pat, ctx);
  case PAT_WOOD: return wood(p, pat);
  case PAT_WRINKLES: return wrinkles(p, gen);
  default: return 0; /* NONE, AVERAGE, FACETS, IMAGE: not a value */
  }
}

/* Frequency, phase and wave form (POV-Ray 3.7's order and constants). */
static double shape_wave(const pattern *pat, double v) {
  if (pat->frequency != 0)
    v = fmod(v * pat->frequency + pat->phase, WAVE_MODULUS);
  if (v < 0) v -= floor(v);
  switch (pat->wave) {
  case WAVE_RAMP: return v;
  case WAVE_SINE: return (1.0 + noise_cycloidal(v)) * 0.5;
  case WAVE_TRIANGLE: return noise_triangle_wave(v);
  case WAVE_SCALLOP: return fabs(noise_cycloidal(v * 0.5));
  case WAVE_CUBIC: return v * v * (-2.0 * v + 3.0);
  case WAVE_POLY: return pow(v, pat->exponent);
  }
  return v;
}

double pattern_value(const pattern *pat, vec3 tp, const pattern_ctx *ctx) {
  return shape_wave(pat, pattern_raw(pat, tp, ctx));
}

double pattern_eval(const pattern *pat, vec3 point, const pattern_ctx *ctx) {
  return pattern_value(pat, pattern_warp(pat, point, ctx), ctx);
}
