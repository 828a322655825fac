#include "image/png.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* "<dir>/.<name>.XXXXXX" next to path, for mkstemp. */
static char *temp_template(const char *path) {
  const char *slash = strrchr(path, '/');
  size_t dir = slash ? (size_t)(slash - path + 1) : 0;
  size_t n = strlen(path) + 16;
  char *t = malloc(n);
  if (!t) return NULL;
  snprintf(t, n, "%.*s.%s.XXXXXX", (int)dir, path, path + dir);
  return t;
}

bool png_check_writable(const char *path, char *err, size_t errsize) {
  char *tmp = temp_template(path);
  if (!tmp) {
    snprintf(err, errsize, "out of memory");
    return false;
  }
  int fd = mkstemp(tmp);
  if (fd < 0) {
    snprintf(err, errsize, "cannot write '%s': %s", path, strerror(errno));
    free(tmp);
    return false;
  }
  close(fd);
  unlink(tmp);
  free(tmp);
  return true;
}

static bool write_stream(FILE *fp, const image8 *img) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : NULL);
    return false;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, (png_uint_32)img->width, (png_uint_32)img->height, 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  /* the same chunks as POV-Ray: gAMA 1/2.2 and sRGB (perceptual) */
  png_set_gAMA_fixed(png, info, 45455); /* 1/2.2, as POV-Ray writes */
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  for (int y = 0; y < img->height; y++)
    png_write_row(png, img->px + (size_t)y * (size_t)img->width * 3);
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool png_write_rgb8(const char *path, const image8 *img, char *err,
                    size_t errsize) {
  char *tmp = temp_template(path);
  if (!tmp) {
    snprintf(err, errsize, "out of memory");
    return false;
  }
  int fd = mkstemp(tmp);
  if (fd < 0) {
    snprintf(err, errsize, "cannot write '%s': %s", path, strerror(errno));
    free(tmp);
    return false;
  }
  FILE *fp = fdopen(fd, "wb");
  bool ok = fp && write_stream(fp, img);
  if (fp) {
    if (fclose(fp) != 0) ok = false;
  } else {
    close(fd);
  }
  if (ok) {
    /* mkstemp makes the file private; give it the usual permissions */
    mode_t mask = umask(0);
    umask(mask);
    chmod(tmp, 0666 & ~mask);
    if (rename(tmp, path) != 0) {
      snprintf(err, errsize, "cannot write '%s': %s", path, strerror(errno));
      ok = false;
    }
  } else {
    snprintf(err, errsize, "cannot write '%s': %s", path,
             errno ? strerror(errno) : "PNG encoding failed");
  }
  if (!ok) unlink(tmp);
  free(tmp);
  return ok;
}

/* The classic interface, so that no gamma conversion happens: the file's
 * bytes are compared as they are. */
bool png_read_rgb8(const char *path, image8 *img, char *err, size_t errsize) {
  FILE *fp = fopen(path, "rb");
  if (!fp) {
    snprintf(err, errsize, "cannot read '%s': %s", path, strerror(errno));
    return false;
  }
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  png_bytep *volatile rows = NULL;
  img->px = NULL;
  if (!info || setjmp(png_jmpbuf(png))) {
    snprintf(err, errsize, "cannot read '%s': not a valid PNG file", path);
    png_destroy_read_struct(&png, info ? &info : NULL, NULL);
    free(rows);
    image8_free(img);
    fclose(fp);
    return false;
  }
  png_init_io(png, fp);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  int w = (int)png_get_image_width(png, info),
      h = (int)png_get_image_height(png, info);
  if (!image8_init(img, w, h)) png_error(png, "out of memory");
  rows = malloc((size_t)h * sizeof *rows);
  if (!rows) png_error(png, "out of memory");
  for (int y = 0; y < h; y++) rows[y] = img->px + (size_t)y * (size_t)w * 3;
  png_read_image(png, rows);
  png_read_end(png, NULL);
  png_destroy_read_struct(&png, &info, NULL);
  free(rows);
  fclose(fp);
  return true;
}
