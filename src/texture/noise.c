/* Solid noise (Perlin 1985/1989 style lattice noise) as POV-Ray 3.7
 * computes it, to the same bits.
 *
 * At each corner of the unit lattice cell around p sits a "wavelet": a
 * constant c plus a gradient g, evaluated at the offset d = p - corner as
 * c + g.d.  The eight wavelets are blended with the weights
 * s(t) = t^2 (3 - 2t) of the fractions of p's coordinates.  A corner's c
 * and g are four consecutive entries of a table of 267 numbers (c is half
 * the first), starting at an entry picked by hashing the corner; the
 * vector noise takes its three components from the entries 0, 4 and 8
 * further on.
 *
 * The facts, all POV-Ray's:
 * - the lattice cell of x is (int)x, or for negative x (int)(x - (1 -
 *   LATTICE_EPSILON)), so a point within LATTICE_EPSILON below an integer
 *   counts as on it;
 *   that cell, plus 10000, modulo 4096, is what the hash reads;
 * - the hash is a permutation P of 0..4095 (read twice over, 8192
 *   entries): the entry of corner (i, j, k) is P[P[P[i] ^ j] ^ k] mod 256;
 * - P is the identity shuffled from its end: for i from 4095 down to 0,
 *   i swaps with the place given by POV-Ray's linear congruential
 *   generator (started at 0) modulo 4096;
 * - the table's numbers are measured from POV-Ray itself
 *   (tests/tools/noise-table.sh makes noise_table.c);
 * - the eight corners are summed in POV-Ray's order, each wavelet as
 *   weight * (c + g.x dx + g.y dy + g.z dz) added left to right, so the
 *   sums round as POV-Ray's do. */
#include "texture/noise.h"

#include "math/povrand.h"

#include <math.h>
#include <pthread.h>
#include <stdbool.h>

#define HASH_SIZE 4096
/* the lattice cells' offset: POV-Ray's MINX */
#define LATTICE_OFFSET 10000
/* points this close below an integer count as on it */
#define LATTICE_EPSILON 1e-10
/* coordinates beyond this have no int cell (POV-Ray's conversion to int
   is undefined there); their noise is that of cell 0 */
#define LATTICE_INT_LIMIT 2e9

static uint16_t perm[2 * HASH_SIZE];

/* Generator 2's correction maps POV-Ray's raw range [-1.05242, 0.988997]
 * onto [0, 1]; generator 1 adds 0.5; both clip.  (POV-Ray's values.) */
#define RANGE_LOW   1.05242
#define RANGE_SCALE 0.48985582

static vec3 wave_centre[NOISE_WAVES_MAX];

static void perm_init(void) {
  for (int i = 0; i < HASH_SIZE; i++) perm[i] = (uint16_t)i;
  uint32_t state = 0;
  for (int i = HASH_SIZE - 1; i >= 0; i--) {
    int j = (int)(pov_lcg_next15(&state) % HASH_SIZE);
    uint16_t t = perm[i];
    perm[i] = perm[j];
    perm[j] = t;
  }
  for (int i = 0; i < HASH_SIZE; i++) perm[HASH_SIZE + i] = perm[i];
}

static void solid_init(void);
static void cell_rands_init(void);
static vec3 vector_noise(vec3 p);

/* set once the tables are filled: the evaluators' check is one load */
static bool tables_ready;

static void noise_setup(void) {
  perm_init();
  solid_init();
  cell_rands_init();
  /* the wave centres: the vector noise at <i, 0, 0>, made unit vectors */
  for (int i = 0; i < NOISE_WAVES_MAX; i++)
    wave_centre[i] = v3_norm(vector_noise(v3(i, 0, 0)));
  __atomic_store_n(&tables_ready, true, __ATOMIC_RELEASE);
}

/* once, whichever thread asks first */
void noise_init(void) {
  static pthread_once_t once = PTHREAD_ONCE_INIT;
  pthread_once(&once, noise_setup);
}

/* noise_init for the evaluators, which run per point */
static inline void ready(void) {
  if (!__atomic_load_n(&tables_ready, __ATOMIC_ACQUIRE)) noise_init();
}

static double scurve(double t) {
  return t * t * (3.0 - 2.0 * t);
}

/* The lattice cell of one coordinate: *cell as the hash reads it (0..4095),
 * the return value the fraction (in [0, 1), or just below 0 within the
 * epsilon).  Far out, where the cell does not fit an int, the fraction is
 * 0 (POV-Ray's conversion is undefined there). */
static double lattice(double x, int *cell) {
  if (!(x > -LATTICE_INT_LIMIT && x < LATTICE_INT_LIMIT)) {
    *cell = 0;
    return 0;
  }
  int t = x >= 0 ? (int)x : (int)(x - (1 - LATTICE_EPSILON));
  *cell = (t + LATTICE_OFFSET) & (HASH_SIZE - 1);
  return x - t;
}

/* The table entry of corner (i, j, k) of the hash's lattice (each 0..4096). */
static inline int entry(int i, int j, int k) {
  return perm[perm[perm[i] ^ j] ^ k] & 0xFF;
}

int noise_lattice_entry(int x, int y, int z) {
  ready();
  int i, j, k;
  lattice(x, &i), lattice(y, &j), lattice(z, &k);
  return entry(i, j, k);
}

/* The lattice cell of p, its fractions and the blend weights. */
typedef struct cell {
  int ix, iy, iz;
  double fx, fy, fz;
  double sx, sy, sz, tx, ty, tz;
} cell;

static void locate(vec3 p, cell *c) {
  c->fx = lattice(p.x, &c->ix);
  c->fy = lattice(p.y, &c->iy);
  c->fz = lattice(p.z, &c->iz);
  c->sx = scurve(c->fx), c->sy = scurve(c->fy), c->sz = scurve(c->fz);
  c->tx = 1 - c->sx, c->ty = 1 - c->sy, c->tz = 1 - c->sz;
}

/* One wavelet at a corner, with its weight w: table entries e on. */
static inline double wavelet(int e, double w, double dx, double dy, double dz) {
  const double *r = noise_pov_table + e;
  return w * (r[0] * 0.5 + r[1] * dx + r[2] * dy + r[3] * dz);
}

/* The scalar noise sums the eight corners in the order of their bits
 * (1 x, 2 y, 4 z); the vector noise, as POV-Ray, in this order: */
static const int vector_order[8] = {0, 1, 3, 2, 6, 7, 5, 4};

/* corner n's table entry, weight and offsets */
static inline int corner(const cell *c, int n, double *w, double d[3]) {
  int cx = n & 1, cy = n >> 1 & 1, cz = n >> 2 & 1;
  double wxy = (cx ? c->sx : c->tx) * (cy ? c->sy : c->ty);
  *w = wxy * (cz ? c->sz : c->tz);
  d[0] = cx ? c->fx - 1 : c->fx;
  d[1] = cy ? c->fy - 1 : c->fy;
  d[2] = cz ? c->fz - 1 : c->fz;
  return entry(c->ix + cx, c->iy + cy, c->iz + cz);
}

static double raw_noise(vec3 p) {
  cell c;
  locate(p, &c);
  double sum = 0;
  for (int i = 0; i < 8; i++) {
    double w, d[3];
    int e = corner(&c, i, &w, d);
    double v = wavelet(e, w, d[0], d[1], d[2]);
    sum = i ? sum + v : v;
  }
  return sum;
}

static double clip01(double v) {
  return v < 0 ? 0 : v > 1 ? 1 : v;
}

/* Generator 3: Perlin's gradient noise, POV-Ray's: 2048 unit gradients
 * (components from POV-Ray's generator started at 1, (n mod 4096 - 2048)
 * / 2048, kept when their squared length is in [SOLID_MIN_LENGTH2, 1]) and a
 * permutation of them (the identity, its entries 2048, 2046, ... 2 each
 * swapped with the place the generator gives modulo 2048), both read
 * twice over; coordinates are moved by SOLID_ROLLOVER before their
 * cell is taken; the blend is linear interpolation by the s-curve of the
 * fractions; the result is 0.5 (1.59 n + 0.985), clipped. */
#define SOLID_N        2048
#define SOLID_ROLLOVER 10000000.023157213
/* gradients shorter than this (squared) are drawn again: too short to
   point anywhere once normalised */
#define SOLID_MIN_LENGTH2 1.0e-5

static int solid_perm[2 * (SOLID_N + 1)];
static vec3 solid_grad[2 * (SOLID_N + 1)];

static void solid_init(void) {
  uint32_t state = 1;
  for (int i = 0; i < SOLID_N; i++) {
    double g[3], l;
    do {
      for (int k = 0; k < 3; k++)
        g[k] =
            (double)((int)(pov_lcg_next15(&state) % (2 * SOLID_N)) - SOLID_N) /
            SOLID_N;
      l = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    } while (l > 1.0 || l < SOLID_MIN_LENGTH2);
    double n = sqrt(l);
    solid_grad[i] = v3(g[0] / n, g[1] / n, g[2] / n);
  }
  for (int i = 0; i < SOLID_N; i++) solid_perm[i] = i;
  solid_perm[SOLID_N] = 0;
  for (int i = SOLID_N; i > 0; i -= 2) {
    int k = solid_perm[i];
    int j = (int)(pov_lcg_next15(&state) % SOLID_N);
    solid_perm[i] = solid_perm[j];
    solid_perm[j] = k;
  }
  for (int i = 0; i < SOLID_N + 2; i++) {
    solid_perm[SOLID_N + i] = solid_perm[i];
    solid_grad[SOLID_N + i] = solid_grad[i];
  }
}

/* one coordinate's two cells and offsets */
static void solid_setup(double x, int *b0, int *b1, double *r0, double *r1) {
  double t = x + SOLID_ROLLOVER;
  double f = floor(t);
  int it = f > -LATTICE_INT_LIMIT && f < LATTICE_INT_LIMIT ? (int)f : 0;
  *b0 = it & (SOLID_N - 1);
  *b1 = (*b0 + 1) & (SOLID_N - 1);
  *r0 = t - it;
  *r1 = *r0 - 1.0;
}

static inline double lerp(double t, double a, double b) {
  return a + t * (b - a);
}

static inline double solid_at(int g, double rx, double ry, double rz) {
  vec3 q = solid_grad[g];
  return rx * q.x + ry * q.y + rz * q.z;
}

static double perlin_noise(vec3 p) {
  int bx0, bx1, by0, by1, bz0, bz1;
  double rx0, rx1, ry0, ry1, rz0, rz1;
  solid_setup(p.x, &bx0, &bx1, &rx0, &rx1);
  solid_setup(p.y, &by0, &by1, &ry0, &ry1);
  solid_setup(p.z, &bz0, &bz1, &rz0, &rz1);
  int i = solid_perm[bx0], j = solid_perm[bx1];
  int b00 = solid_perm[i + by0], b10 = solid_perm[j + by0];
  int b01 = solid_perm[i + by1], b11 = solid_perm[j + by1];
  double sx = scurve(rx0), sy = scurve(ry0), sz = scurve(rz0);
  double a = lerp(sx, solid_at(b00 + bz0, rx0, ry0, rz0),
                  solid_at(b10 + bz0, rx1, ry0, rz0));
  double b = lerp(sx, solid_at(b01 + bz0, rx0, ry1, rz0),
                  solid_at(b11 + bz0, rx1, ry1, rz0));
  double c = lerp(sy, a, b);
  a = lerp(sx, solid_at(b00 + bz1, rx0, ry0, rz1),
           solid_at(b10 + bz1, rx1, ry0, rz1));
  b = lerp(sx, solid_at(b01 + bz1, rx0, ry1, rz1),
           solid_at(b11 + bz1, rx1, ry1, rz1));
  double d = lerp(sy, a, b);
  return clip01(0.5 * (1.59 * lerp(sz, c, d) + 0.985));
}

double noise_value(vec3 p, int generator) {
  ready();
  if (generator == NOISE_PERLIN) return perlin_noise(p);
  double raw = raw_noise(p);
  if (generator == NOISE_ORIGINAL) return clip01(raw + 0.5);
  return clip01((raw + RANGE_LOW) * RANGE_SCALE);
}

static vec3 vector_noise(vec3 p) {
  cell c;
  locate(p, &c);
  double r[3] = {0, 0, 0};
  for (int i = 0; i < 8; i++) {
    double w, d[3];
    int e = corner(&c, vector_order[i], &w, d);
    for (int k = 0; k < 3; k++) {
      double v = wavelet(e + 4 * k, w, d[0], d[1], d[2]);
      r[k] = i ? r[k] + v : v;
    }
  }
  return v3(r[0], r[1], r[2]);
}

vec3 noise_vector(vec3 p) {
  ready();
  return vector_noise(p);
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

/* The random numbers of the cell patterns: POV-Ray's sequence of them is
 * the Mersenne Twister MT19937 (Matsumoto and Nishimura 1998) from its
 * standard seed 5489, each 32-bit output over 2^32; a cell reads the
 * entries from its hash on.  (Checked against POV-Ray's cells pattern.) */
#define CELL_RANDS (HASH_SIZE + 2)
static double cell_rand[CELL_RANDS];

static void cell_rands_init(void) {
  uint32_t mt[624];
  mt[0] = 5489U;
  for (int i = 1; i < 624; i++)
    mt[i] = 1812433253U * (mt[i - 1] ^ (mt[i - 1] >> 30)) + (uint32_t)i;
  int next = 624;
  for (int n = 0; n < CELL_RANDS; n++) {
    if (next == 624) {
      for (int k = 0; k < 624; k++) {
        uint32_t y = (mt[k] & 0x80000000U) | (mt[(k + 1) % 624] & 0x7FFFFFFFU);
        mt[k] = mt[(k + 397) % 624] ^ (y >> 1) ^ (y & 1 ? 0x9908B0DFU : 0);
      }
      next = 0;
    }
    uint32_t y = mt[next++];
    y ^= y >> 11;
    y ^= (y << 7) & 0x9D2C5680U;
    y ^= (y << 15) & 0xEFC60000U;
    y ^= y >> 18;
    cell_rand[n] = y / 4294967296.0;
  }
}

/* POV-Ray's hash of an integer cell, 0..4095 */
static inline int cell_hash(int x, int y, int z) {
  return perm[perm[perm[x & (HASH_SIZE - 1)] ^ (y & (HASH_SIZE - 1))] ^
              (z & (HASH_SIZE - 1))];
}

double noise_cell_value(int ix, int iy, int iz) {
  ready();
  return cell_rand[cell_hash(ix, iy, iz)];
}

void noise_cell_rands(int ix, int iy, int iz, double r[3]) {
  ready();
  const double *c = cell_rand + cell_hash(ix, iy, iz);
  r[0] = c[0], r[1] = c[1], r[2] = c[2];
}

vec3 noise_cell_nucleus(int ix, int iy, int iz) {
  double r[3];
  noise_cell_rands(ix, iy, iz, r);
  return v3(ix + r[0], iy + r[1], iz + r[2]);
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
  ready();
  return wave_centre[i];
}

/* POV-Ray's wave frequencies: its generator's 15-bit numbers (started at
 * -560851967) scaled to [0, 1], plus this least frequency */
#define WAVE_FREQUENCY_SCALE 0.000030518509476
#define WAVE_FREQUENCY_MIN   0.01

double noise_wave_frequency(int i) {
  uint32_t state = (uint32_t)-560851967;
  unsigned r = 0;
  for (int k = 0; k <= i; k++) r = pov_lcg_next15(&state);
  return (double)r * WAVE_FREQUENCY_SCALE + WAVE_FREQUENCY_MIN;
}
