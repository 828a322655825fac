/* Unit tests: patterns, wave forms, warps and colour maps
 * (src/texture/).  Each pattern function at chosen points against the
 * value worked out by hand from its definition (POV-Ray reference
 * 3.4.7); the wave forms and frequency/phase on a gradient; the repeat
 * warp; colour-map blending (between entries, before the first, after
 * the last, at sharp edges, filter and transmit); and the noise
 * generator's range and calibration against POV-Ray's published mean and
 * spread of its noise. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

#include <math.h>

#include "texture/material.h"
#include "texture/noise.h"
#include "texture/pattern.h"
#include "texture/warp.h"

/* Hand values are exact up to the double rounding of sin, sqrt and the
 * like: a few ulps of numbers near 1. */
#define T_EPS 1e-12

static void near(double got, double want, double eps) {
  if (!(fabs(got - want) <= eps))
    fail_msg("%.17g is not %.17g (+-%g)", got, want, eps);
}

static pattern pat(pattern_kind kind) {
  pattern p;
  pattern_init(&p, kind);
  return p;
}

static double at(const pattern *p, double x, double y, double z) {
  return pattern_eval(p, v3(x, y, z), NULL);
}

/* ---- Discrete patterns ---------------------------------------------- */

/* checker: the parity of floor(x) + floor(y) + floor(z). */
static void test_checker(void **state) {
  (void)state;
  pattern p = pat(PAT_CHECKER);
  near(at(&p, 0.5, 0.5, 0.5), 0, 0);
  near(at(&p, 1.5, 0.5, 0.5), 1, 0);
  near(at(&p, 1.5, 1.5, 0.5), 0, 0);
  near(at(&p, -0.5, 0.5, 0.5), 1, 0);  /* floor(-0.5) = -1: odd */
  near(at(&p, -0.5, -0.5, 0.5), 0, 0); /* -2: even */
}

/* square: four values over the unit squares of x-z, period 2. */
static void test_square(void **state) {
  (void)state;
  pattern p = pat(PAT_SQUARE);
  near(at(&p, 0.5, 7, 0.5), 0, 0);
  near(at(&p, 0.5, 7, 1.5), 1, 0);
  near(at(&p, 1.5, 7, 1.5), 2, 0);
  near(at(&p, 1.5, 7, 0.5), 3, 0);
  near(at(&p, 2.5, 7, 2.5), 0, 0); /* the period */
}

/* cubic: which of the six pyramids around the half-axes holds the point,
 * in the order +x, +y, +z, -x, -y, -z. */
static void test_cubic(void **state) {
  (void)state;
  pattern p = pat(PAT_CUBIC);
  near(at(&p, 1, 0.5, 0.2), 0, 0);
  near(at(&p, 0.1, 2, -0.3), 1, 0);
  near(at(&p, 0.1, 0.2, 3), 2, 0);
  near(at(&p, -1, 0.5, 0.5), 3, 0);
  near(at(&p, 0.1, -2, 0.3), 4, 0);
  near(at(&p, 0, 0, -1), 5, 0);
}

/* hexagon: three colours of hexagons in the x-z plane, colour 0 centred
 * at the origin, the centres 0.866 (sqrt 3 / 2) apart in z and 1.5 in x
 * on alternate columns; neighbouring hexagons differ. */
static void test_hexagon(void **state) {
  (void)state;
  pattern p = pat(PAT_HEXAGON);
  double h = sqrt(3.0) / 2;
  double origin = at(&p, 0, 0, 0);
  double up = at(&p, 0, 0, 2 * h);
  double right_up = at(&p, 1.5, 0, h), right_down = at(&p, 1.5, 0, -h);
  near(origin, 0, 0);
  /* a hexagon's whole inside has its centre's colour */
  near(at(&p, 0.2, 0, 0.3), origin, 0);
  near(at(&p, 1.5 - 0.2, 0, h + 0.1), right_up, 0);
  /* the three around a vertex are the three colours */
  if (origin == up || origin == right_up || up == right_up)
    fail_msg("hexagons around a vertex share a colour: %g %g %g", origin, up,
             right_up);
  if (right_up == right_down || origin == right_down)
    fail_msg("neighbouring hexagons share a colour: %g %g %g", origin, right_up,
             right_down);
  /* the pattern repeats every 3 hexagons along z */
  near(at(&p, 0, 0, 6 * h), origin, 0);
}

/* brick: 1 in a brick, 0 in the mortar; default bricks 8 x 3 x 4.5 with
 * mortar 0.5, courses offset by half a brick. */
static void test_brick(void **state) {
  (void)state;
  pattern p = pat(PAT_BRICK);
  near(at(&p, 4, 1.5, 1), 1, 0);    /* inside the first course */
  near(at(&p, 4, -0.2, 1), 0, 0);   /* the mortar between courses */
  near(at(&p, -0.2, 1.5, 1), 0, 0); /* the joint at x = 0 */
  /* the next course is offset by half a brick: its joint is at x = 4 */
  near(at(&p, -0.2, 4.5, 1), 1, 0);
  near(at(&p, 3.8, 4.5, 1), 0, 0);
}

/* ---- Continuous patterns ---------------------------------------------- */

static void test_gradient(void **state) {
  (void)state;
  pattern p = pat(PAT_GRADIENT);
  p.u.gradient = v3(1, 0, 0);
  near(at(&p, 0.25, 5, 5), 0.25, T_EPS);
  near(at(&p, 1.75, 0, 0), 0.75, T_EPS);
  near(at(&p, -0.25, 0, 0), 0.75, T_EPS); /* below 0: the fraction */
  p.u.gradient = v3_norm(v3(0, 2, 0));
  near(at(&p, 9, 0.3, 9), 0.3, T_EPS);
}

/* spherical, cylindrical, planar, boxed: 1 - distance (from the origin,
 * the y axis, the x-z plane, by the largest coordinate), 0 beyond 1. */
static void test_distance_patterns(void **state) {
  (void)state;
  pattern p = pat(PAT_SPHERICAL);
  near(at(&p, 0.3, 0.4, 0), 0.5, T_EPS);
  near(at(&p, 1, 1, 1), 0, 0);
  p = pat(PAT_CYLINDRICAL);
  near(at(&p, 0.3, 9, 0.4), 0.5, T_EPS);
  near(at(&p, 0.6, -5, 0.8), 0, T_EPS);
  p = pat(PAT_PLANAR);
  near(at(&p, 7, 0.25, -3), 0.75, T_EPS);
  near(at(&p, 7, -0.25, -3), 0.75, T_EPS);
  p = pat(PAT_BOXED);
  near(at(&p, 0.2, -0.7, 0.5), 0.3, T_EPS);
}

/* onion: the fraction of the distance from the origin. */
static void test_onion(void **state) {
  (void)state;
  pattern p = pat(PAT_ONION);
  near(at(&p, 0.3, 0.4, 0), 0.5, T_EPS);
  near(at(&p, 0, 1.2, 1.6), 0, T_EPS); /* distance 2 */
  near(at(&p, 0, 0, 2.25), 0.25, T_EPS);
}

/* ripples and waves over POV-Ray's ten wave centres: the values POV-Ray
 * 3.7's own pattern functions give at these points (function { pattern {
 * ripples } } and so on, printed with #debug to 12 digits).  The first
 * centre is POV-Ray's vector noise at the origin, made a unit vector. */
static void test_ripples_waves(void **state) {
  (void)state;
  vec3 c0 = noise_wave_source(0);
  near(c0.x, -0.604378213258, 1e-12);
  near(c0.y, 0.492048408034, 1e-12);
  near(c0.z, -0.626590248480, 1e-12);
  pattern p = pat(PAT_RIPPLES);
  near(at(&p, 0.3, 0.2, 0.1), 0.729252126974, 1e-12);
  p.frequency = 3;
  p.phase = 0.25;
  near(at(&p, -1.7, 0.4, 2.5), 0.168250458330, 1e-12);
  p = pat(PAT_WAVES);
  near(at(&p, 0.3, 0.2, 0.1), 0.724810307741, 1e-12);
  near(at(&p, -1.7, 0.4, 2.5), 0.372927083899, 1e-12);
}

/* leopard: ((sin x + sin y + sin z) / 3)^2. */
static void test_leopard(void **state) {
  (void)state;
  pattern p = pat(PAT_LEOPARD);
  near(at(&p, M_PI_2, M_PI_2, M_PI_2), 1, T_EPS);
  near(at(&p, M_PI_2, -M_PI_2, 0), 0, T_EPS);
  near(at(&p, M_PI / 6, 0, 0), 1.0 / 36, T_EPS);
}

/* radial: the angle about y from -z, through -x, as a fraction of a
 * turn (0.25 + (atan2(x, z) + pi) / 2 pi, and the fraction of that). */
static void test_radial(void **state) {
  (void)state;
  pattern p = pat(PAT_RADIAL);
  near(at(&p, 0, 0, 1), 0.75, T_EPS);
  near(at(&p, -1, 3, 0), 0.5, T_EPS);
  near(at(&p, 0, 0, -1), 0.25, 1e-4); /* 1.25 through the wave's modulus */
  near(at(&p, 1, -2, 0), 1.0, T_EPS);
}

/* spiral1 and spiral2 (raw values, before their triangle wave): z plus
 * the distance from the z axis plus arms times the angle from -y. */
static void test_spirals(void **state) {
  (void)state;
  pattern p = pat(PAT_SPIRAL1);
  p.u.arms = 1;
  near(pattern_raw(&p, v3(0, -1, 0), NULL), 1, T_EPS);
  near(pattern_raw(&p, v3(1, 0, 0), NULL), 1.25, T_EPS);
  near(pattern_raw(&p, v3(0, 2, 0.5), NULL), 3.0, T_EPS);
  p.u.arms = 3;
  near(pattern_raw(&p, v3(1, 0, 0), NULL), 1.75, T_EPS);
  /* spiral2: the triangle waves of the radius and of spiral1's value */
  p = pat(PAT_SPIRAL2);
  p.u.arms = 1;
  /* at (0.25, 0, 0): tw(0.25) + tw(0.25 + 1/4) = 0.5 + 1 */
  near(pattern_raw(&p, v3(0.25, 0, 0), NULL), 1.5, T_EPS);
}

/* marble and wood without turbulence: x, and the distance from the z
 * axis, each through a triangle wave. */
static void test_marble_wood(void **state) {
  (void)state;
  pattern p = pat(PAT_MARBLE);
  near(at(&p, 0.25, 3, 3), 0.5, T_EPS);
  near(at(&p, 0.5, 3, 3), 1, T_EPS);
  /* above 1, POV-Ray takes values modulo 1.00001 before the wave */
  near(at(&p, 1.75, 3, 3), 2 * (1 - (1.75 - 1.00001)), T_EPS);
  p = pat(PAT_WOOD);
  near(at(&p, 0.3, 0.4, 9), 1, T_EPS); /* radius 0.5 */
  near(at(&p, 0.6, 0.8, 9), 0, T_EPS); /* radius 1 */
}

/* quilted: 0 at the centre of each cell, rising to the corners. */
static void test_quilted(void **state) {
  (void)state;
  pattern p = pat(PAT_QUILTED);
  near(at(&p, 0.5, 0.5, 0.5), 0, T_EPS);
  near(at(&p, 3.5, -1.5, 2.5), 0, T_EPS);
  near(pattern_quilt_cubic(0, 1, 1), 0, T_EPS);
  /* with both controls 1 the curve is t^3 + 3t(1-t)^2 + 3t^2(1-t),
   * times 2/sqrt(3) */
  double t = 0.5;
  double want = (t * t * t + 3 * t * (1 - t) * (1 - t) + 3 * t * t * (1 - t)) *
                (2 / sqrt(3.0));
  near(pattern_quilt_cubic(t, 1, 1), want, 1e-9);
}

/* mandel: points inside the set take the interior value (type 0: 1),
 * points far outside escape at once (exterior type 1: iterations /
 * max). */
static void test_mandel(void **state) {
  (void)state;
  pattern p = pat(PAT_MANDEL);
  p.u.fractal.iterations = 20;
  near(at(&p, 0, 0, 0), 1, 0);
  near(at(&p, -1, 0, 0), 1, 0); /* the period-2 bulb */
  /* z starts at c; the count is of the steps taken before |z|^2 > 4:
   * c = 3+3i leaves at the first step, c = 1 goes 2, 5 (one step
   * survived), c = 0.5 goes 0.75, 1.0625, 1.6289, 3.1533 (three) */
  near(at(&p, 3, 3, 0), 0, T_EPS);
  near(at(&p, 1, 0, 0), 1.0 / 20, T_EPS);
  near(at(&p, 0.5, 0, 0), 3.0 / 20, T_EPS);
}

/* ---- Wave forms, frequency and phase ---------------------------------- */

static double wave_at(wave_kind w, double x, double freq, double phase) {
  pattern p = pat(PAT_GRADIENT);
  p.u.gradient = v3(1, 0, 0);
  p.wave = w;
  p.frequency = freq;
  p.phase = phase;
  p.exponent = 2;
  return at(&p, x, 0, 0);
}

static void test_wave_forms(void **state) {
  (void)state;
  near(wave_at(WAVE_SINE, 0.25, 1, 0), 1, T_EPS);
  near(wave_at(WAVE_SINE, 0, 1, 0), 0.5, T_EPS);
  near(wave_at(WAVE_SINE, 0.75, 1, 0), 0, T_EPS);
  near(wave_at(WAVE_TRIANGLE, 0.25, 1, 0), 0.5, T_EPS);
  near(wave_at(WAVE_TRIANGLE, 0.5, 1, 0), 1, T_EPS);
  near(wave_at(WAVE_TRIANGLE, 0.75, 1, 0), 0.5, T_EPS);
  near(wave_at(WAVE_SCALLOP, 0.5, 1, 0), 1, T_EPS);
  near(wave_at(WAVE_SCALLOP, 0.25, 1, 0), sqrt(0.5), T_EPS);
  near(wave_at(WAVE_CUBIC, 0.5, 1, 0), 0.5, T_EPS);
  near(wave_at(WAVE_CUBIC, 0.25, 1, 0), 0.15625, T_EPS);
  near(wave_at(WAVE_POLY, 0.5, 1, 0), 0.25, T_EPS);
  near(wave_at(WAVE_RAMP, 0.3, 2, 0), 0.6, T_EPS);
  near(wave_at(WAVE_RAMP, 0.3, 1, 0.5), 0.8, T_EPS);
  near(wave_at(WAVE_RAMP, 0.3, -1, 0), 0.7, T_EPS); /* -0.3: fraction */
  near(wave_at(WAVE_TRIANGLE, 0.1, 2, 0.05), 0.5, T_EPS);
}

/* ---- Warps ------------------------------------------------------------ */

/* repeat 0.5*x: the slab 0 <= x < 0.5 repeated along x; flip x mirrors
 * every other copy. */
static void test_warp_repeat(void **state) {
  (void)state;
  warp w = {.kind = WARP_REPEAT};
  w.u.repeat.axis = 0;
  w.u.repeat.width = 0.5;
  w.u.repeat.flip = v3(1, 1, 1);
  vec3 q = warp_apply(&w, v3(1.3, 2, 3));
  near(q.x, 0.3, T_EPS);
  near(q.y, 2, 0);
  q = warp_apply(&w, v3(-0.2, 0, 0));
  near(q.x, 0.3, T_EPS);
  w.u.repeat.flip = v3(-1, 1, 1);
  q = warp_apply(&w, v3(0.6, 0, 0)); /* the second copy, mirrored */
  near(q.x, 0.4, T_EPS);
}

/* ---- Colour maps ------------------------------------------------------ */

static const map_entry rgb_entries[] = {
    {0, {.colour = {1, 0, 0, 0, 0}}},
    {0.5f, {.colour = {0, 1, 0, 0.5, 0}}},
    {1, {.colour = {0, 0, 1, 0, 1}}},
};
static const blend_map rgb_map = {.kind = MAP_COLOUR, .n = 3, .e = rgb_entries};

static void colour_is(rgbft c, double r, double g, double b, double f,
                      double t) {
  near(c.r, r, T_EPS);
  near(c.g, g, T_EPS);
  near(c.b, b, T_EPS);
  near(c.f, f, T_EPS);
  near(c.t, t, T_EPS);
}

static void test_colour_map_blend(void **state) {
  (void)state;
  colour_is(map_colour(&rgb_map, 0.25), 0.5, 0.5, 0, 0.25, 0);
  colour_is(map_colour(&rgb_map, 0.75), 0, 0.5, 0.5, 0.25, 0.5);
  colour_is(map_colour(&rgb_map, 0.5), 0, 1, 0, 0.5, 0);
  colour_is(map_colour(&rgb_map, 0.1), 0.8, 0.2, 0, 0.1, 0);
  /* outside the entries: the first and the last colour */
  colour_is(map_colour(&rgb_map, -1), 1, 0, 0, 0, 0);
  colour_is(map_colour(&rgb_map, 2), 0, 0, 1, 0, 1);
}

/* Two entries at one value make a sharp edge: just below it the colours
 * before, just above it the colours after. */
static const map_entry edge_entries[] = {
    {0, {.colour = {0, 0, 0, 0, 0}}},
    {0.5f, {.colour = {1, 0, 0, 0, 0}}},
    {0.5f, {.colour = {0, 0, 1, 0, 0}}},
    {1, {.colour = {1, 1, 1, 0, 0}}},
};
static const blend_map edge_map = {
    .kind = MAP_COLOUR, .n = 4, .e = edge_entries};

static void test_colour_map_edge(void **state) {
  (void)state;
  colour_is(map_colour(&edge_map, 0.25), 0.5, 0, 0, 0, 0);
  rgbft below = map_colour(&edge_map, 0.5 - 1e-9);
  rgbft above = map_colour(&edge_map, 0.5 + 1e-9);
  near(below.r, 1, 1e-8);
  near(below.b, 0, 1e-8);
  near(above.r, 0, 1e-8);
  near(above.b, 1, 1e-8);
  colour_is(map_colour(&edge_map, 0.75), 0.5, 0.5, 1, 0, 0);
}

/* The built-in maps: checker blue then green, grey 0 to 1 for most. */
static void test_default_maps(void **state) {
  (void)state;
  colour_is(map_colour(map_default(PAT_CHECKER), 0), 0, 0, 1, 0, 0);
  colour_is(map_colour(map_default(PAT_CHECKER), 1), 0, 1, 0, 0, 0);
  colour_is(map_colour(map_default(PAT_GRADIENT), 0.3), 0.3, 0.3, 0.3, 0, 0);
  /* bozo's bands: white to 0.4, green to 0.6, blue to 0.8, then red */
  const blend_map *bozo = map_default(PAT_BOZO);
  colour_is(map_colour(bozo, 0.2), 1, 1, 1, 0, 0);
  colour_is(map_colour(bozo, 0.5), 0, 1, 0, 0, 0);
  colour_is(map_colour(bozo, 0.7), 0, 0, 1, 0, 0);
  colour_is(map_colour(bozo, 0.9), 1, 0, 0, 0, 0);
  /* marble: pale pink to red at 0.9 (map values are floats, as in
   * POV-Ray: 0.9 is stored as 0.899999976) */
  rgbft m = map_colour(map_default(PAT_MARBLE), 0.45);
  near(m.r, 0.9, 1e-7);
  near(m.g, 0.44, 1e-7);
  near(m.b, 0.44, 1e-7);
}

/* ---- Noise ------------------------------------------------------------ */

/* POV-Ray's noise (generator 2) maps its raw range [-1.05242, 0.988997]
 * onto [0, 1]; its raw noise has mean -0.0191481 and standard deviation
 * 0.256828 over space, so the corrected noise has mean 0.5062 and
 * spread 0.1258.  Sampled at 200000 points of a fixed stream. */
static void test_noise_calibration(void **state) {
  (void)state;
  uint64_t s = 12345;
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; i++) {
    double c[3];
    for (int k = 0; k < 3; k++) {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      c[k] = (double)(s >> 11) / 9007199254740992.0 * 200.0 - 100.0;
    }
    double v = noise_value(v3(c[0], c[1], c[2]), NOISE_RANGE_CORRECTED);
    if (!(v >= 0 && v <= 1)) fail_msg("noise %g outside [0, 1]", v);
    sum += v, sum2 += v * v;
  }
  double mean = sum / n, sd = sqrt(sum2 / n - mean * mean);
  double pov_mean = (-0.0191481 + 1.05242) * 0.48985582;
  double pov_sd = 0.256828 * 0.48985582;
  near(mean, pov_mean, 0.005);
  near(sd, pov_sd, 0.005);
}

/* The noise is POV-Ray's: its values at these points are the ones
 * POV-Ray 3.7 gives (function { pattern { bozo } } for the scalar noise,
 * vturbulence(2, 0.5, 1, P) for the vector noise, printed with #debug to
 * 12 digits). */
static void test_noise_is_povrays(void **state) {
  (void)state;
  static const double want[3][7] = {
      {0.3, 0.2, 0.1, 0.373438962488, -0.290075352368, -0.053512751717,
       -0.394393213007},
      {-1.7, 0.4, 2.5, 0.369780635856, -0.297543522558, -0.189086759792,
       -0.348675604477},
      {123.456, -78.9, 0.001, 0.468385449763, -0.096249978863, -0.085132224445,
       0.329055269278},
  };
  for (int i = 0; i < 3; i++) {
    vec3 p = v3(want[i][0], want[i][1], want[i][2]);
    near(noise_value(p, NOISE_RANGE_CORRECTED), want[i][3], 1e-12);
    vec3 d = noise_vector(p);
    near(d.x, want[i][4], 1e-12);
    near(d.y, want[i][5], 1e-12);
    near(d.z, want[i][6], 1e-12);
  }
}

/* cells and crackle draw POV-Ray's random numbers: the values of its
 * pattern functions at these points (#debug, 12 digits). */
static void test_cells_crackle_are_povrays(void **state) {
  (void)state;
  static const double want[3][5] = {
      {0.3, 0.2, 0.1, 0.711818915326, 0.272295231906},
      {-1.7, 0.4, 2.5, 0.964494853280, 0.027026189102},
      {123.456, -78.9, 0.001, 0.193669965724, 0.282593079961},
  };
  pattern cells = pat(PAT_CELLS), crackle = pat(PAT_CRACKLE);
  for (int i = 0; i < 3; i++) {
    near(at(&cells, want[i][0], want[i][1], want[i][2]), want[i][3], 1e-12);
    near(at(&crackle, want[i][0], want[i][1], want[i][2]), want[i][4], 1e-12);
  }
}

/* Noise is continuous (the lattice blend has no steps) and the same at
 * the same point every time. */
static void test_noise_smooth(void **state) {
  (void)state;
  for (int i = 0; i < 1000; i++) {
    vec3 p = v3(i * 0.0137 - 3, i * 0.0071 + 0.5, -i * 0.0093);
    double a = noise_value(p, NOISE_RANGE_CORRECTED);
    double b = noise_value(v3_add(p, v3(1e-7, 0, 0)), NOISE_RANGE_CORRECTED);
    if (fabs(a - b) > 1e-5) fail_msg("noise jumps by %g at step %d", a - b, i);
    near(noise_value(p, NOISE_RANGE_CORRECTED), a, 0);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_checker),
      cmocka_unit_test(test_square),
      cmocka_unit_test(test_cubic),
      cmocka_unit_test(test_hexagon),
      cmocka_unit_test(test_brick),
      cmocka_unit_test(test_gradient),
      cmocka_unit_test(test_distance_patterns),
      cmocka_unit_test(test_onion),
      cmocka_unit_test(test_ripples_waves),
      cmocka_unit_test(test_leopard),
      cmocka_unit_test(test_radial),
      cmocka_unit_test(test_spirals),
      cmocka_unit_test(test_marble_wood),
      cmocka_unit_test(test_quilted),
      cmocka_unit_test(test_mandel),
      cmocka_unit_test(test_wave_forms),
      cmocka_unit_test(test_warp_repeat),
      cmocka_unit_test(test_colour_map_blend),
      cmocka_unit_test(test_colour_map_edge),
      cmocka_unit_test(test_default_maps),
      cmocka_unit_test(test_noise_calibration),
      cmocka_unit_test(test_noise_is_povrays),
      cmocka_unit_test(test_cells_crackle_are_povrays),
      cmocka_unit_test(test_noise_smooth),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
