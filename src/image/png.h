/* PNG files through libpng. */
#ifndef SCRY_IMAGE_PNG_H
#define SCRY_IMAGE_PNG_H

#include <stdbool.h>
#include <stddef.h>

#include "image/image.h"

/* Writes img as an 8-bit RGB PNG with gAMA and sRGB chunks, as POV-Ray
 * does.  The file is written under a temporary name in the same folder
 * and renamed into place when complete, so that no partial file is ever
 * left at path.  On failure returns false with a reason in err. */
bool png_write_rgb8(const char *path, const image8 *img, char *err,
                    size_t errsize);

/* Can a file be created at path?  Checked before rendering, so that an
 * unwritable output fails at once rather than after the render. */
bool png_check_writable(const char *path, char *err, size_t errsize);

/* Reads any PNG as 8-bit RGB (alpha dropped, grey expanded, 16-bit
 * reduced). */
bool png_read_rgb8(const char *path, image8 *img, char *err, size_t errsize);

#endif
