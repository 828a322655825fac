/* Frame buffers and their encoding to 8-bit pixels. */
#ifndef SCRY_IMAGE_IMAGE_H
#define SCRY_IMAGE_IMAGE_H

#include <stdbool.h>
#include <stdint.h>

#include "scene/colour.h"

/* Working colours of a render, row 0 at the top. */
typedef struct framebuf {
  int width, height;
  rgb *px;
} framebuf;

/* 8-bit RGB pixels, row 0 at the top. */
typedef struct image8 {
  int width, height;
  uint8_t *px; /* width * height * 3 */
} image8;

bool framebuf_init(framebuf *fb, int width, int height);
void framebuf_free(framebuf *fb);

/* How working colours become file values (POVRAY-PARITY.md, gamma):
 * with gamma handling off they are written as they are; with it on they
 * are decoded from the working gamma to linear and encoded with the sRGB
 * curve. */
typedef struct encoding {
  bool gamma_on;
  double working_gamma;
} encoding;

double encode_channel(const encoding *e, double v);
uint8_t quantise(double v);
void framebuf_encode(const framebuf *fb, const encoding *e, image8 *out);

bool image8_init(image8 *img, int width, int height);
void image8_free(image8 *img);

#endif
