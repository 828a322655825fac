/* scry-compare: compares a render with a reference image, as the scene
 * tests do.
 *
 *   scry-compare [--tolerance N] [--min-share F] [--diff FILE] TEST REF
 *
 * Prints the share of pixels whose every channel is within N/255 of the
 * reference (default 4), the largest and mean channel difference and the
 * PSNR.  Exits 0 when the share is at least F (default 0.995), 1 when it
 * is not (writing the difference image if --diff was given), 2 on bad
 * arguments or unreadable files. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/compare.h"
#include "image/png.h"

/* POV-Ray parity thresholds of the Foundation issue. */
#define DEFAULT_TOLERANCE 4
#define DEFAULT_MIN_SHARE 0.995

static int usage(void) {
  fprintf(stderr, "usage: scry-compare [--tolerance N] [--min-share F] "
                  "[--diff FILE] TEST.png REF.png\n");
  return 2;
}

int main(int argc, char **argv) {
  int tolerance = DEFAULT_TOLERANCE;
  double min_share = DEFAULT_MIN_SHARE;
  const char *diff_path = NULL, *files[2] = {NULL, NULL};
  int n_files = 0;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--tolerance") && i + 1 < argc)
      tolerance = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--min-share") && i + 1 < argc)
      min_share = atof(argv[++i]);
    else if (!strcmp(argv[i], "--diff") && i + 1 < argc)
      diff_path = argv[++i];
    else if (argv[i][0] == '-' && argv[i][1])
      return usage();
    else if (n_files < 2)
      files[n_files++] = argv[i];
    else
      return usage();
  }
  if (n_files != 2) return usage();
  image8 test, ref, diff;
  char err[1024];
  if (!png_read_rgb8(files[0], &test, err, sizeof err) ||
      !png_read_rgb8(files[1], &ref, err, sizeof err)) {
    fprintf(stderr, "scry-compare: %s\n", err);
    return 2;
  }
  compare_result r;
  diff.px = NULL;
  if (!image_compare(&test, &ref, tolerance, &r, diff_path ? &diff : NULL)) {
    fprintf(stderr, "scry-compare: sizes differ: %dx%d and %dx%d\n", test.width,
            test.height, ref.width, ref.height);
    return 2;
  }
  printf("within %d/255: %.4f%% of %ld pixels  max %d  mean %.4f  PSNR ",
         tolerance, 100 * r.share, r.pixels, r.max_diff, r.mean_diff);
  if (isinf(r.psnr))
    printf("inf\n");
  else
    printf("%.2f dB\n", r.psnr);
  bool pass = r.share >= min_share;
  if (!pass && diff_path && diff.px) {
    if (png_write_rgb8(diff_path, &diff, err, sizeof err))
      printf("difference image: %s\n", diff_path);
    else
      fprintf(stderr, "scry-compare: %s\n", err);
  }
  image8_free(&test);
  image8_free(&ref);
  if (diff.px) image8_free(&diff);
  return pass ? 0 : 1;
}
