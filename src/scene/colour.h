/* Colours.  rgb is a colour of light or of a surface in the working
 * colour space; rgbft adds POV-Ray's filter and transmit. */
#ifndef SCRY_SCENE_COLOUR_H
#define SCRY_SCENE_COLOUR_H

#include <math.h>

typedef struct rgb {
  double r, g, b;
} rgb;

typedef struct rgbft {
  double r, g, b, f, t;
} rgbft;

static inline rgb rgb_make(double r, double g, double b) {
  rgb c = {r, g, b};
  return c;
}
static inline rgb rgb_grey(double v) {
  return rgb_make(v, v, v);
}
static inline rgb rgb_add(rgb a, rgb b) {
  return rgb_make(a.r + b.r, a.g + b.g, a.b + b.b);
}
static inline rgb rgb_mul(rgb a, rgb b) {
  return rgb_make(a.r * b.r, a.g * b.g, a.b * b.b);
}
static inline rgb rgb_scale(rgb a, double s) {
  return rgb_make(a.r * s, a.g * s, a.b * s);
}
/* a + b*s */
static inline rgb rgb_madd(rgb a, rgb b, double s) {
  return rgb_make(a.r + b.r * s, a.g + b.g * s, a.b + b.b * s);
}
static inline double rgb_max(rgb a) {
  return fmax(a.r, fmax(a.g, a.b));
}
/* the largest magnitude of the three (a negative filter or transmit lets
 * "negative" light through, which still has to be traced) */
static inline double rgb_max_abs(rgb a) {
  return fmax(fabs(a.r), fmax(fabs(a.g), fabs(a.b)));
}
static inline double rgb_min(rgb a) {
  return a.r < a.g ? (a.r < a.b ? a.r : a.b) : (a.g < a.b ? a.g : a.b);
}
static inline rgb rgbft_rgb(rgbft c) {
  return rgb_make(c.r, c.g, c.b);
}

#endif
