#include "image/compare.h"

#include <math.h>
#include <stdlib.h>

bool image_compare(const image8 *test, const image8 *ref, int tolerance,
                   compare_result *r, image8 *diff) {
  if (test->width != ref->width || test->height != ref->height) return false;
  long n = (long)test->width * test->height;
  r->pixels = n;
  r->within = 0;
  r->max_diff = 0;
  double sum = 0, sq = 0;
  if (diff && !image8_init(diff, ref->width, ref->height)) diff = NULL;
  for (long i = 0; i < n; i++) {
    int worst = 0;
    for (int c = 0; c < 3; c++) {
      int d = abs((int)test->px[i * 3 + c] - (int)ref->px[i * 3 + c]);
      if (d > worst) worst = d;
      sum += d;
      sq += (double)d * d;
    }
    if (worst <= tolerance) r->within++;
    if (worst > r->max_diff) r->max_diff = worst;
    if (diff) {
      uint8_t *p = diff->px + i * 3;
      const uint8_t *q = ref->px + i * 3;
      int grey = (q[0] + q[1] + q[2]) / 12;
      p[0] = p[1] = p[2] = (uint8_t)grey;
      if (worst > tolerance) {
        int red = 128 + worst / 2;
        p[0] = (uint8_t)(red > 255 ? 255 : red);
        p[1] = p[2] = 0;
      }
    }
  }
  r->share = n ? (double)r->within / (double)n : 1;
  r->mean_diff = n ? sum / (3.0 * (double)n) : 0;
  double mse = n ? sq / (3.0 * (double)n) : 0;
  r->psnr = mse > 0 ? 10 * log10(255.0 * 255.0 / mse) : INFINITY;
  return true;
}

static int channel_diff(const uint8_t *a, const uint8_t *b) {
  int worst = 0;
  for (int c = 0; c < 3; c++) {
    int d = abs((int)a[c] - (int)b[c]);
    if (d > worst) worst = d;
  }
  return worst;
}

long image_count_speckles(const image8 *img, int threshold) {
  long count = 0;
  int w = img->width;
  for (int y = 1; y + 1 < img->height; y++) {
    for (int x = 1; x + 1 < w; x++) {
      const uint8_t *p = img->px + ((size_t)y * w + x) * 3;
      bool isolated = true;
      for (int dy = -1; dy <= 1 && isolated; dy++)
        for (int dx = -1; dx <= 1 && isolated; dx++) {
          if (!dx && !dy) continue;
          const uint8_t *q = img->px + ((size_t)(y + dy) * w + (x + dx)) * 3;
          if (channel_diff(p, q) <= threshold) isolated = false;
        }
      count += isolated;
    }
  }
  return count;
}
