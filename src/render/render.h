/* Rendering a prepared scene into a frame buffer: square tiles handed to
 * worker threads from a shared queue, with POV-Ray 3.7's anti-aliasing
 * (POVRAY-PARITY.md, anti-aliasing) or a fixed stratified supersampling.
 * Every pixel is computed from the scene alone, so the image is the same
 * for any number of threads. */
#ifndef SCRY_RENDER_RENDER_H
#define SCRY_RENDER_RENDER_H

#include <stdbool.h>
#include <stdint.h>

#include "image/image.h"
#include "render/plan.h"
#include "render/stats.h"
#include "render/world.h"
#include "scene/scene.h"

/* Tile edge in pixels.  It is also the block of sampling method 1, whose
 * result depends on it: 32 is POV-Ray's default Render_Block_Size. */
#define RENDER_TILE 32

/* Antialias_Depth's range (POV-Ray 3.7 documents 1..9). */
#define RENDER_AA_MIN_DEPTH 1
#define RENDER_AA_MAX_DEPTH 9
/* --samples: the largest grid edge (n x n samples per pixel). */
#define RENDER_MAX_GRID 64

typedef enum render_sampling {
  RENDER_ONE_SAMPLE, /* one ray through each pixel centre */
  RENDER_ADAPTIVE,   /* POV-Ray's +AM1: resample where neighbours differ */
  RENDER_RECURSIVE,  /* POV-Ray's +AM2: corners, subdivided where they differ */
  RENDER_STRATIFIED, /* --samples: n x n jittered grid, box filter */
} render_sampling;

typedef struct render_aa {
  render_sampling method;
  double threshold; /* colour distance at which to resample, 0..1 */
  int depth;        /* method 1: n x n samples; method 2: depth-1 splits */
  double jitter;    /* 0: none; else the amount, up to 1 (whole stratum) */
  double gamma;     /* Antialias_Gamma: colours compared as x^(1/gamma) */
  int grid;         /* RENDER_STRATIFIED: n, for n x n samples per pixel */
} render_aa;

typedef struct render_options {
  int width, height;
  int threads;   /* 0: one per core */
  bool progress; /* percent done and time left on stderr */
  render_aa aa;
  world_accel accel; /* 0: the bounding hierarchy */
  bool first_hit;    /* a first-hit buffer for camera rays */
  bool aabb_only;    /* no bounding spheres or oriented boxes (bvh.h) */
} render_options;

/* No anti-aliasing, and POV-Ray's values for the rest (+A0.3 +R3 +J1
 * +AG2.5 when it is switched on). */
render_aa render_aa_default(void);

typedef struct render_times {
  double prepare, render; /* seconds */
  effect_plan plan;       /* what the tracer simulated */
} render_times;

bool render_scene(scene *s, const render_options *o, framebuf *fb,
                  render_stats *stats, render_times *times);

/* Wall-clock seconds, for timing. */
double render_clock(void);

/* ---- The sampling machinery, open for tests ------------------------- */

/* One sample: the colour seen, and its transparency t as POV-Ray takes
 * it: 1 where the camera sees nothing (outside a fisheye's circle), else
 * 0.  The image has no alpha channel; only the comparisons use t. */
typedef struct render_sample {
  rgb c;
  double t;
} render_sample;

/* The sample seen through image position (x, y), x from 0 (left edge) to
 * width, y from 0 (top edge) to height.  super says whether the ray is a
 * supersample or a camera ray (render/stats.h), for counting.  Called
 * from several threads at once. */
typedef render_sample (*render_sampler)(void *ctx, double x, double y,
                                        bool super);

/* Renders fb (o->width x o->height) from a sampler.  working_gamma is the
 * scene's (1 when gamma handling is off): colours are compared in
 * linear light re-encoded with o->aa.gamma.  Counts go to stats (each
 * worker's stats_current), which may be NULL. */
void render_frame(render_sampler fn, void *ctx, const render_options *o,
                  double working_gamma, framebuf *fb, render_stats *stats);

/* How POV-Ray compares two samples: each colour channel decoded from the
 * working gamma to linear light, negatives taken as 0, encoded with
 * 1/aa_gamma; the distance is |dR| + |dG| + |dB| + |dt| of the encoded
 * samples (t as it is). */
typedef struct render_metric {
  double decode, encode; /* exponents: working gamma, 1 / aa gamma */
} render_metric;

render_metric render_metric_make(double working_gamma, double aa_gamma);
render_sample render_metric_map(const render_metric *m, render_sample s);
double render_colour_distance(render_sample mapped_a, render_sample mapped_b);

/* A deterministic value in [0, 1) for jittering sample k of pixel (x, y)
 * along axis 0 (x) or 1 (y): the same on every run and thread. */
double render_jitter(int x, int y, int k, int axis);

/* Sample positions in image coordinates (as render_sampler takes them).
 * Method 1, sample (kx, ky) of pixel (x, y) on its n x n grid: stratum
 * centres (k + 0.5)/n - 0.5 from the pixel centre, jittered uniformly over
 * jitter times the stratum (POV-Ray's placement, measured). */
void render_adaptive_sample(int x, int y, int kx, int ky, int n, double jitter,
                            double *px, double *py);
/* Method 2 at depth d, point (a, b) of pixel (x, y)'s grid of
 * m = 2^(d-1) cells a side: x + a/m, y + b/m; points other than the
 * pixel's corners are jittered uniformly over jitter/(2^d + 1) (POV-Ray's
 * spread, measured). */
void render_recursive_point(int x, int y, int a, int b, int depth,
                            double jitter, double *px, double *py);
/* --samples, sample (kx, ky) of pixel (x, y)'s n x n grid: anywhere in its
 * stratum with jitter 1, at the stratum centre with jitter 0. */
void render_stratified_sample(int x, int y, int kx, int ky, int n,
                              double jitter, double *px, double *py);

/* Method 1's resampled pixel: the centre sample and the n2 grid samples
 * with equal weights, (centre + sum) / (n2 + 1). */
render_sample render_adaptive_average(render_sample centre,
                                      const render_sample *samples, int n2);

#endif
