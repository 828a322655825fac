#include "render/render.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "render/camera.h"
#include "render/plan.h"
#include "render/trace.h"
#include "render/world.h"
#include "util/arena.h"

/* How often the progress line is redrawn, in microseconds. */
#define PROGRESS_PERIOD_US 250000

/* POV-Ray 3.7's values for +A alone (POVRAY-PARITY.md, anti-aliasing). */
#define AA_DEFAULT_THRESHOLD 0.3
#define AA_DEFAULT_DEPTH     3
#define AA_DEFAULT_GAMMA     2.5

/* Mixed into every jitter hash.  Any constant works; changing it changes
 * every jittered image. */
#define JITTER_SEED 0x7363727969747472ULL

render_aa render_aa_default(void) {
  render_aa aa = {.method = RENDER_ONE_SAMPLE,
                  .threshold = AA_DEFAULT_THRESHOLD,
                  .depth = AA_DEFAULT_DEPTH,
                  .jitter = 1.0,
                  .gamma = AA_DEFAULT_GAMMA,
                  .grid = 0};
  return aa;
}

double render_clock(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* ---- Comparing colours --------------------------------------------------- */

render_metric render_metric_make(double working_gamma, double aa_gamma) {
  render_metric m = {working_gamma, 1.0 / aa_gamma};
  return m;
}

/* Negative channels (and NaN) compare as 0, as POV-Ray's do; channels
 * above 1 are not clipped.  POV-Ray keeps colours in single precision, and
 * comparing at that precision decides exact ties (a coverage of 1 - 0.7
 * against a threshold of 0.3) the way it does: with doubles, 9 of 1765
 * resampled pixels of a fisheye scene came out differently. */
static double map_channel(const render_metric *m, double v) {
  float f = (float)v;
  if (!(f > 0)) return 0;
  double lin = m->decode == 1 ? f : pow(f, m->decode);
  return (float)pow(lin, m->encode);
}

render_sample render_metric_map(const render_metric *m, render_sample s) {
  render_sample k = {rgb_make(map_channel(m, s.c.r), map_channel(m, s.c.g),
                              map_channel(m, s.c.b)),
                     (float)s.t};
  return k;
}

double render_colour_distance(render_sample a, render_sample b) {
  return fabs(a.c.r - b.c.r) + fabs(a.c.g - b.c.g) + fabs(a.c.b - b.c.b) +
         fabs(a.t - b.t);
}

static render_sample sample_add(render_sample a, render_sample b) {
  render_sample s = {rgb_add(a.c, b.c), a.t + b.t};
  return s;
}

static render_sample sample_scale(render_sample a, double k) {
  render_sample s = {rgb_scale(a.c, k), a.t * k};
  return s;
}

/* ---- Where samples go ---------------------------------------------------- */

/* The finaliser of SplitMix64 (Steele, Lea and Flood 2014): every input
 * bit changes about half the output bits. */
static uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double render_jitter(int x, int y, int k, int axis) {
  uint64_t pixel = (uint64_t)(uint32_t)x << 32 | (uint32_t)y;
  uint64_t h = mix64(JITTER_SEED ^ pixel);
  h = mix64(h ^ ((uint64_t)(uint32_t)k << 1 | (uint64_t)(axis & 1)));
  return (double)(h >> 11) * 0x1.0p-53; /* the top 53 bits */
}

void render_adaptive_sample(int x, int y, int kx, int ky, int n, double jitter,
                            double *px, double *py) {
  double step = 1.0 / n;
  double dx = (kx + 0.5) * step - 0.5, dy = (ky + 0.5) * step - 0.5;
  if (jitter > 0) {
    int k = ky * n + kx;
    dx += jitter * step * (render_jitter(x, y, k, 0) - 0.5);
    dy += jitter * step * (render_jitter(x, y, k, 1) - 0.5);
  }
  *px = x + 0.5 + dx;
  *py = y + 0.5 + dy;
}

void render_recursive_point(int x, int y, int a, int b, int depth,
                            double jitter, double *px, double *py) {
  int m = 1 << (depth - 1);
  *px = x + (double)a / m;
  *py = y + (double)b / m;
  bool corner = (a == 0 || a == m) && (b == 0 || b == m);
  if (jitter > 0 && !corner) {
    double spread = jitter / ((1 << depth) + 1);
    int k = b * (m + 1) + a;
    *px += spread * (render_jitter(x, y, k, 0) - 0.5);
    *py += spread * (render_jitter(x, y, k, 1) - 0.5);
  }
}

void render_stratified_sample(int x, int y, int kx, int ky, int n,
                              double jitter, double *px, double *py) {
  double dx = kx + 0.5, dy = ky + 0.5;
  if (jitter > 0) {
    int k = ky * n + kx;
    dx += jitter * (render_jitter(x, y, k, 0) - 0.5);
    dy += jitter * (render_jitter(x, y, k, 1) - 0.5);
  }
  *px = x + dx / n;
  *py = y + dy / n;
}

render_sample render_adaptive_average(render_sample centre,
                                      const render_sample *samples, int n2) {
  render_sample sum = centre;
  for (int i = 0; i < n2; i++) sum = sample_add(sum, samples[i]);
  return sample_scale(sum, 1.0 / (n2 + 1));
}

/* ---- The job and its tiles ----------------------------------------------- */

typedef struct job {
  render_sampler fn;
  void *ctx;
  const render_aa *aa;
  render_metric metric;
  framebuf *fb;
  int tiles_x, tiles_y, n_tiles;
  int pass; /* 0: one sample per pixel or corner; 1: supersampling */
  /* method 1: every pixel's centre sample, and those of the row above and
   * the column left of the image (edge pixels are compared with them) */
  render_sample *centre, *above, *left;
  /* method 2: the (width + 1) x (height + 1) pixel corners, as traced and
   * mapped for comparison */
  render_sample *corner, *corner_key;
  atomic_int next_tile;
  atomic_int tiles_done; /* over all passes */
} job;

typedef struct worker {
  job *j;
  render_stats stats;
  pthread_t th;
  /* method 1: the tile's current colours, mapped, and which are resampled */
  render_sample *val, *key;
  unsigned char *done;
  /* method 2: one pixel's grid of samples; an entry is valid for the
   * current pixel when its stamp is now */
  render_sample *gval, *gkey;
  uint32_t *stamp;
  uint32_t now;
} worker;

typedef struct tile {
  int x0, y0, x1, y1; /* pixels [x0, x1) x [y0, y1) */
} tile;

static tile tile_at(const job *j, int t) {
  tile r;
  r.x0 = t % j->tiles_x * RENDER_TILE;
  r.y0 = t / j->tiles_x * RENDER_TILE;
  r.x1 = r.x0 + RENDER_TILE < j->fb->width ? r.x0 + RENDER_TILE : j->fb->width;
  r.y1 =
      r.y0 + RENDER_TILE < j->fb->height ? r.y0 + RENDER_TILE : j->fb->height;
  return r;
}

static render_sample sample(const job *j, double x, double y, bool super) {
  return j->fn(j->ctx, x, y, super);
}

static rgb *pixel(const job *j, int x, int y) {
  return &j->fb->px[(size_t)y * j->fb->width + x];
}

/* No anti-aliasing: one ray through each pixel centre. */
static void one_sample_tile(const job *j, const tile *t) {
  for (int y = t->y0; y < t->y1; y++)
    for (int x = t->x0; x < t->x1; x++)
      *pixel(j, x, y) = sample(j, x + 0.5, y + 0.5, false).c;
}

/* --samples: n x n stratified samples, box filter. */
static void stratified_tile(const job *j, const tile *t) {
  int n = j->aa->grid;
  for (int y = t->y0; y < t->y1; y++)
    for (int x = t->x0; x < t->x1; x++) {
      rgb sum = rgb_grey(0);
      for (int ky = 0; ky < n; ky++)
        for (int kx = 0; kx < n; kx++) {
          double px, py;
          render_stratified_sample(x, y, kx, ky, n, j->aa->jitter, &px, &py);
          sum = rgb_add(sum, sample(j, px, py, true).c);
        }
      *pixel(j, x, y) = rgb_scale(sum, 1.0 / (n * n));
    }
}

/* ---- Method 1 (POV-Ray's +AM1) ----------------------------------------------
 *
 * POV-Ray renders 32x32 blocks, each with the centre samples of the row
 * above it and the column left of it (outside the image too).  In a
 * block, row by row and left to right, the centre sample of each pixel is
 * compared with the current colour of its left and its upper neighbour;
 * when they differ by the threshold or more, both are resampled (each
 * pixel at most once), except that a neighbour outside the block is only
 * a centre sample and is never changed.  A resampled pixel's new colour
 * is what later pixels are compared with.  All of this was found by
 * rendering probe scenes with POV-Ray 3.7; it makes the image depend on
 * the block grid, so our tiles are the blocks.  Pass 0 traces all the
 * centres, pass 1 resamples tile by tile from them, so a tile never waits
 * for another. */

static void adaptive_centres_tile(const job *j, const tile *t) {
  int w = j->fb->width;
  for (int y = t->y0; y < t->y1; y++)
    for (int x = t->x0; x < t->x1; x++)
      j->centre[(size_t)y * w + x] = sample(j, x + 0.5, y + 0.5, false);
  if (t->y0 == 0)
    for (int x = t->x0; x < t->x1; x++)
      j->above[x] = sample(j, x + 0.5, -0.5, false);
  if (t->x0 == 0)
    for (int y = t->y0; y < t->y1; y++)
      j->left[y] = sample(j, -0.5, y + 0.5, false);
}

/* The centre sample of pixel (x, y), which may be just above or left of
 * the image, mapped for comparison. */
static render_sample centre_key(const job *j, int x, int y) {
  render_sample c = y < 0   ? j->above[x]
                    : x < 0 ? j->left[y]
                            : j->centre[(size_t)y * j->fb->width + x];
  return render_metric_map(&j->metric, c);
}

static void resample(worker *wk, const tile *t, int x, int y) {
  const job *j = wk->j;
  int i = (y - t->y0) * RENDER_TILE + (x - t->x0);
  if (wk->done[i]) return;
  wk->done[i] = 1;
  int n = j->aa->depth;
  render_sample s[RENDER_AA_MAX_DEPTH * RENDER_AA_MAX_DEPTH];
  for (int ky = 0; ky < n; ky++)
    for (int kx = 0; kx < n; kx++) {
      double px, py;
      render_adaptive_sample(x, y, kx, ky, n, j->aa->jitter, &px, &py);
      s[ky * n + kx] = sample(j, px, py, true);
    }
  render_sample centre = j->centre[(size_t)y * j->fb->width + x];
  wk->val[i] = render_adaptive_average(centre, s, n * n);
  wk->key[i] = render_metric_map(&j->metric, wk->val[i]);
}

/* Compares pixel (x, y)'s centre sample with the current colour of its
 * neighbour (nx, ny), left or above, and resamples both when they differ
 * (a neighbour in another tile only by its centre, and not resampled). */
static void compare(worker *wk, const tile *t, int x, int y, int nx, int ny) {
  const job *j = wk->j;
  bool in_tile = nx >= t->x0 && ny >= t->y0;
  render_sample nk = in_tile
                         ? wk->key[(ny - t->y0) * RENDER_TILE + (nx - t->x0)]
                         : centre_key(j, nx, ny);
  if (render_colour_distance(centre_key(j, x, y), nk) < j->aa->threshold)
    return;
  if (in_tile) resample(wk, t, nx, ny);
  resample(wk, t, x, y);
}

static void adaptive_tile(worker *wk, const tile *t) {
  const job *j = wk->j;
  for (int y = t->y0; y < t->y1; y++)
    for (int x = t->x0; x < t->x1; x++) {
      int i = (y - t->y0) * RENDER_TILE + (x - t->x0);
      wk->val[i] = j->centre[(size_t)y * j->fb->width + x];
      wk->key[i] = render_metric_map(&j->metric, wk->val[i]);
      wk->done[i] = 0;
    }
  for (int y = t->y0; y < t->y1; y++)
    for (int x = t->x0; x < t->x1; x++) {
      compare(wk, t, x, y, x - 1, y);
      compare(wk, t, x, y, x, y - 1);
    }
  for (int y = t->y0; y < t->y1; y++)
    for (int x = t->x0; x < t->x1; x++)
      *pixel(j, x, y) = wk->val[(y - t->y0) * RENDER_TILE + (x - t->x0)].c;
}

/* ---- Method 2 (POV-Ray's +AM2) ----------------------------------------------
 *
 * Samples at the pixel corners (never jittered); a cell whose four corner
 * samples include any two that differ by the threshold or more is split
 * into four, down to depth - 1 splits, and a cell's colour is the mean of
 * its corners' or of its four quarters'.  Samples are shared inside a
 * pixel, not between pixels (POV-Ray's sample counts show the same).
 * Pass 0 traces the corners, pass 1 subdivides pixel by pixel. */

static void recursive_corners_tile(const job *j, const tile *t) {
  int w = j->fb->width, h = j->fb->height;
  int x1 = t->x1 == w ? w + 1 : t->x1, y1 = t->y1 == h ? h + 1 : t->y1;
  for (int y = t->y0; y < y1; y++)
    for (int x = t->x0; x < x1; x++) {
      size_t i = (size_t)y * (w + 1) + x;
      j->corner[i] = sample(j, x, y, false);
      j->corner_key[i] = render_metric_map(&j->metric, j->corner[i]);
    }
}

typedef struct cell_ctx {
  worker *wk;
  int x, y; /* the pixel */
  int m;    /* grid cells a side: 2^(depth - 1) */
} cell_ctx;

/* The grid index of point (a, b), traced on first use in this pixel. */
static int grid_point(const cell_ctx *c, int a, int b) {
  worker *wk = c->wk;
  const job *j = wk->j;
  int i = b * (c->m + 1) + a;
  if (wk->stamp[i] == wk->now) return i;
  double px, py;
  render_recursive_point(c->x, c->y, a, b, j->aa->depth, j->aa->jitter, &px,
                         &py);
  wk->gval[i] = sample(j, px, py, true);
  wk->gkey[i] = render_metric_map(&j->metric, wk->gval[i]);
  wk->stamp[i] = wk->now;
  return i;
}

static bool corners_differ(const worker *wk, const int i[4], double t) {
  for (int p = 0; p < 4; p++)
    for (int q = p + 1; q < 4; q++)
      if (render_colour_distance(wk->gkey[i[p]], wk->gkey[i[q]]) >= t)
        return true;
  return false;
}

/* The colour of the cell of s x s grid steps whose top left is (a, b). */
static render_sample cell(const cell_ctx *c, int a, int b, int s) {
  const worker *wk = c->wk;
  int i[4] = {grid_point(c, a, b), grid_point(c, a + s, b),
              grid_point(c, a, b + s), grid_point(c, a + s, b + s)};
  render_sample sum;
  if (s > 1 && corners_differ(wk, i, wk->j->aa->threshold)) {
    int h = s / 2;
    sum = cell(c, a, b, h);
    sum = sample_add(sum, cell(c, a + h, b, h));
    sum = sample_add(sum, cell(c, a, b + h, h));
    sum = sample_add(sum, cell(c, a + h, b + h, h));
  } else {
    sum = sample_add(sample_add(wk->gval[i[0]], wk->gval[i[1]]),
                     sample_add(wk->gval[i[2]], wk->gval[i[3]]));
  }
  return sample_scale(sum, 0.25);
}

/* Starts a pixel: forgets the last pixel's grid and puts in the corners. */
static void grid_start(const cell_ctx *c) {
  worker *wk = c->wk;
  const job *j = wk->j;
  size_t n = (size_t)(c->m + 1) * (c->m + 1);
  if (++wk->now == 0) { /* the stamps wrapped: clear them */
    memset(wk->stamp, 0, n * sizeof *wk->stamp);
    wk->now = 1;
  }
  int w1 = j->fb->width + 1;
  for (int b = 0; b <= c->m; b += c->m)
    for (int a = 0; a <= c->m; a += c->m) {
      int i = b * (c->m + 1) + a;
      size_t k = (size_t)(c->y + b / c->m) * w1 + (c->x + a / c->m);
      wk->gval[i] = j->corner[k];
      wk->gkey[i] = j->corner_key[k];
      wk->stamp[i] = wk->now;
    }
}

static void recursive_tile(worker *wk, const tile *t) {
  int m = 1 << (wk->j->aa->depth - 1);
  for (int y = t->y0; y < t->y1; y++)
    for (int x = t->x0; x < t->x1; x++) {
      cell_ctx c = {wk, x, y, m};
      grid_start(&c);
      *pixel(wk->j, x, y) = cell(&c, 0, 0, m).c;
    }
}

/* ---- Passes over the tiles, on worker threads ---------------------------- */

static int pass_count(const render_aa *aa) {
  return aa->method == RENDER_ADAPTIVE || aa->method == RENDER_RECURSIVE ? 2
                                                                         : 1;
}

static void run_tile(worker *wk, int n) {
  const job *j = wk->j;
  tile t = tile_at(j, n);
  switch (j->aa->method) {
  case RENDER_ONE_SAMPLE: one_sample_tile(j, &t); break;
  case RENDER_STRATIFIED: stratified_tile(j, &t); break;
  case RENDER_ADAPTIVE:
    if (j->pass == 0)
      adaptive_centres_tile(j, &t);
    else
      adaptive_tile(wk, &t);
    break;
  case RENDER_RECURSIVE:
    if (j->pass == 0)
      recursive_corners_tile(j, &t);
    else
      recursive_tile(wk, &t);
    break;
  }
}

static void *work(void *arg) {
  worker *wk = arg;
  job *j = wk->j;
  render_stats *saved = stats_current;
  stats_current = &wk->stats;
  for (;;) {
    int tile = atomic_fetch_add(&j->next_tile, 1);
    if (tile >= j->n_tiles) break;
    run_tile(wk, tile);
    atomic_fetch_add(&j->tiles_done, 1);
  }
  stats_current = saved;
  return NULL;
}

/* Redraws the progress line until `until` tiles of all passes are done. */
static void show_progress(job *j, double start, int until, int total) {
  int done;
  while ((done = atomic_load(&j->tiles_done)) < until) {
    double el = render_clock() - start;
    double left = done ? el * (total - done) / done : 0;
    fprintf(stderr, "\rrendering %3d%%  %d:%02d elapsed  %d:%02d left ",
            done * 100 / total, (int)el / 60, (int)el % 60, (int)left / 60,
            (int)left % 60);
    fflush(stderr);
    usleep(PROGRESS_PERIOD_US);
  }
}

static void run_pass(job *j, worker *wk, int n, bool progress, double start) {
  atomic_store(&j->next_tile, 0);
  int started = 0;
  for (int i = 0; i < n; i++) {
    if (pthread_create(&wk[i].th, NULL, work, &wk[i]) != 0) break;
    started++;
  }
  if (started == 0) work(&wk[0]); /* no threads at all: render here */
  if (progress && started)
    show_progress(j, start, (j->pass + 1) * j->n_tiles,
                  pass_count(j->aa) * j->n_tiles);
  for (int i = 0; i < started; i++) pthread_join(wk[i].th, NULL);
}

static int core_count(void) {
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? (int)n : 1;
}

static void job_buffers(job *j) {
  size_t w = (size_t)j->fb->width, h = (size_t)j->fb->height;
  if (j->aa->method == RENDER_ADAPTIVE) {
    j->centre = xmalloc(w * h * sizeof *j->centre);
    j->above = xmalloc(w * sizeof *j->above);
    j->left = xmalloc(h * sizeof *j->left);
  } else if (j->aa->method == RENDER_RECURSIVE) {
    j->corner = xmalloc((w + 1) * (h + 1) * sizeof *j->corner);
    j->corner_key = xmalloc((w + 1) * (h + 1) * sizeof *j->corner_key);
  }
}

static void worker_buffers(worker *wk, const render_aa *aa) {
  if (aa->method == RENDER_ADAPTIVE) {
    wk->val = xmalloc(RENDER_TILE * RENDER_TILE * sizeof *wk->val);
    wk->key = xmalloc(RENDER_TILE * RENDER_TILE * sizeof *wk->key);
    wk->done = xmalloc(RENDER_TILE * RENDER_TILE);
  } else if (aa->method == RENDER_RECURSIVE) {
    size_t m1 = ((size_t)1 << (aa->depth - 1)) + 1;
    wk->gval = xmalloc(m1 * m1 * sizeof *wk->gval);
    wk->gkey = xmalloc(m1 * m1 * sizeof *wk->gkey);
    wk->stamp = xcalloc(m1 * m1, sizeof *wk->stamp);
  }
}

static void worker_free(worker *wk) {
  free(wk->val);
  free(wk->key);
  free(wk->done);
  free(wk->gval);
  free(wk->gkey);
  free(wk->stamp);
}

void render_frame(render_sampler fn, void *ctx, const render_options *o,
                  double working_gamma, framebuf *fb, render_stats *stats) {
  job j;
  memset(&j, 0, sizeof j);
  j.fn = fn;
  j.ctx = ctx;
  j.aa = &o->aa;
  j.metric = render_metric_make(working_gamma, o->aa.gamma);
  j.fb = fb;
  j.tiles_x = (fb->width + RENDER_TILE - 1) / RENDER_TILE;
  j.tiles_y = (fb->height + RENDER_TILE - 1) / RENDER_TILE;
  j.n_tiles = j.tiles_x * j.tiles_y;
  job_buffers(&j);
  int n = o->threads > 0 ? o->threads : core_count();
  worker *wk = xcalloc((size_t)n, sizeof *wk);
  for (int i = 0; i < n; i++) {
    wk[i].j = &j;
    worker_buffers(&wk[i], &o->aa);
  }
  double start = render_clock();
  for (j.pass = 0; j.pass < pass_count(&o->aa); j.pass++)
    run_pass(&j, wk, n, o->progress, start);
  if (o->progress) fprintf(stderr, "\r%60s\r", "");
  if (stats) memset(stats, 0, sizeof *stats);
  for (int i = 0; i < n; i++) {
    if (stats) stats_add(stats, &wk[i].stats);
    worker_free(&wk[i]);
  }
  free(wk);
  free(j.centre);
  free(j.above);
  free(j.left);
  free(j.corner);
  free(j.corner_key);
}

/* ---- Rendering a scene --------------------------------------------------- */

typedef struct scene_sampler {
  const tracer *tr;
  const camera *cam;
  int width, height;
} scene_sampler;

/* The tracer's colour at (x, y), with t = 1 where the camera has no ray
 * (POV-Ray's transparent black; counted as a ray all the same, as POV-Ray
 * does).  The tracer counts its rays as camera rays; a supersample's are
 * moved to their own count. */
static render_sample trace_sample(void *ctx, double x, double y, bool super) {
  const scene_sampler *ss = ctx;
  render_stats *st = stats_current;
  uint64_t before = st ? st->rays[RAY_CAMERA] : 0;
  render_sample s = {rgb_grey(0), 0};
  ray r;
  if (camera_focal_blur(ss->cam))
    s.c = trace_pixel_sample(ss->tr, x, y, ss->width, ss->height);
  else if (camera_ray_at(ss->cam, x, y, ss->width, ss->height, &r))
    s.c = trace_camera_ray(ss->tr, &r);
  else {
    s.t = 1;
    if (st) st->rays[RAY_CAMERA]++; /* counted as POV-Ray counts it */
  }
  if (super && st) {
    uint64_t n = st->rays[RAY_CAMERA] - before;
    st->rays[RAY_CAMERA] -= n;
    st->rays[RAY_SUPERSAMPLE] += n;
  }
  return s;
}

/* The gamma the scene's colours are in (POVRAY-PARITY.md, gamma): with
 * gamma handling off, POV-Ray compares them as if linear. */
static double working_gamma(const scene *s) {
  return s->gamma_on && s->assumed_gamma > 0 ? s->assumed_gamma : 1;
}

bool render_scene(scene *s, const render_options *o, framebuf *fb,
                  render_stats *stats, render_times *times) {
  double t0 = render_clock();
  world w;
  world_build_with(&w, s,
                   &(world_setup){o->accel, o->first_hit, fb->width, fb->height,
                                  o->aabb_only});
  tracer tr;
  tracer_init(&tr, &w, o->aa.method != RENDER_ONE_SAMPLE);
  scene_sampler ss = {&tr, &s->cam, fb->width, fb->height};
  double t1 = render_clock();
  render_frame(trace_sample, &ss, o, working_gamma(s), fb, stats);
  if (stats) {
    stats->sphere_bounded = w.tree.n_by_kind[BOUND_SPHERE];
    stats->obb_bounded = w.tree.n_by_kind[BOUND_OBB];
  }
  world_free(&w);
  if (times) {
    times->prepare = t1 - t0;
    times->render = render_clock() - t1;
    times->plan = tr.plan;
  }
  return true;
}
