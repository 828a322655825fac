/* Unit tests: gamma encoding and quantisation as POV-Ray does them, PNG
 * round trips, image comparison and the speckle count. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "image/compare.h"
#include "image/image.h"
#include "image/png.h"

/* POVRAY-PARITY.md's gamma table: rgb 0.5 with ambient 1 is written as
 * 128 without gamma handling, 188 with assumed_gamma 1, 128 with 2.2. */
static void gamma_table(void **state) {
  (void)state;
  encoding off = {false, 1}, linear = {true, 1}, g22 = {true, 2.2};
  assert_int_equal(quantise(encode_channel(&off, 0.5)), 128);
  assert_int_equal(quantise(encode_channel(&linear, 0.5)), 188);
  assert_int_equal(quantise(encode_channel(&g22, 0.5)), 128);
  /* the sRGB curve's linear toe */
  assert_true(fabs(encode_channel(&linear, 0.002) - 0.002 * 12.92) < 1e-15);
}

static void quantise_clips_only_at_the_end(void **state) {
  (void)state;
  assert_int_equal(quantise(-0.5), 0);
  assert_int_equal(quantise(0), 0);
  assert_int_equal(quantise(0.6 / 255), 1); /* floor(0.6 + 0.5) */
  assert_int_equal(quantise(0.4 / 255), 0);
  assert_int_equal(quantise(0.999), 255);
  assert_int_equal(quantise(7.5), 255);
  assert_int_equal(quantise(NAN), 0);
}

static void png_round_trip(void **state) {
  (void)state;
  image8 a, b;
  assert_true(image8_init(&a, 7, 5));
  for (int i = 0; i < 7 * 5 * 3; i++) a.px[i] = (uint8_t)(i * 37);
  char path[] = "/tmp/scry-unit-XXXXXX";
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  close(fd);
  char err[256];
  assert_true(png_write_rgb8(path, &a, err, sizeof err));
  assert_true(png_read_rgb8(path, &b, err, sizeof err));
  assert_int_equal(b.width, 7);
  assert_int_equal(b.height, 5);
  assert_memory_equal(a.px, b.px, 7 * 5 * 3);
  unlink(path);
  image8_free(&a);
  image8_free(&b);
}

/* A write into a folder that does not exist fails with a reason and
 * leaves nothing behind. */
static void png_write_failure(void **state) {
  (void)state;
  image8 a;
  assert_true(image8_init(&a, 2, 2));
  char err[256];
  assert_false(png_write_rgb8("/nonexistent-dir/x.png", &a, err, sizeof err));
  assert_non_null(strstr(err, "cannot write '/nonexistent-dir/x.png'"));
  assert_false(png_check_writable("/nonexistent-dir/x.png", err, sizeof err));
  image8_free(&a);
}

static void compare_images(void **state) {
  (void)state;
  image8 a, b, d;
  assert_true(image8_init(&a, 10, 10));
  assert_true(image8_init(&b, 10, 10));
  memset(a.px, 100, 300);
  memset(b.px, 100, 300);
  b.px[0] = 104;  /* within 4 */
  b.px[31] = 110; /* pixel 10 off by 10 */
  compare_result r;
  assert_true(image_compare(&a, &b, 4, &r, &d));
  assert_int_equal(r.pixels, 100);
  assert_int_equal(r.within, 99);
  assert_int_equal(r.max_diff, 10);
  assert_true(fabs(r.mean_diff - 14.0 / 300) < 1e-12);
  assert_int_equal(d.px[30], 133); /* the bad pixel is red in the diff */
  image8 c;
  assert_true(image8_init(&c, 9, 10));
  assert_false(image_compare(&a, &c, 4, &r, NULL));
  image8_free(&a);
  image8_free(&b);
  image8_free(&c);
  image8_free(&d);
}

static void speckles(void **state) {
  (void)state;
  image8 a;
  assert_true(image8_init(&a, 8, 8));
  memset(a.px, 50, 8 * 8 * 3);
  assert_int_equal(image_count_speckles(&a, 64), 0);
  a.px[(3 * 8 + 3) * 3] = 200; /* one isolated bright pixel */
  assert_int_equal(image_count_speckles(&a, 64), 1);
  a.px[(3 * 8 + 4) * 3] = 200; /* a pair is not isolated */
  assert_int_equal(image_count_speckles(&a, 64), 0);
  image8_free(&a);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(gamma_table),
      cmocka_unit_test(quantise_clips_only_at_the_end),
      cmocka_unit_test(png_round_trip),
      cmocka_unit_test(png_write_failure),
      cmocka_unit_test(compare_images),
      cmocka_unit_test(speckles),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
