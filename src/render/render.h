/* Rendering a prepared scene into a frame buffer: square tiles handed to
 * worker threads from a shared queue.  Every pixel is computed from the
 * scene alone, so the image is the same for any number of threads. */
#ifndef SCRY_RENDER_RENDER_H
#define SCRY_RENDER_RENDER_H

#include <stdbool.h>

#include "image/image.h"
#include "render/stats.h"
#include "scene/scene.h"

/* Tile edge in pixels (POV-Ray renders 32x32 blocks too). */
#define RENDER_TILE 32

typedef struct render_options {
  int width, height;
  int threads;   /* 0: one per core */
  bool progress; /* percent done and time left on stderr */
} render_options;

typedef struct render_times {
  double prepare, render; /* seconds */
} render_times;

bool render_scene(scene *s, const render_options *o, framebuf *fb,
                  render_stats *stats, render_times *times);

/* Wall-clock seconds, for timing. */
double render_clock(void);

#endif
