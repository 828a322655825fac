/* Unit tests: anti-aliasing as POV-Ray 3.7 does it (POVRAY-PARITY.md,
 * anti-aliasing) -- the colour comparison, where samples go, how they are
 * averaged, and whole frames rendered from made-up images whose expected
 * pixels were worked out by hand (each case is one of the probe scenes
 * that showed how POV-Ray behaves). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "render/render.h"
#include "render/stats.h"

/* Colours are compared in single precision (render.c), so exact values
 * agree to about 1e-7 with hand-computed ones. */
#define CLOSE 1e-6

static render_sample grey(double v) {
  render_sample s = {{v, v, v}, 0};
  return s;
}

static render_sample red(double v) {
  render_sample s = {{v, 0, 0}, 0};
  return s;
}

static double distance(const render_metric *m, render_sample a,
                       render_sample b) {
  return render_colour_distance(render_metric_map(m, a),
                                render_metric_map(m, b));
}

/* ---- The colour difference ------------------------------------------ */

/* Linear working colours are compared as x^(1/2.5): 0.5^0.4 = 0.757858. */
static void distance_default_gamma(void **state) {
  (void)state;
  render_metric m = render_metric_make(1, 2.5);
  assert_float_equal(distance(&m, grey(0), grey(0.5)), 3 * 0.7578582833, CLOSE);
  assert_float_equal(distance(&m, grey(0.5), grey(0)), 3 * 0.7578582833, CLOSE);
  assert_float_equal(distance(&m, grey(1), grey(1)), 0, 0);
  /* POV-Ray starts to resample red 0 against red b at b = 0.3^2.5 with
   * +A0.3 (measured: 0.049295) */
  assert_float_equal(distance(&m, red(0), red(pow(0.3, 2.5))), 0.3, CLOSE);
  assert_float_equal(distance(&m, red(0), red(0.0493)), 0.30000, 1e-4);
}

/* With assumed_gamma 2.2 colours are first decoded: red 0.254577 against
 * black is 0.3 apart (POV-Ray measured 0.254576). */
static void distance_working_gamma(void **state) {
  (void)state;
  render_metric m = render_metric_make(2.2, 2.5);
  double b = pow(0.3, 1 / 0.88); /* 0.254577 */
  assert_float_equal(b, 0.254577, 1e-6);
  assert_float_equal(distance(&m, red(0), red(b)), 0.3, CLOSE);
  /* Antialias_Gamma 2.2 undoes assumed_gamma 2.2 */
  render_metric same = render_metric_make(2.2, 2.2);
  assert_float_equal(distance(&same, red(0.1), red(0.4)), 0.3, CLOSE);
  render_metric plain = render_metric_make(1, 1);
  assert_float_equal(distance(&plain, grey(0.2), grey(0.7)), 1.5, CLOSE);
}

/* Negative channels compare as 0; channels above 1 are not clipped
 * (POV-Ray resamples rgb 2 next to rgb 1: 2^0.4 - 1 = 0.3195). */
static void distance_out_of_range(void **state) {
  (void)state;
  render_metric m = render_metric_make(1, 2.5);
  assert_float_equal(distance(&m, red(-1), red(0)), 0, 0);
  assert_float_equal(distance(&m, red(-1), red(0.04)), pow(0.04, 0.4), CLOSE);
  assert_float_equal(distance(&m, red(2), red(1)), 0.3195079, CLOSE);
  assert_false(isnan(distance(&m, red(NAN), red(0))));
}

/* A sample the camera has no ray for (t = 1) differs from black by 1; t
 * is compared as it is, without gamma. */
static void distance_counts_coverage(void **state) {
  (void)state;
  render_metric m = render_metric_make(1, 2.5);
  render_sample none = {{0, 0, 0}, 1}, part = {{0, 0, 0}, 0.3};
  assert_float_equal(distance(&m, none, grey(0)), 1, 0);
  assert_float_equal(distance(&m, part, grey(0)), 0.3, CLOSE);
  /* 7 of 10 samples without a ray: 1 - 7 * 0.1 is just below 0.3 in
   * double precision, not in POV-Ray's single precision */
  render_sample most = {{0, 0, 0}, 7 * (1.0 / 10)};
  assert_true(1 - most.t < 0.3);
  assert_true(distance(&m, none, most) >= 0.3);
}

/* ---- Where samples go -------------------------------------------------- */

static void adaptive_grid_without_jitter(void **state) {
  (void)state;
  double x, y;
  /* 3 x 3: (k + 0.5)/3 - 0.5 = -1/3, 0, 1/3 from the centre */
  render_adaptive_sample(2, 5, 0, 2, 3, 0, &x, &y);
  assert_float_equal(x, 2.5 - 1.0 / 3, 1e-15);
  assert_float_equal(y, 5.5 + 1.0 / 3, 1e-15);
  render_adaptive_sample(2, 5, 1, 1, 3, 0, &x, &y);
  assert_float_equal(x, 2.5, 1e-15);
  assert_float_equal(y, 5.5, 1e-15);
  /* 2 x 2: +-1/4; 4 x 4: +-1/8, +-3/8 */
  render_adaptive_sample(0, 0, 1, 0, 2, 0, &x, &y);
  assert_float_equal(x, 0.75, 1e-15);
  assert_float_equal(y, 0.25, 1e-15);
  render_adaptive_sample(0, 0, 3, 1, 4, 0, &x, &y);
  assert_float_equal(x, 0.875, 1e-15);
  assert_float_equal(y, 0.375, 1e-15);
  /* 1 x 1: the centre itself */
  render_adaptive_sample(7, 7, 0, 0, 1, 0, &x, &y);
  assert_float_equal(x, 7.5, 1e-15);
  assert_float_equal(y, 7.5, 1e-15);
}

/* Jitter 1 moves a sample anywhere in its stratum and nowhere else, the
 * same way on every call; over many pixels it fills the stratum. */
static void adaptive_jitter_stays_in_stratum(void **state) {
  (void)state;
  int n = 3;
  double lo = 1, hi = 0, sum = 0;
  int count = 0;
  for (int py = 0; py < 40; py++)
    for (int px = 0; px < 40; px++)
      for (int k = 0; k < n * n; k++) {
        double x, y, x2, y2;
        render_adaptive_sample(px, py, k % n, k / n, n, 1, &x, &y);
        render_adaptive_sample(px, py, k % n, k / n, n, 1, &x2, &y2);
        assert_true(x == x2 && y == y2);
        double u = (x - px) * n - k % n, v = (y - py) * n - k / n;
        assert_true(u >= 0 && u < 1 && v >= 0 && v < 1);
        lo = fmin(lo, u);
        hi = fmax(hi, u);
        sum += u;
        count++;
      }
  assert_true(lo < 0.01 && hi > 0.99);
  assert_float_equal(sum / count, 0.5, 0.02);
  /* half the amount, half the spread round the stratum centre */
  double x, y;
  render_adaptive_sample(3, 4, 2, 0, n, 0.5, &x, &y);
  assert_true(fabs(x - (3.5 + 1.0 / 3)) <= 0.25 / n + 1e-12);
  assert_true(fabs(y - (4.5 - 1.0 / 3)) <= 0.25 / n + 1e-12);
}

static void jitter_differs_between_pixels(void **state) {
  (void)state;
  double a = render_jitter(10, 20, 3, 0);
  assert_true(a >= 0 && a < 1);
  assert_true(a != render_jitter(11, 20, 3, 0));
  assert_true(a != render_jitter(10, 21, 3, 0));
  assert_true(a != render_jitter(10, 20, 4, 0));
  assert_true(a != render_jitter(10, 20, 3, 1));
  assert_true(a == render_jitter(10, 20, 3, 0));
}

/* Method 2 at depth d has 2^(d-1) grid steps a side; corners are never
 * jittered, other points by at most jitter/(2 (2^d + 1)). */
static void recursive_points(void **state) {
  (void)state;
  double x, y;
  render_recursive_point(6, 1, 1, 2, 3, 0, &x, &y);
  assert_float_equal(x, 6.25, 1e-15);
  assert_float_equal(y, 1.5, 1e-15);
  render_recursive_point(6, 1, 4, 4, 3, 1, &x, &y);
  assert_true(x == 7 && y == 2);
  render_recursive_point(6, 1, 0, 4, 3, 1, &x, &y);
  assert_true(x == 6 && y == 2);
  for (int p = 0; p < 200; p++) {
    render_recursive_point(p, 3, 2, 1, 3, 1, &x, &y);
    assert_true(fabs(x - (p + 0.5)) <= 1.0 / 18 + 1e-12);
    assert_true(fabs(y - 3.25) <= 1.0 / 18 + 1e-12);
    render_recursive_point(p, 3, 1, 0, 2, 1, &x, &y);
    assert_true(fabs(x - (p + 0.5)) <= 1.0 / 10 + 1e-12);
  }
}

static void stratified_points(void **state) {
  (void)state;
  double x, y;
  render_stratified_sample(3, 9, 1, 3, 4, 0, &x, &y);
  assert_float_equal(x, 3 + 1.5 / 4, 1e-15);
  assert_float_equal(y, 9 + 3.5 / 4, 1e-15);
  for (int k = 0; k < 16; k++) {
    render_stratified_sample(3, 9, k % 4, k / 4, 4, 1, &x, &y);
    assert_true(x >= 3 + (k % 4) / 4.0 && x < 3 + (k % 4 + 1) / 4.0);
    assert_true(y >= 9 + (k / 4) / 4.0 && y < 9 + (k / 4 + 1) / 4.0);
  }
}

/* ---- Averaging ----------------------------------------------------------- */

/* The centre and the n x n samples weigh the same: POV-Ray's pixel of a
 * white centre with 3 of 9 samples white is 4/10. */
static void adaptive_average(void **state) {
  (void)state;
  render_sample s[9];
  for (int i = 0; i < 9; i++) s[i] = grey(i < 3 ? 1 : 0);
  render_sample a = render_adaptive_average(grey(1), s, 9);
  assert_float_equal(a.c.r, 0.4, 1e-15);
  /* values above 1 and below 0 are averaged as they are */
  for (int i = 0; i < 9; i++) s[i] = grey(i < 3 ? 4 : 0.5);
  a = render_adaptive_average(grey(0.5), s, 9);
  assert_float_equal(a.c.r, (12 + 3.5) / 10, 1e-15);
  s[0] = grey(-1);
  a = render_adaptive_average(grey(0.5), s, 1);
  assert_float_equal(a.c.g, -0.25, 1e-15);
}

/* ---- Whole frames from a made-up image ------------------------------------
 *
 * The image is grey 0 except where one of its rectangles (in image
 * coordinates, y down) says otherwise; the last rectangle holding a point
 * wins.  Points outside the image are seen too, as a camera sees them. */

typedef struct rect {
  double x0, y0, x1, y1, v;
} rect;

typedef struct fake_image {
  const rect *r;
  int n;
  double no_ray_x; /* points left of this have no ray (t = 1) */
} fake_image;

static render_sample fake_sample(void *ctx, double x, double y, bool super) {
  const fake_image *f = ctx;
  if (stats_current)
    stats_current->rays[super ? RAY_SUPERSAMPLE : RAY_CAMERA]++;
  render_sample s = grey(0);
  if (x < f->no_ray_x) {
    s.t = 1;
    return s;
  }
  for (int i = 0; i < f->n; i++)
    if (x >= f->r[i].x0 && x <= f->r[i].x1 && y >= f->r[i].y0 &&
        y <= f->r[i].y1)
      s = grey(f->r[i].v);
  return s;
}

typedef struct frame {
  framebuf fb;
  render_stats st;
} frame;

static void render_fake(frame *f, const rect *r, int n, int w, int h,
                        render_aa aa, int threads) {
  fake_image img = {r, n, -1e9};
  render_options o = {.width = w, .height = h, .threads = threads, .aa = aa};
  assert_true(framebuf_init(&f->fb, w, h));
  render_frame(fake_sample, &img, &o, 1, &f->fb, &f->st);
}

static double at(const frame *f, int x, int y) {
  return f->fb.px[(size_t)y * f->fb.width + x].r;
}

static render_aa method(render_sampling m, double threshold, int depth) {
  render_aa aa = render_aa_default();
  aa.method = m;
  aa.threshold = threshold;
  aa.depth = depth;
  aa.jitter = 0;
  return aa;
}

static void assert_row(const frame *f, int y, int x0, const double *want,
                       int n) {
  for (int i = 0; i < n; i++) {
    if (fabs(at(f, x0 + i, y) - want[i]) > 1e-12)
      fail_msg("pixel (%d, %d) is %g, expected %g", x0 + i, y, at(f, x0 + i, y),
               want[i]);
  }
}

/* A pixel resampled because of its left neighbour makes the next pixel
 * compare with its new colour: white up to x = 3.3 and a thin white line
 * at x = 4.8..4.87 give pixel 3 = 3/10 and then pixel 4 = 3/10 (the line
 * is hit by 3 of its 9 samples, its centre misses it). */
static void method1_resampled_colour_cascades(void **state) {
  (void)state;
  rect r[] = {{-100, -100, 3.3, 100, 1}, {4.8, -100, 4.87, 100, 1}};
  frame f;
  render_fake(&f, r, 2, 8, 8, method(RENDER_ADAPTIVE, 0.3, 3), 1);
  double want[] = {1, 1, 1, 0.3, 0.3, 0, 0, 0};
  for (int y = 0; y < 8; y++) assert_row(&f, y, 0, want, 8);
  framebuf_free(&f.fb);
  /* with the edge at 3.05 pixel 3's samples all miss it: no cascade */
  rect r2[] = {{-100, -100, 3.05, 100, 1}, {4.8, -100, 4.87, 100, 1}};
  render_fake(&f, r2, 2, 8, 8, method(RENDER_ADAPTIVE, 0.3, 3), 1);
  double want2[] = {1, 1, 1, 0, 0, 0, 0, 0};
  assert_row(&f, 4, 0, want2, 8);
  framebuf_free(&f.fb);
}

/* Across a 32-pixel block border the neighbour is only its centre sample,
 * and it is not resampled: the same picture 64 wide has no cascade from
 * pixel 31 to 32, and a pixel 32 unlike pixel 31 resamples only itself. */
static void method1_block_border(void **state) {
  (void)state;
  rect r[] = {{-100, -100, 31.3, 100, 1}, {32.8, -100, 32.87, 100, 1}};
  frame f;
  render_fake(&f, r, 2, 64, 4, method(RENDER_ADAPTIVE, 0.3, 3), 2);
  double want[] = {1, 1, 1, 0.3, 0, 0, 0, 0};
  assert_row(&f, 2, 28, want, 8);
  framebuf_free(&f.fb);
  rect r2[] = {{-100, -100, 32, 100, 1},
               {31.8, -100, 31.9, 100, 0},
               {32.8, -100, 32.87, 100, 1}};
  render_fake(&f, r2, 3, 64, 4, method(RENDER_ADAPTIVE, 0.3, 3), 2);
  double want2[] = {1, 1, 1, 1, 0.3, 0, 0, 0};
  assert_row(&f, 0, 28, want2, 8);
  framebuf_free(&f.fb);
  /* 8 wide, one block: pixel 31's twin is resampled too (7/10) */
  rect r3[] = {{-100, -100, 4, 100, 1},
               {3.8, -100, 3.9, 100, 0},
               {4.8, -100, 4.87, 100, 1}};
  render_fake(&f, r3, 3, 8, 4, method(RENDER_ADAPTIVE, 0.3, 3), 1);
  double want3[] = {1, 1, 1, 0.7, 0.3, 0, 0, 0};
  assert_row(&f, 0, 0, want3, 8);
  framebuf_free(&f.fb);
}

/* Pixels are taken row by row: pixel (4, 3) is resampled by its right
 * neighbour's comparison before pixel (4, 4) compares with it. */
static void method1_row_order(void **state) {
  (void)state;
  rect r[] = {{5.01, 3.01, 5.99, 3.99, 1}, {4.8, 3.1, 4.87, 4.9, 1}};
  frame f;
  render_fake(&f, r, 2, 8, 8, method(RENDER_ADAPTIVE, 0.3, 3), 1);
  for (int y = 0; y < 8; y++)
    for (int x = 0; x < 8; x++) {
      double want = (x == 4 && (y == 3 || y == 4)) ? 0.3
                    : (x == 5 && y == 3)           ? 1
                                                   : 0;
      if (fabs(at(&f, x, y) - want) > 1e-12)
        fail_msg("pixel (%d, %d) is %g, expected %g", x, y, at(&f, x, y), want);
    }
  framebuf_free(&f.fb);
}

/* The current pixel is compared by its centre sample even after its left
 * neighbour had it resampled: the pixel above it is not resampled. */
static void method1_compares_centre_sample(void **state) {
  (void)state;
  rect r[] = {{4.8, 3.1, 4.87, 4.9, 1}, {3.01, 4.01, 3.99, 4.99, 1}};
  frame f;
  render_fake(&f, r, 2, 8, 8, method(RENDER_ADAPTIVE, 0.3, 3), 1);
  assert_float_equal(at(&f, 4, 4), 0.3, 1e-12);
  assert_float_equal(at(&f, 3, 4), 1, 1e-12);
  assert_float_equal(at(&f, 4, 3), 0, 0);
  framebuf_free(&f.fb);
}

/* Edge pixels are compared with the centres just outside the image. */
static void method1_outside_neighbours(void **state) {
  (void)state;
  rect r[] = {{-100, -100, 100, 100, 0.5},
              {-100, -100, 0, 100, 1},
              {0.8, -100, 0.87, 100, 0}};
  frame f;
  render_fake(&f, r, 3, 8, 3, method(RENDER_ADAPTIVE, 0.3, 3), 1);
  double want[] = {0.35, 0.5, 0.5, 0.5};
  for (int y = 0; y < 3; y++) assert_row(&f, y, 0, want, 4);
  framebuf_free(&f.fb);
}

/* Where the camera has no ray (left of x = 2.5) a pixel differs from one
 * with a ray by 1; pixel 2, resampled, has 3 of 10 samples without a ray
 * and so differs from pixel 3 by 0.3 too: 3 resampled pixels a row. */
static void method1_coverage(void **state) {
  (void)state;
  rect r[] = {{-100, -100, 100, 100, 0}};
  fake_image img = {r, 1, 2.5};
  render_options o = {.width = 8,
                      .height = 8,
                      .threads = 2,
                      .aa = method(RENDER_ADAPTIVE, 0.3, 3)};
  frame f;
  assert_true(framebuf_init(&f.fb, 8, 8));
  render_frame(fake_sample, &img, &o, 1, &f.fb, &f.st);
  assert_int_equal(f.st.rays[RAY_SUPERSAMPLE], 8 * 3 * 9);
  framebuf_free(&f.fb);
}

/* Threshold 0 resamples every pixel; a depth of n adds n * n samples.
 * Camera rays: the pixels and the row and column outside (POV-Ray's
 * "Samples" count is the supersamples: 576 for this 8 x 8 image). */
static void method1_counts(void **state) {
  (void)state;
  rect r[] = {{-100, -100, 100, 100, 0.5}};
  frame f;
  render_fake(&f, r, 1, 8, 8, method(RENDER_ADAPTIVE, 0, 3), 1);
  assert_int_equal(f.st.rays[RAY_SUPERSAMPLE], 576);
  assert_int_equal(f.st.rays[RAY_CAMERA], 64 + 8 + 8);
  framebuf_free(&f.fb);
  render_fake(&f, r, 1, 40, 40, method(RENDER_ADAPTIVE, 0.3, 3), 3);
  assert_int_equal(f.st.rays[RAY_SUPERSAMPLE], 0);
  assert_int_equal(f.st.rays[RAY_CAMERA], 1600 + 40 + 40);
  framebuf_free(&f.fb);
  render_fake(&f, r, 1, 40, 40, method(RENDER_ONE_SAMPLE, 0.3, 3), 3);
  assert_int_equal(f.st.rays[RAY_SUPERSAMPLE], 0);
  assert_int_equal(f.st.rays[RAY_CAMERA], 1600);
  framebuf_free(&f.fb);
}

/* Method 2 on a vertical edge is the trapezoid rule over 2^(d-1) + 1
 * columns of samples: with the edge at x = 4.3, depth 1 gives 1/2, depth 2
 * (1 + 2 + 1)/4 with the middle white: 3/4, depth 3 5/8 (POV-Ray: 128,
 * 191, 159). */
static void method2_edge(void **state) {
  (void)state;
  rect r[] = {{4.3, -100, 100, 100, 1}};
  double want[] = {0.5, 0.75, 0.625, 11.0 / 16};
  for (int d = 1; d <= 4; d++) {
    frame f;
    render_fake(&f, r, 1, 8, 8, method(RENDER_RECURSIVE, 0.3, d), 2);
    assert_float_equal(at(&f, 4, 4), want[d - 1], 1e-12);
    assert_float_equal(at(&f, 3, 4), 0, 0);
    assert_float_equal(at(&f, 5, 4), 1, 0);
    framebuf_free(&f.fb);
  }
}

/* Any two corners that differ split a cell, diagonal ones too; corners
 * closer than the threshold do not.  Grey corners 0, a, a, b are 0.54
 * apart along the edges and 1.08 along one diagonal. */
static void method2_diagonal_corners(void **state) {
  (void)state;
  double a = pow(0.18, 2.5), b = pow(0.36, 2.5);
  rect r[] = {{-100, -100, 100, 100, 0.9},
              {4.9, 3.9, 5.1, 4.1, a},
              {3.9, 4.9, 4.1, 5.1, a},
              {4.9, 4.9, 5.1, 5.1, b},
              {3.9, 3.9, 4.1, 4.1, 0}};
  frame f;
  render_fake(&f, r, 5, 8, 8, method(RENDER_RECURSIVE, 0.9, 2), 1);
  double corners = (0 + a + a + b) / 4;
  assert_true(fabs(at(&f, 4, 4) - corners) > 0.1); /* split: 0.9 inside */
  framebuf_free(&f.fb);
  r[4].v = a; /* now no two corners are 0.9 apart */
  r[3].v = pow(0.2, 2.5);
  render_fake(&f, r, 5, 8, 8, method(RENDER_RECURSIVE, 0.9, 2), 1);
  assert_float_equal(at(&f, 4, 4), (a + a + a + pow(0.2, 2.5)) / 4, 1e-12);
  framebuf_free(&f.fb);
}

/* Samples are shared inside a pixel, not between pixels: POV-Ray counts
 * 5 per pixel at depth 2 and 21 at depth 3 with threshold 0, and traces
 * the (w + 1) x (h + 1) corners once. */
static void method2_counts(void **state) {
  (void)state;
  rect r[] = {{-100, -100, 100, 100, 0.5}};
  frame f;
  render_fake(&f, r, 1, 8, 8, method(RENDER_RECURSIVE, 0, 2), 1);
  assert_int_equal(f.st.rays[RAY_SUPERSAMPLE], 320);
  assert_int_equal(f.st.rays[RAY_CAMERA], 81);
  framebuf_free(&f.fb);
  render_fake(&f, r, 1, 8, 8, method(RENDER_RECURSIVE, 0, 3), 1);
  assert_int_equal(f.st.rays[RAY_SUPERSAMPLE], 1344);
  framebuf_free(&f.fb);
  render_fake(&f, r, 1, 8, 8, method(RENDER_RECURSIVE, 0.3, 3), 1);
  assert_int_equal(f.st.rays[RAY_SUPERSAMPLE], 0);
  framebuf_free(&f.fb);
}

/* --samples: a box filter over the n x n strata.  With the edge at
 * x = 4.6 the strata centres 4.625 and 4.875 of pixel 4 are white: 1/2;
 * jittered, the third column of strata is white only right of 4.6, so
 * pixels lie between 1/4 and 1/2 and not all at 1/2. */
static void stratified_box_filter(void **state) {
  (void)state;
  rect r[] = {{4.6, -100, 100, 100, 1}};
  render_aa aa = method(RENDER_STRATIFIED, 0, 3);
  aa.grid = 4;
  frame f;
  render_fake(&f, r, 1, 8, 8, aa, 2);
  assert_float_equal(at(&f, 4, 1), 0.5, 1e-12);
  assert_float_equal(at(&f, 3, 1), 0, 0);
  assert_float_equal(at(&f, 5, 1), 1, 0);
  assert_int_equal(f.st.rays[RAY_SUPERSAMPLE], 64 * 16);
  assert_int_equal(f.st.rays[RAY_CAMERA], 0);
  framebuf_free(&f.fb);
  aa.jitter = 1;
  render_fake(&f, r, 1, 8, 8, aa, 2);
  bool varied = false;
  for (int y = 0; y < 8; y++) {
    assert_true(at(&f, 4, y) >= 0.25 && at(&f, 4, y) <= 0.5);
    varied |= at(&f, 4, y) < 0.5;
  }
  assert_true(varied);
  framebuf_free(&f.fb);
}

/* Jittered frames are the same on any number of threads. */
static void same_frame_on_any_thread_count(void **state) {
  (void)state;
  rect r[] = {{10.3, 5.2, 50.6, 30.1, 1}, {20.01, -100, 20.2, 100, 0.3}};
  render_sampling ms[] = {RENDER_ADAPTIVE, RENDER_RECURSIVE, RENDER_STRATIFIED};
  for (int k = 0; k < 3; k++) {
    render_aa aa = method(ms[k], 0.1, 3);
    aa.jitter = 1;
    aa.grid = 3;
    frame one, many;
    render_fake(&one, r, 2, 70, 40, aa, 1);
    render_fake(&many, r, 2, 70, 40, aa, 5);
    assert_memory_equal(one.fb.px, many.fb.px, 70 * 40 * sizeof(rgb));
    assert_int_equal(one.st.rays[RAY_SUPERSAMPLE],
                     many.st.rays[RAY_SUPERSAMPLE]);
    framebuf_free(&one.fb);
    framebuf_free(&many.fb);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(distance_default_gamma),
      cmocka_unit_test(distance_working_gamma),
      cmocka_unit_test(distance_out_of_range),
      cmocka_unit_test(distance_counts_coverage),
      cmocka_unit_test(adaptive_grid_without_jitter),
      cmocka_unit_test(adaptive_jitter_stays_in_stratum),
      cmocka_unit_test(jitter_differs_between_pixels),
      cmocka_unit_test(recursive_points),
      cmocka_unit_test(stratified_points),
      cmocka_unit_test(adaptive_average),
      cmocka_unit_test(method1_resampled_colour_cascades),
      cmocka_unit_test(method1_block_border),
      cmocka_unit_test(method1_row_order),
      cmocka_unit_test(method1_compares_centre_sample),
      cmocka_unit_test(method1_outside_neighbours),
      cmocka_unit_test(method1_coverage),
      cmocka_unit_test(method1_counts),
      cmocka_unit_test(method2_edge),
      cmocka_unit_test(method2_diagonal_corners),
      cmocka_unit_test(method2_counts),
      cmocka_unit_test(stratified_box_filter),
      cmocka_unit_test(same_frame_on_any_thread_count),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
