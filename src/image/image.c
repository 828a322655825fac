#include "image/image.h"

#include <math.h>
#include <stdlib.h>

#include "util/arena.h"

bool framebuf_init(framebuf *fb, int width, int height) {
  fb->width = width;
  fb->height = height;
  /* The render threads touch the image first.  In 4 KiB pages a
   * 1920x1080 image is 12,000 page faults, taken while rendering and
   * slower on two threads than on one (a tenth of a simple scene's
   * render time on one thread, more on two); in 2 MiB pages it is 25. */
  fb->px = mem_calloc((size_t)width * (size_t)height, sizeof *fb->px);
  return fb->px != NULL;
}

void framebuf_free(framebuf *fb) {
  free(fb->px);
  fb->px = NULL;
}

bool image8_init(image8 *img, int width, int height) {
  img->width = width;
  img->height = height;
  img->px = mem_calloc((size_t)width * (size_t)height, 3);
  return img->px != NULL;
}

void image8_free(image8 *img) {
  free(img->px);
  img->px = NULL;
}

/* The sRGB transfer function (IEC 61966-2-1), encoding. */
static double srgb_encode(double x) {
  return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1 / 2.4) - 0.055;
}

double encode_channel(const encoding *e, double v) {
  if (!e->gamma_on) return v;
  if (v <= 0) return 0;
  double lin = e->working_gamma == 1 ? v : pow(v, e->working_gamma);
  return srgb_encode(lin);
}

/* floor(clip(v, 0, 1) * 255 + 0.5): clipping happens only here. */
uint8_t quantise(double v) {
  if (!(v > 0)) return 0;
  if (v >= 1) return 255;
  return (uint8_t)floor(v * 255 + 0.5);
}

void framebuf_encode(const framebuf *fb, const encoding *e, image8 *out) {
  size_t n = (size_t)fb->width * (size_t)fb->height;
  for (size_t i = 0; i < n; i++) {
    out->px[i * 3 + 0] = quantise(encode_channel(e, fb->px[i].r));
    out->px[i * 3 + 1] = quantise(encode_channel(e, fb->px[i].g));
    out->px[i * 3 + 2] = quantise(encode_channel(e, fb->px[i].b));
  }
}
