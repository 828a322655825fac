#include "render/render.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "render/camera.h"
#include "render/trace.h"
#include "render/world.h"
#include "util/arena.h"

/* How often the progress line is redrawn, in microseconds. */
#define PROGRESS_PERIOD_US 250000

typedef struct job {
  const scene *s;
  const render_options *o;
  tracer tr;
  framebuf *fb;
  int tiles_x, tiles_y;
  atomic_int next_tile;
  atomic_int tiles_done;
} job;

typedef struct worker {
  job *j;
  render_stats stats;
  pthread_t th;
} worker;

double render_clock(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void render_tile(job *j, int tile) {
  int tx = tile % j->tiles_x, ty = tile / j->tiles_x;
  int x0 = tx * RENDER_TILE, y0 = ty * RENDER_TILE;
  int w = j->fb->width, h = j->fb->height;
  for (int y = y0; y < y0 + RENDER_TILE && y < h; y++) {
    for (int x = x0; x < x0 + RENDER_TILE && x < w; x++) {
      ray r = camera_ray(&j->s->cam, x + 0.5, y + 0.5, w, h);
      j->fb->px[(size_t)y * w + x] = trace_camera_ray(&j->tr, &r);
    }
  }
}

static void *work(void *arg) {
  worker *wk = arg;
  job *j = wk->j;
  stats_current = &wk->stats;
  int n = j->tiles_x * j->tiles_y;
  for (;;) {
    int tile = atomic_fetch_add(&j->next_tile, 1);
    if (tile >= n) break;
    render_tile(j, tile);
    atomic_fetch_add(&j->tiles_done, 1);
  }
  stats_current = NULL;
  return NULL;
}

static void show_progress(job *j, double start, int total) {
  int done;
  while ((done = atomic_load(&j->tiles_done)) < total) {
    double el = render_clock() - start;
    double left = done ? el * (total - done) / done : 0;
    fprintf(stderr, "\rrendering %3d%%  %d:%02d elapsed  %d:%02d left ",
            done * 100 / total, (int)el / 60, (int)el % 60, (int)left / 60,
            (int)left % 60);
    fflush(stderr);
    usleep(PROGRESS_PERIOD_US);
  }
  fprintf(stderr, "\r%60s\r", "");
}

static int core_count(void) {
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? (int)n : 1;
}

bool render_scene(scene *s, const render_options *o, framebuf *fb,
                  render_stats *stats, render_times *times) {
  double t0 = render_clock();
  job j;
  memset(&j, 0, sizeof j);
  j.s = s;
  j.o = o;
  j.fb = fb;
  world w;
  world_build(&w, s);
  tracer_init(&j.tr, &w);
  j.tiles_x = (fb->width + RENDER_TILE - 1) / RENDER_TILE;
  j.tiles_y = (fb->height + RENDER_TILE - 1) / RENDER_TILE;
  double t1 = render_clock();
  int n = o->threads > 0 ? o->threads : core_count();
  worker *wk = xcalloc((size_t)n, sizeof *wk);
  int started = 0;
  for (int i = 0; i < n; i++) {
    wk[i].j = &j;
    if (pthread_create(&wk[i].th, NULL, work, &wk[i]) != 0) break;
    started++;
  }
  if (started == 0) work(&wk[0]); /* no threads at all: render here */
  if (o->progress && started) show_progress(&j, t1, j.tiles_x * j.tiles_y);
  for (int i = 0; i < started; i++) pthread_join(wk[i].th, NULL);
  memset(stats, 0, sizeof *stats);
  for (int i = 0; i < n; i++) stats_add(stats, &wk[i].stats);
  free(wk);
  world_free(&w);
  if (times) {
    times->prepare = t1 - t0;
    times->render = render_clock() - t1;
  }
  return true;
}
