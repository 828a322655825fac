/* Comparison of two 8-bit images, for checking scry against POV-Ray. */
#ifndef SCRY_IMAGE_COMPARE_H
#define SCRY_IMAGE_COMPARE_H

#include <stdbool.h>

#include "image/image.h"

typedef struct compare_result {
  long pixels;
  long within;      /* pixels whose every channel is within the tolerance */
  double share;     /* within / pixels */
  int max_diff;     /* largest channel difference */
  double mean_diff; /* mean channel difference */
  double psnr;      /* dB; INFINITY for identical images */
} compare_result;

/* Compares two images of the same size; false if the sizes differ.  If
 * diff is not NULL it receives a difference image: the reference dimmed,
 * with pixels beyond the tolerance in red, brighter for larger
 * differences. */
bool image_compare(const image8 *test, const image8 *ref, int tolerance,
                   compare_result *r, image8 *diff);

/* Pixels unlike all 8 neighbours by more than `threshold` in some channel,
 * not on the image border: the isolated speckles that mark numerical
 * trouble (acne, missed roots). */
long image_count_speckles(const image8 *img, int threshold);

#endif
