/* Unit tests: the TrueType reader on real fonts (POV-Ray's timrom.ttf,
 * crystal.ttf and povlogo.ttf, and DejaVu Sans for a composite glyph and
 * a format 12 character map), broken fonts, and the text shape (inside
 * tests, hits and normals of caps and walls).  The expected values were
 * read from the fonts' tables by hand (a separate script, not this
 * reader); a test whose font is not installed is skipped. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "shapes/shape.h"
#include "shapes/ttf.h"

#define POV_FONTS "/usr/share/povray-3.7/include/"
#define DEJAVU    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"

static arena mem;

static void near(double got, double want, double eps) {
  if (fabs(got - want) > eps)
    fail_msg("%.17g is not %.17g (+-%g)", got, want, eps);
}

static ttf_font *open_font(const char *path) {
  char err[256];
  ttf_font *f = ttf_load(path, err, sizeof err);
  if (!f) {
    print_message("%s: %s (skipped)\n", path, err);
    skip();
  }
  return f;
}

static void timrom_tables(void **state) {
  (void)state;
  ttf_font *f = open_font(POV_FONTS "timrom.ttf");
  assert_int_equal(ttf_glyph_count(f), 144);
  assert_int_equal(ttf_units_per_em(f), 1000);
  assert_int_equal(ttf_glyph_index(f, 'A'), 34);
  assert_int_equal(ttf_glyph_index(f, 'V'), 55);
  assert_int_equal(ttf_glyph_index(f, '.'), 15);
  assert_int_equal(ttf_glyph_index(f, ' '), 1);
  assert_int_equal(ttf_glyph_index(f, 0x4E00), 0); /* not in the font */
  int lsb;
  assert_int_equal(ttf_advance(f, 34, &lsb), 750);
  assert_int_equal(lsb, 6);
  assert_int_equal(ttf_advance(f, 15, &lsb), 270);
  assert_int_equal(lsb, 65);
  assert_int_equal(ttf_kerning(f, 34, 55), -187);
  assert_int_equal(ttf_kerning(f, 55, 34), -150);
  assert_int_equal(ttf_kerning(f, 34, 34), 0);
  /* V e is a pair a binary search misses: the table is not sorted */
  assert_int_equal(ttf_kerning(f, 55, ttf_glyph_index(f, 'e')), -69);
  ttf_free(f);
}

/* The full stop: one contour of 12 points, on the curve at 0, 3, 6 and
 * 9, so 8 quadratic segments (two control points in a row imply the
 * on-curve point between them). */
static void timrom_full_stop(void **state) {
  (void)state;
  ttf_font *f = open_font(POV_FONTS "timrom.ttf");
  ttf_outline o;
  char err[128];
  assert_true(ttf_glyph_outline(f, 15, &o, err, sizeof err));
  assert_int_equal(o.n_points, 12);
  assert_int_equal(o.n_contours, 1);
  assert_int_equal(o.end[0], 11);
  near(o.x[0], 121, 0), near(o.y[0], 92, 0);
  near(o.x[5], 144, 0), near(o.y[5], -16, 0);
  for (uint32_t i = 0; i < 12; i++) assert_int_equal(o.on[i], i % 3 == 0);
  uint32_t n;
  ttf_segment *s = ttf_outline_segments(&o, &n);
  assert_int_equal(n, 8);
  /* the first: from (121, 92) by (144, 92) to midway to (177, 60) */
  near(s[0].x0, 121, 0), near(s[0].x1, 144, 0);
  near(s[0].x2, 160.5, 0), near(s[0].y2, 76, 0);
  /* closed: the last ends where the first starts */
  near(s[7].x2, s[0].x0, 0), near(s[7].y2, s[0].y0, 0);
  free(s);
  ttf_outline_free(&o);
  /* the space has no outline */
  assert_true(ttf_glyph_outline(f, 1, &o, err, sizeof err));
  assert_int_equal(o.n_points, 0);
  ttf_free(f);
}

static void other_fonts(void **state) {
  (void)state;
  ttf_font *f = open_font(POV_FONTS "crystal.ttf");
  assert_int_equal(ttf_units_per_em(f), 2048);
  assert_int_equal(ttf_glyph_count(f), 98);
  ttf_free(f);
  /* a symbol font: its map is at U+F000 + code */
  f = open_font(POV_FONTS "povlogo.ttf");
  assert_int_equal(ttf_glyph_index(f, 'P'), 4);
  assert_int_equal(ttf_glyph_index(f, 'p'), 0);
  ttf_free(f);
}

/* é in DejaVu Sans: e (glyph 72, 28 points) and the acute accent (glyph
 * 118, 4 points) moved by (139, 0); its map is format 12. */
static void composite_glyph(void **state) {
  (void)state;
  ttf_font *f = open_font(DEJAVU);
  assert_int_equal(ttf_glyph_index(f, 0xE9), 171);
  assert_int_equal(ttf_glyph_index(f, 'A'), 36);
  assert_int_equal(ttf_glyph_index(f, 0x10300), 5373);
  assert_int_equal(ttf_glyph_index(f, 0x10301), 5374);
  ttf_outline e, acute, both;
  char err[128];
  assert_true(ttf_glyph_outline(f, 72, &e, err, sizeof err));
  assert_true(ttf_glyph_outline(f, 118, &acute, err, sizeof err));
  assert_true(ttf_glyph_outline(f, 171, &both, err, sizeof err));
  assert_int_equal(e.n_points, 28);
  assert_int_equal(acute.n_points, 4);
  assert_int_equal(both.n_points, 32);
  assert_int_equal(both.n_contours, e.n_contours + acute.n_contours);
  for (uint32_t i = 0; i < 4; i++) {
    near(both.x[28 + i], acute.x[i] + 139, 0);
    near(both.y[28 + i], acute.y[i], 0);
  }
  near(both.x[3], e.x[3], 0);
  ttf_outline_free(&e), ttf_outline_free(&acute), ttf_outline_free(&both);
  ttf_free(f);
}

/* Broken fonts: every one is refused or read without a read outside its
 * bytes (the sanitizer build checks that); truncations of a real font at
 * every length up to its glyphs, and table offsets pointing away. */
static void broken_fonts(void **state) {
  (void)state;
  FILE *fp = fopen(POV_FONTS "timrom.ttf", "rb");
  if (!fp) skip();
  static uint8_t buf[1 << 16];
  size_t len = fread(buf, 1, sizeof buf, fp);
  fclose(fp);
  char err[256];
  assert_null(ttf_parse(buf, 0, err, sizeof err));
  assert_null(ttf_parse((const uint8_t *)"OTTO\0\0\0\0", 8, err, sizeof err));
  assert_string_equal(err, "OpenType fonts with CFF outlines are not "
                           "supported");
  int refused = 0;
  for (size_t cut = 0; cut < len; cut += 97) {
    ttf_font *f = ttf_parse(buf, cut, err, sizeof err);
    if (!f) {
      refused++;
      continue;
    }
    for (uint32_t g = 0; g < ttf_glyph_count(f); g++) {
      ttf_outline o;
      if (ttf_glyph_outline(f, g, &o, err, sizeof err)) ttf_outline_free(&o);
    }
    ttf_free(f);
  }
  assert_true(refused > 0);
  /* each table's offset moved past the end, then to 0 */
  uint32_t n = (uint32_t)buf[4] << 8 | buf[5];
  for (uint32_t i = 0; i < n; i++) {
    for (int how = 0; how < 2; how++) {
      uint8_t copy[sizeof buf];
      memcpy(copy, buf, len);
      uint8_t *off = copy + 12 + 16 * i + 8;
      uint32_t v = how ? 0 : (uint32_t)len - 2;
      off[0] = (uint8_t)(v >> 24), off[1] = (uint8_t)(v >> 16);
      off[2] = (uint8_t)(v >> 8), off[3] = (uint8_t)v;
      ttf_font *f = ttf_parse(copy, len, err, sizeof err);
      if (!f) continue;
      for (uint32_t g = 0; g < ttf_glyph_count(f); g++) {
        ttf_outline o;
        if (ttf_glyph_outline(f, g, &o, err, sizeof err)) ttf_outline_free(&o);
        ttf_glyph_index(f, g + 30);
        ttf_kerning(f, g, 55);
        ttf_advance(f, g, NULL);
      }
      ttf_free(f);
    }
  }
}

static bool shoot(const object *o, vec3 from, vec3 dir, hit *h) {
  ray r = {from, v3_norm(dir)};
  return object_intersect(o, &r, 1e-4, 1e7, h);
}

/* "l" of timrom.ttf: drawn from x = -lsb (20 units), so its stem
 * (x 98..181 at y = 0.3) is at 0.078..0.161; thickness 0.5. */
static void text_l(void **state) {
  (void)state;
  ttf_font *f = open_font(POV_FONTS "timrom.ttf");
  char err[128];
  uint32_t codes[] = {'l'};
  object *o = text_new(&mem, f, codes, 1, 0.5, v3(0, 0, 0), err, sizeof err);
  assert_non_null(o);
  assert_true(object_inside(o, v3(0.12, 0.3, 0.25)));
  assert_false(object_inside(o, v3(0.12, 0.3, 0.55)));
  assert_false(object_inside(o, v3(0.12, 0.3, -0.05)));
  assert_false(object_inside(o, v3(0.05, 0.3, 0.25)));
  assert_false(object_inside(o, v3(0.2, 0.3, 0.25)));
  hit h;
  /* the front cap */
  assert_true(shoot(o, v3(0.12, 0.3, -1), v3(0, 0, 1), &h));
  near(h.t, 1, 1e-12);
  vec3 n = v3_norm(object_normal(o, v3(0.12, 0.3, 0), &h));
  near(n.z, -1, 1e-12);
  /* the stem's left wall, a straight line at x = 0.078 */
  assert_true(shoot(o, v3(-1, 0.3, 0.25), v3(1, 0, 0), &h));
  near(h.t, 1.078, 1e-12);
  n = v3_norm(object_normal(o, v3(0.078, 0.3, 0.25), &h));
  near(n.x, -1, 1e-12), near(n.y, 0, 1e-12);
  /* from inside: the right wall, facing +x */
  assert_true(shoot(o, v3(0.12, 0.3, 0.25), v3(1, 0, 0), &h));
  near(h.t, 0.161 - 0.12, 1e-12);
  n = v3_norm(object_normal(o, v3(0.161, 0.3, 0.25), &h));
  near(n.x, 1, 1e-12);
  /* every hit of a ray through the stem: in, out */
  ray r = {v3(-1, 0.3, 0.25), v3(1, 0, 0)};
  hit all[8];
  assert_int_equal(object_all_hits(o, &r, 1e-4, 1e7, all, 8), 2);
  bbox b;
  assert_true(object_bounds(o, &b));
  near(b.lo.z, 0, 0), near(b.hi.z, 0.5, 0);
  ttf_free(f);
}

/* The full stop's curved wall: a ray along -y through its middle meets
 * the top of the dot, a quadratic piece whose normal there is +y. */
static void text_curved_wall(void **state) {
  (void)state;
  ttf_font *f = open_font(POV_FONTS "timrom.ttf");
  char err[128];
  uint32_t codes[] = {'.'};
  object *o = text_new(&mem, f, codes, 1, 1, v3(0, 0, 0), err, sizeof err);
  assert_non_null(o);
  /* drawn from x = -65 units: the dot's top (121, 92) is at x 0.056 */
  hit h;
  assert_true(shoot(o, v3(0.056, 1, 0.5), v3(0, -1, 0), &h));
  near(h.t, 1 - 0.092, 1e-12);
  vec3 n = v3_norm(object_normal(o, v3(0.056, 0.092, 0.5), &h));
  near(n.y, 1, 1e-9);
  /* off the middle the wall slopes: the hit is below the top, and the
     normal leans outward in x */
  assert_true(shoot(o, v3(0.1, 1, 0.5), v3(0, -1, 0), &h));
  assert_true(h.t > 1 - 0.092);
  n = v3_norm(object_normal(o, v3(0.1, 1 - h.t, 0.5), &h));
  assert_true(n.x > 0.1 && n.y > 0.1);
  ttf_free(f);
}

/* Layout: "AV" puts V at 750 - 187 (kerning) - 6 (A's side bearing)
 * units; an offset in x adds to it, one in y lifts V. */
static void text_layout(void **state) {
  (void)state;
  ttf_font *f = open_font(POV_FONTS "timrom.ttf");
  char err[128];
  uint32_t v[] = {'V'}, av[] = {'A', 'V'};
  object *one = text_new(&mem, f, v, 1, 1, v3(0, 0, 0), err, sizeof err);
  object *two = text_new(&mem, f, av, 2, 1, v3(0.1, 0.2, 0), err, sizeof err);
  hit h1, h2;
  assert_true(shoot(one, v3(-1, 0.3, 0.5), v3(1, 0, 0), &h1));
  assert_true(shoot(two, v3(0.6, 0.5, 0.5), v3(1, 0, 0), &h2));
  near(h2.t + 0.6, h1.t - 1 + 0.557 + 0.1, 1e-12);
  ttf_free(f);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(timrom_tables),    cmocka_unit_test(timrom_full_stop),
      cmocka_unit_test(other_fonts),      cmocka_unit_test(composite_glyph),
      cmocka_unit_test(broken_fonts),     cmocka_unit_test(text_l),
      cmocka_unit_test(text_curved_wall), cmocka_unit_test(text_layout),
  };
  int r = cmocka_run_group_tests(tests, NULL, NULL);
  arena_free(&mem);
  return r;
}
