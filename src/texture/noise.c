/* Solid noise (Perlin 1985/1989 style lattice noise) with the structure
 * and calibration of POV-Ray 3.7's, and scry's own random numbers.
 *
 * Structure (as POV-Ray's): at each corner of the unit lattice cell
 * around p sits a "wavelet": a constant c plus a gradient g, evaluated at
 * the offset d = p - corner as c + g.d.  The eight wavelets are blended
 * with the weights s(t) = t^2 (3 - 2t) of the fractions of p's
 * coordinates.  A corner's c and g are four consecutive entries of a
 * table of random numbers, starting at an index hashed from the corner.
 * The vector noise takes its three components from three such groups.
 *
 * The table and the hash are scry's: a splitmix64 stream fills the table,
 * a 32-bit integer mix hashes the corner.  The raw noise is then moved
 * onto POV-Ray's raw distribution (its mean and spread, measured over
 * millions of points, see RAW_* below) before each generator's range
 * correction, so that colour maps written for POV-Ray's noise land on
 * the same share of the pattern. */
#include "texture/noise.h"

#include <math.h>
#include <stdbool.h>

/* 256 starting indices, each reading up to 11 entries on (vector noise:
 * components at +0, +4 and +8, each four entries long). */
#define TABLE_SIZE   267
#define TABLE_STARTS 256

static double table[TABLE_SIZE];
static bool ready;

/* POV-Ray's raw noise (before its generators' corrections) has mean
 * -0.0191481 and standard deviation 0.256828 over space (the figures
 * POV-Ray's noise code gives for its table).  Ours, measured over 4
 * million points (tests/unit/test_noise.c checks them again), is moved
 * onto those by an affine map. */
#define POV_RAW_MEAN -0.0191481
#define POV_RAW_SD   0.256828
#define RAW_MEAN     -0.01903
#define RAW_SD       0.25343

/* Generator 2's correction maps POV-Ray's raw range [-1.05242, 0.988997]
 * onto [0, 1]; generator 1 adds 0.5; both clip.  (POV-Ray's values.) */
#define RANGE_LOW   1.05242
#define RANGE_SCALE 0.48985582

static uint64_t splitmix64(uint64_t *state) {
  uint64_t z = (*state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/* Uniform in [-1, 1). */
static double signed_unit(uint64_t *state) {
  return (double)(splitmix64(state) >> 11) / 4503599627370496.0 - 1.0;
}

/* The wave centres: POV-Ray's own, the unit vectors of its vector noise at
 * <i, 0, 0>, measured (wave_centres.c) and divided by their length once.
 * Their frequencies come from POV-Ray's linear congruential sequence,
 * started where POV-Ray starts it.  Both match POV-Ray exactly, so ripples
 * and waves are the same pixel for pixel although the noise is not. */
static vec3 wave_centre[NOISE_WAVES_MAX];

static void wave_centres_init(void) {
  for (int i = 0; i < NOISE_WAVES_MAX; i++) {
    const double *c = noise_pov_wave_centres[i];
    double l = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    wave_centre[i] = v3(c[0] / l, c[1] / l, c[2] / l);
  }
}

void noise_init(void) {
  if (ready) return;
  uint64_t s = 0x5C7E5C7E2024ULL;
  for (int i = 0; i < TABLE_SIZE; i++) table[i] = signed_unit(&s);
  wave_centres_init();
  ready = true;
}

static uint32_t mix32(uint32_t h) {
  h ^= h >> 16;
  h *= 0x7FEB352DU;
  h ^= h >> 15;
  h *= 0x846CA68BU;
  h ^= h >> 16;
  return h;
}

static uint32_t hash3(uint32_t x, uint32_t y, uint32_t z) {
  uint32_t h = mix32((uint32_t)x * 0x8DA6B343U);
  h = mix32(h ^ ((uint32_t)y * 0xD8163841U));
  return mix32(h ^ ((uint32_t)z * 0xCB1AB31FU));
}

static double scurve(double t) {
  return t * t * (3.0 - 2.0 * t);
}

/* The lattice cell of p and the blend weights of its eight corners. */
typedef struct cell {
  uint32_t ix, iy, iz; /* the lattice point, modulo 2^32 as the hash reads it */
  double fx, fy, fz;   /* fractions, 0..1 */
  double w[8];         /* corner (i&1, i>>1&1, i>>2&1) */
} cell;

/* A lattice coordinate modulo 2^32, also far out (and for NaN or an
 * infinity, 0), where converting it to an int would be undefined. */
static uint32_t lattice(double f) {
  if (f >= -2147483648.0 && f < 2147483648.0) return (uint32_t)(int32_t)f;
  if (!isfinite(f)) return 0;
  double m = fmod(f, 4294967296.0);
  return (uint32_t)(m < 0 ? m + 4294967296.0 : m);
}

static void locate(vec3 p, cell *c) {
  double x = floor(p.x), y = floor(p.y), z = floor(p.z);
  c->ix = lattice(x), c->iy = lattice(y), c->iz = lattice(z);
  c->fx = p.x - x, c->fy = p.y - y, c->fz = p.z - z;
  double sx = scurve(c->fx), sy = scurve(c->fy), sz = scurve(c->fz);
  for (int i = 0; i < 8; i++)
    c->w[i] =
        (i & 1 ? sx : 1 - sx) * (i & 2 ? sy : 1 - sy) * (i & 4 ? sz : 1 - sz);
}

/* One wavelet at a corner: half the first entry plus the next three as a
 * gradient, at offset d. */
static double wavelet(const double *e, double dx, double dy, double dz) {
  return 0.5 * e[0] + e[1] * dx + e[2] * dy + e[3] * dz;
}

static double raw_noise(vec3 p) {
  cell c;
  locate(p, &c);
  double sum = 0;
  for (int i = 0; i < 8; i++) {
    int cx = i & 1, cy = (i >> 1) & 1, cz = (i >> 2) & 1;
    const double *e = table + hash3(c.ix + (uint32_t)cx, c.iy + (uint32_t)cy,
                                    c.iz + (uint32_t)cz) %
                                  TABLE_STARTS;
    sum += c.w[i] * wavelet(e, c.fx - cx, c.fy - cy, c.fz - cz);
  }
  return (sum - RAW_MEAN) * (POV_RAW_SD / RAW_SD) + POV_RAW_MEAN;
}

static double clip01(double v) {
  return v < 0 ? 0 : v > 1 ? 1 : v;
}

/* Generator 3: Perlin's gradient noise with unit gradients, scaled and
 * offset as POV-Ray scales its own (0.5 (1.59 n + 0.985)). */
static vec3 unit_gradient(uint32_t h) {
  uint64_t s = h;
  for (;;) {
    vec3 g = v3(signed_unit(&s), signed_unit(&s), signed_unit(&s));
    double l = v3_dot(g, g);
    if (l > 1e-5 && l <= 1) return v3_scale(g, 1 / sqrt(l));
  }
}

static double perlin_noise(vec3 p) {
  cell c;
  locate(p, &c);
  double sum = 0;
  for (int i = 0; i < 8; i++) {
    int cx = i & 1, cy = (i >> 1) & 1, cz = (i >> 2) & 1;
    vec3 g = unit_gradient(
        hash3(c.ix + (uint32_t)cx, c.iy + (uint32_t)cy, c.iz + (uint32_t)cz));
    sum += c.w[i] * v3_dot(g, v3(c.fx - cx, c.fy - cy, c.fz - cz));
  }
  return clip01(0.5 * (1.59 * sum + 0.985));
}

double noise_value(vec3 p, int generator) {
  noise_init();
  if (generator == NOISE_PERLIN) return perlin_noise(p);
  double raw = raw_noise(p);
  if (generator == NOISE_ORIGINAL) return clip01(raw + 0.5);
  return clip01((raw + RANGE_LOW) * RANGE_SCALE);
}

vec3 noise_vector(vec3 p) {
  noise_init();
  cell c;
  locate(p, &c);
  double r[3] = {0, 0, 0};
  for (int i = 0; i < 8; i++) {
    int cx = i & 1, cy = (i >> 1) & 1, cz = (i >> 2) & 1;
    const double *e = table + hash3(c.ix + (uint32_t)cx, c.iy + (uint32_t)cy,
                                    c.iz + (uint32_t)cz) %
                                  TABLE_STARTS;
    for (int k = 0; k < 3; k++)
      r[k] += c.w[i] * wavelet(e + 4 * k, c.fx - cx, c.fy - cy, c.fz - cz);
  }
  double k = POV_RAW_SD / RAW_SD;
  return v3(r[0] * k, r[1] * k, r[2] * k);
}

/* Generators 2 and 3 stretch each octave's noise to 2n - 0.5, the first
 * one clipped to [0, 1] (POV-Ray 3.7's turbulence). */
double noise_turbulence(vec3 p, const turb_params *t, int generator) {
  bool stretch = generator > NOISE_ORIGINAL;
  double n = noise_value(p, generator);
  double value = stretch ? clip01(2 * n - 0.5) : n;
  double l = t->lambda, o = t->omega;
  for (int i = 2; i <= t->octaves; i++) {
    n = noise_value(v3_scale(p, l), generator);
    value += o * (stretch ? 2 * n - 0.5 : n);
    if (i < t->octaves) {
      l *= t->lambda;
      o *= t->omega;
    }
  }
  return value;
}

vec3 noise_dturbulence(vec3 p, const turb_params *t) {
  vec3 r = noise_vector(p);
  double l = t->lambda, o = t->omega;
  for (int i = 2; i <= t->octaves; i++) {
    r = v3_madd(r, noise_vector(v3_scale(p, l)), o);
    if (i < t->octaves) {
      l *= t->lambda;
      o *= t->omega;
    }
  }
  return r;
}

double noise_cell_random(int ix, int iy, int iz, int k) {
  uint32_t h = mix32(hash3((uint32_t)ix, (uint32_t)iy, (uint32_t)iz) ^
                     (uint32_t)(k + 1) * 0x9E3779B9U);
  return (double)h / 4294967296.0;
}

/* POV-Ray computes sin() of the fraction scaled by 50000 and back, which
 * is the fraction again: kept in that form for identical rounding. */
double noise_cycloidal(double v) {
  if (v >= 0) return sin((v - floor(v)) * 50000.0 / 50000.0 * 2 * M_PI);
  return -sin((-(v + floor(-v))) * 50000.0 / 50000.0 * 2 * M_PI);
}

double noise_triangle_wave(double v) {
  double offset = v >= 0 ? v - floor(v) : v + 1.0 + floor(fabs(v));
  return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

vec3 noise_wave_source(int i) {
  noise_init();
  return wave_centre[i];
}

double noise_wave_frequency(int i) {
  uint32_t r = (uint32_t)-560851967;
  for (int k = 0; k <= i; k++) r = r * 1812433253U + 12345U;
  return (double)((r >> 16) & 0x7FFF) * 0.000030518509476 + 0.01;
}
