/* TrueType reader (ttf.h), from the TrueType specification: the table
 * directory, head, maxp, hhea, hmtx, loca, glyf, cmap and kern. */
#include "shapes/ttf.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/arena.h"

/* Composite glyphs may nest; a font whose components refer back to
 * themselves would recurse for ever without a limit.  The specification
 * has maxp.maxComponentDepth; real fonts stay within a few levels. */
#define TTF_MAX_COMPONENT_DEPTH 8
/* The most points one glyph may have after composites are placed (the
 * point count of a simple glyph is a 16-bit number). */
#define TTF_MAX_POINTS 65536
/* The most components one outline may visit: composites of composites
 * of empty glyphs add no points but could take exponential time. */
#define TTF_MAX_COMPONENTS 4096

typedef enum cmap_kind { CMAP_NONE, CMAP_0, CMAP_4, CMAP_6, CMAP_12 } cmap_kind;

struct ttf_font {
  uint8_t *data;
  size_t len;
  uint32_t n_glyphs, units_per_em, n_hmetrics;
  bool long_loca;
  size_t loca, loca_len, glyf, glyf_len, hmtx, hmtx_len;
  size_t cmap;     /* the chosen subtable, from the file's start */
  size_t cmap_len; /* its bytes, to the end of the cmap table */
  cmap_kind cmap_kind;
  bool symbol; /* a (3, 0) map: codes also tried at U+F000 + code */
  size_t kern; /* the format 0 pairs, 0 for none */
  uint32_t n_pairs;
};

/* ---- Checked reads ------------------------------------------------------ */

/* Reads in [base, base + len) of the file; a read past its end sets bad
 * and gives 0, so a parse reads on and reports once. */
typedef struct rd {
  const uint8_t *p;
  size_t len;
  bool bad;
} rd;

static uint32_t get(rd *r, size_t off, int bytes) {
  if (off > r->len || (size_t)bytes > r->len - off) {
    r->bad = true;
    return 0;
  }
  uint32_t v = 0;
  for (int i = 0; i < bytes; i++) v = v << 8 | r->p[off + i];
  return v;
}

static uint32_t u8(rd *r, size_t off) {
  return get(r, off, 1);
}
static uint32_t u16(rd *r, size_t off) {
  return get(r, off, 2);
}
static uint32_t u32(rd *r, size_t off) {
  return get(r, off, 4);
}
static int32_t s16(rd *r, size_t off) {
  return (int16_t)get(r, off, 2);
}

static rd whole(const ttf_font *f) {
  return (rd){f->data, f->len, false};
}

static void fail(char *err, size_t n, const char *fmt, ...) {
  if (!err || !n) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err, n, fmt, ap);
  va_end(ap);
}

/* ---- The table directory ------------------------------------------------ */

/* The offset and length of table tag in the font whose directory starts
 * at dir; false when it is missing or does not fit in the file. */
static bool find_table(rd *r, size_t dir, const char *tag, size_t *off,
                       size_t *len) {
  uint32_t n = u16(r, dir + 4);
  uint32_t want = (uint32_t)tag[0] << 24 | (uint32_t)tag[1] << 16 |
                  (uint32_t)tag[2] << 8 | (uint32_t)tag[3];
  for (uint32_t i = 0; i < n && !r->bad; i++) {
    size_t rec = dir + 12 + 16 * (size_t)i;
    if (u32(r, rec) != want) continue;
    *off = u32(r, rec + 8);
    *len = u32(r, rec + 12);
    return !r->bad && *off <= r->len && *len <= r->len - *off;
  }
  return false;
}

/* ---- cmap --------------------------------------------------------------- */

/* Picks the subtable to map characters with: Unicode maps first (full
 * repertoire, format 12, before the 16-bit ones), then a symbol map, then
 * the Macintosh Roman byte map. */
static void choose_cmap(ttf_font *f, rd *r, size_t cmap, size_t len) {
  static const struct {
    int platform, encoding; /* -1: any */
    cmap_kind kind;
  } order[] = {{3, 10, CMAP_12}, {0, -1, CMAP_12}, {3, 1, CMAP_4},
               {0, -1, CMAP_4},  {3, 0, CMAP_4},   {1, 0, CMAP_0},
               {1, 0, CMAP_6},   {3, 1, CMAP_12}};
  static const cmap_kind by_format[13] = {
      [0] = CMAP_0, [4] = CMAP_4, [6] = CMAP_6, [12] = CMAP_12};
  uint32_t n = u16(r, cmap + 2);
  for (size_t k = 0; k < sizeof order / sizeof order[0]; k++) {
    for (uint32_t i = 0; i < n && !r->bad; i++) {
      size_t rec = cmap + 4 + 8 * (size_t)i;
      int platform = (int)u16(r, rec), encoding = (int)u16(r, rec + 2);
      uint32_t off = u32(r, rec + 4);
      if (platform != order[k].platform ||
          (order[k].encoding >= 0 && encoding != order[k].encoding))
        continue;
      if (off >= len) continue;
      uint32_t format = u16(r, cmap + off);
      if (r->bad || format > 12 || by_format[format] != order[k].kind ||
          (format != 0 && by_format[format] == CMAP_0))
        continue;
      f->cmap = cmap + off;
      f->cmap_len = len - off;
      f->cmap_kind = order[k].kind;
      f->symbol = platform == 3 && encoding == 0;
      return;
    }
  }
}

/* Format 4: segments of 16-bit codes, each mapped by a delta or through
 * the glyph index array. */
static uint32_t cmap4(rd *r, uint32_t c) {
  if (c > 0xFFFF) return 0;
  uint32_t seg2 = u16(r, 6);
  size_t ends = 14, starts = 16 + seg2, deltas = 16 + 2 * (size_t)seg2,
         ranges = 16 + 3 * (size_t)seg2;
  /* binary search for the first segment whose end is >= c */
  uint32_t lo = 0, hi = seg2 / 2;
  while (lo < hi && !r->bad) {
    uint32_t mid = (lo + hi) / 2;
    if (u16(r, ends + 2 * (size_t)mid) < c)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo >= seg2 / 2) return 0;
  uint32_t start = u16(r, starts + 2 * (size_t)lo);
  uint32_t delta = u16(r, deltas + 2 * (size_t)lo);
  uint32_t range = u16(r, ranges + 2 * (size_t)lo);
  if (c < start) return 0;
  if (range == 0) return (c + delta) & 0xFFFF;
  /* idRangeOffset counts bytes from its own place in the array */
  size_t at = ranges + 2 * (size_t)lo + range + 2 * (size_t)(c - start);
  uint32_t g = u16(r, at);
  return g ? (g + delta) & 0xFFFF : 0;
}

/* Format 12: groups of 32-bit codes mapped to consecutive glyphs. */
static uint32_t cmap12(rd *r, uint32_t c) {
  uint32_t n = u32(r, 12);
  uint32_t lo = 0, hi = n;
  while (lo < hi && !r->bad) {
    uint32_t mid = lo + (hi - lo) / 2;
    size_t g = 16 + 12 * (size_t)mid;
    uint32_t first = u32(r, g), last = u32(r, g + 4);
    if (c < first)
      hi = mid;
    else if (c > last)
      lo = mid + 1;
    else
      return u32(r, g + 8) + (c - first);
  }
  return 0;
}

static uint32_t map_code(const ttf_font *f, uint32_t c) {
  rd r = {f->data + f->cmap, f->cmap_len, false};
  uint32_t g = 0;
  switch (f->cmap_kind) {
  case CMAP_NONE: return 0;
  case CMAP_0: g = c < 256 ? u8(&r, 6 + c) : 0; break;
  case CMAP_4: g = cmap4(&r, c); break;
  case CMAP_6: {
    uint32_t first = u16(&r, 6), count = u16(&r, 8);
    g = c >= first && c - first < count ? u16(&r, 10 + 2 * (c - first)) : 0;
    break;
  }
  case CMAP_12: g = cmap12(&r, c); break;
  }
  return r.bad || g >= f->n_glyphs ? 0 : g;
}

uint32_t ttf_glyph_index(const ttf_font *f, uint32_t code) {
  uint32_t g = map_code(f, code);
  /* symbol fonts put their characters at U+F020..U+F0FF */
  if (!g && f->symbol && code < 0x100) g = map_code(f, 0xF000 + code);
  return g;
}

/* ---- kern --------------------------------------------------------------- */

/* The first horizontal format 0 subtable of a version 0 kern table. */
static void find_kerning(ttf_font *f, rd *r, size_t kern, size_t len) {
  if (u16(r, kern) != 0) return; /* Apple's version 1 tables: not read */
  uint32_t n = u16(r, kern + 2);
  size_t at = kern + 4;
  for (uint32_t i = 0; i < n && !r->bad && at < kern + len; i++) {
    uint32_t length = u16(r, at + 2), coverage = u16(r, at + 4);
    bool horizontal = coverage & 1, minimum = coverage & 2,
         cross = coverage & 4;
    if ((coverage >> 8) == 0 && horizontal && !minimum && !cross) {
      uint32_t pairs = u16(r, at + 6);
      if (r->bad || at + 14 + 6 * (size_t)pairs > kern + len) return;
      f->kern = at + 14;
      f->n_pairs = pairs;
      return;
    }
    if (length < 6) return;
    at += length;
  }
}

int ttf_kerning(const ttf_font *f, uint32_t left, uint32_t right) {
  if (!f->kern) return 0;
  rd r = whole(f);
  uint32_t key = left << 16 | right;
  /* the specification wants the pairs sorted for a binary search, but
     fonts exist whose pairs are not (timrom.ttf): a linear search */
  for (uint32_t i = 0; i < f->n_pairs; i++) {
    size_t at = f->kern + 6 * (size_t)i;
    if (u32(&r, at) == key) return s16(&r, at + 4);
  }
  return 0;
}

/* ---- Metrics ------------------------------------------------------------ */

int ttf_advance(const ttf_font *f, uint32_t g, int *lsb) {
  rd r = {f->data + f->hmtx, f->hmtx_len, false};
  uint32_t last = f->n_hmetrics - 1;
  /* glyphs after the last full metric share its advance and have only a
     side bearing of their own */
  int adv = (int)u16(&r, 4 * (size_t)(g < last ? g : last));
  int side = g <= last ? s16(&r, 4 * (size_t)g + 2)
                       : s16(&r, 4 * (size_t)f->n_hmetrics +
                                     2 * (size_t)(g - f->n_hmetrics));
  if (lsb) *lsb = r.bad ? 0 : side;
  return r.bad ? 0 : adv;
}

uint32_t ttf_glyph_count(const ttf_font *f) {
  return f->n_glyphs;
}
uint32_t ttf_units_per_em(const ttf_font *f) {
  return f->units_per_em;
}

/* ---- Loading ------------------------------------------------------------ */

static bool read_tables(ttf_font *f, char *err, size_t n) {
  rd r = whole(f);
  size_t dir = 0, off, len;
  uint32_t tag = u32(&r, 0);
  if (tag == 0x74746366) /* 'ttcf': the first font of the collection */
    dir = u32(&r, 12);
  tag = u32(&r, dir);
  if (tag == 0x4F54544F) { /* 'OTTO' */
    fail(err, n, "OpenType fonts with CFF outlines are not supported");
    return false;
  }
  if (r.bad || (tag != 0x00010000 && tag != 0x74727565)) { /* 'true' */
    fail(err, n, "not a TrueType font");
    return false;
  }
  static const char *const needed[] = {"head", "maxp", "hhea", "hmtx",
                                       "loca", "glyf", "cmap"};
  for (size_t i = 0; i < sizeof needed / sizeof needed[0]; i++)
    if (!find_table(&r, dir, needed[i], &off, &len)) {
      fail(err, n, "the font has no valid '%s' table", needed[i]);
      return false;
    }
  find_table(&r, dir, "head", &off, &len);
  f->units_per_em = u16(&r, off + 18);
  f->long_loca = s16(&r, off + 50) == 1;
  find_table(&r, dir, "maxp", &off, &len);
  f->n_glyphs = u16(&r, off + 4);
  find_table(&r, dir, "hhea", &off, &len);
  f->n_hmetrics = u16(&r, off + 34);
  find_table(&r, dir, "hmtx", &f->hmtx, &f->hmtx_len);
  find_table(&r, dir, "loca", &f->loca, &f->loca_len);
  find_table(&r, dir, "glyf", &f->glyf, &f->glyf_len);
  if (r.bad || f->units_per_em == 0 || f->n_glyphs == 0 || f->n_hmetrics == 0 ||
      f->n_hmetrics > f->n_glyphs) {
    fail(err, n, "the font's head, maxp or hhea table is broken");
    return false;
  }
  if (f->loca_len < (size_t)(f->n_glyphs + 1) * (f->long_loca ? 4 : 2)) {
    fail(err, n, "the font's loca table is too short");
    return false;
  }
  find_table(&r, dir, "cmap", &off, &len);
  choose_cmap(f, &r, off, len);
  if (f->cmap_kind == CMAP_NONE) {
    fail(err, n, "the font has no character map this reader knows");
    return false;
  }
  if (find_table(&r, dir, "kern", &off, &len)) find_kerning(f, &r, off, len);
  return true;
}

ttf_font *ttf_parse(const uint8_t *data, size_t len, char *err, size_t n) {
  ttf_font *f = xcalloc(1, sizeof *f);
  f->data = xmalloc(len ? len : 1);
  if (len) memcpy(f->data, data, len);
  f->len = len;
  if (!read_tables(f, err, n)) {
    ttf_free(f);
    return NULL;
  }
  return f;
}

ttf_font *ttf_load(const char *path, char *err, size_t n) {
  FILE *fp = fopen(path, "rb");
  if (!fp) {
    fail(err, n, "cannot open the font file '%s'", path);
    return NULL;
  }
  size_t cap = 1 << 16, len = 0;
  uint8_t *buf = xmalloc(cap);
  for (size_t got; (got = fread(buf + len, 1, cap - len, fp)) > 0;) {
    len += got;
    if (len == cap) buf = xrealloc(buf, cap *= 2);
  }
  bool io_error = ferror(fp);
  fclose(fp);
  if (io_error) {
    free(buf);
    fail(err, n, "cannot read the font file '%s'", path);
    return NULL;
  }
  char why[200] = "";
  ttf_font *f = ttf_parse(buf, len, why, sizeof why);
  free(buf);
  if (!f) fail(err, n, "'%s': %s", path, why);
  return f;
}

void ttf_free(ttf_font *f) {
  if (!f) return;
  free(f->data);
  free(f);
}

/* ---- Glyphs ------------------------------------------------------------- */

/* Where glyph g's data lie in glyf: false when loca points outside it. */
static bool glyph_range(const ttf_font *f, uint32_t g, size_t *off,
                        size_t *len) {
  rd r = {f->data + f->loca, f->loca_len, false};
  size_t a = f->long_loca ? u32(&r, 4 * (size_t)g) : 2 * u16(&r, 2 * (size_t)g);
  size_t b = f->long_loca ? u32(&r, 4 * (size_t)g + 4)
                          : 2 * u16(&r, 2 * (size_t)g + 2);
  if (r.bad || b < a || b > f->glyf_len) return false;
  *off = f->glyf + a;
  *len = b - a;
  return true;
}

/* Appends points to an outline being built. */
static void grow(ttf_outline *o, uint32_t points, uint32_t contours) {
  o->x = xrealloc(o->x, (o->n_points + points) * sizeof *o->x);
  o->y = xrealloc(o->y, (o->n_points + points) * sizeof *o->y);
  o->on = xrealloc(o->on, (o->n_points + points) * sizeof *o->on);
  o->end = xrealloc(o->end, (o->n_contours + contours + 1) * sizeof *o->end);
}

/* A simple glyph (numberOfContours = nc > 0) at p: end points, the
 * instructions (skipped), the flags, then the x and the y coordinates as
 * deltas, each short (one byte and a sign flag), repeated, or a word. */
static bool simple_glyph(rd *r, size_t p, uint32_t nc, ttf_outline *o) {
  uint32_t np = 0;
  size_t ends = p + 10;
  for (uint32_t i = 0; i < nc; i++) {
    uint32_t e = u16(r, ends + 2 * i);
    if (r->bad || (i > 0 && e < np) || (i == 0 && e > 0xFFFE)) return false;
    np = e + 1;
  }
  if (np == 0 || o->n_points + np > TTF_MAX_POINTS) return false;
  uint32_t base = o->n_points;
  grow(o, np, nc);
  for (uint32_t i = 0; i < nc; i++)
    o->end[o->n_contours + i] = base + u16(r, ends + 2 * i);
  size_t at = ends + 2 * nc;
  at += 2 + u16(r, at);
  uint8_t *flags = xmalloc(np);
  for (uint32_t i = 0; i < np && !r->bad;) {
    uint8_t fl = (uint8_t)u8(r, at++);
    flags[i++] = fl;
    if (fl & 8)
      for (uint32_t k = u8(r, at++); k > 0 && i < np; k--) flags[i++] = fl;
  }
  for (int axis = 0; axis < 2 && !r->bad; axis++) {
    double *c = axis ? o->y + base : o->x + base;
    uint8_t is_short = axis ? 4 : 2, same = axis ? 32 : 16;
    int32_t v = 0;
    for (uint32_t i = 0; i < np; i++) {
      if (flags[i] & is_short) {
        int32_t d = (int32_t)u8(r, at++);
        v += flags[i] & same ? d : -d;
      } else if (!(flags[i] & same)) {
        v += s16(r, at);
        at += 2;
      }
      c[i] = v;
    }
  }
  for (uint32_t i = 0; i < np; i++) o->on[base + i] = flags[i] & 1;
  free(flags);
  if (r->bad) return false;
  o->n_points += np;
  o->n_contours += nc;
  return true;
}

static bool glyph_into(const ttf_font *f, uint32_t g, int depth, ttf_outline *o,
                       uint32_t *budget);

/* Composite glyph flags (glyf table). */
enum {
  ARG_WORDS = 0x0001,
  ARGS_XY = 0x0002,
  HAVE_SCALE = 0x0008,
  MORE = 0x0020,
  HAVE_XY_SCALE = 0x0040,
  HAVE_2X2 = 0x0080,
  SCALED_OFFSET = 0x0800,
};

/* Reads a 2.14 fixed-point number. */
static double f2dot14(rd *r, size_t at) {
  return s16(r, at) / 16384.0;
}

/* One component of a composite glyph at *at: its glyph, placed by an
 * offset (or by matching one of its points to one already placed) and
 * transformed by a scale or a 2x2 matrix: x' = a x + c y + e,
 * y' = b x + d y + f. */
static bool component(const ttf_font *f, rd *r, size_t *at, int depth,
                      ttf_outline *o, uint32_t *flags, uint32_t *budget) {
  uint32_t fl = u16(r, *at), g = u16(r, *at + 2);
  size_t p = *at + 4;
  int32_t a1, a2;
  if (fl & ARG_WORDS) {
    a1 = fl & ARGS_XY ? s16(r, p) : (int32_t)u16(r, p);
    a2 = fl & ARGS_XY ? s16(r, p + 2) : (int32_t)u16(r, p + 2);
    p += 4;
  } else {
    a1 = fl & ARGS_XY ? (int8_t)u8(r, p) : (int32_t)u8(r, p);
    a2 = fl & ARGS_XY ? (int8_t)u8(r, p + 1) : (int32_t)u8(r, p + 1);
    p += 2;
  }
  double m[4] = {1, 0, 0, 1};
  if (fl & HAVE_SCALE) {
    m[0] = m[3] = f2dot14(r, p);
    p += 2;
  } else if (fl & HAVE_XY_SCALE) {
    m[0] = f2dot14(r, p), m[3] = f2dot14(r, p + 2);
    p += 4;
  } else if (fl & HAVE_2X2) {
    for (int i = 0; i < 4; i++) m[i] = f2dot14(r, p + 2 * i);
    p += 8;
  }
  *at = p;
  *flags = fl;
  if (r->bad) return false;
  uint32_t first = o->n_points;
  if (!glyph_into(f, g, depth + 1, o, budget)) return false;
  double e, ff;
  for (uint32_t i = first; i < o->n_points; i++) {
    double x = o->x[i], y = o->y[i];
    o->x[i] = m[0] * x + m[2] * y;
    o->y[i] = m[1] * x + m[3] * y;
  }
  if (fl & ARGS_XY) {
    e = a1, ff = a2;
    if (fl & SCALED_OFFSET) {
      e = m[0] * a1 + m[2] * a2;
      ff = m[1] * a1 + m[3] * a2;
    }
  } else {
    /* point a1 of the glyph so far meets point a2 of this component */
    uint32_t p1 = (uint32_t)a1, p2 = first + (uint32_t)a2;
    if (p1 >= first || p2 >= o->n_points) return false;
    e = o->x[p1] - o->x[p2];
    ff = o->y[p1] - o->y[p2];
  }
  for (uint32_t i = first; i < o->n_points; i++) o->x[i] += e, o->y[i] += ff;
  return true;
}

static bool glyph_into(const ttf_font *f, uint32_t g, int depth, ttf_outline *o,
                       uint32_t *budget) {
  size_t off, len;
  if (g >= f->n_glyphs || depth > TTF_MAX_COMPONENT_DEPTH ||
      ++*budget > TTF_MAX_COMPONENTS || !glyph_range(f, g, &off, &len))
    return false;
  if (len == 0) return true; /* no outline: a space */
  rd r = {f->data + off, len, false};
  int32_t nc = s16(&r, 0);
  if (r.bad) return false;
  if (nc > 0) return simple_glyph(&r, 0, (uint32_t)nc, o);
  if (nc == 0) return true;
  size_t at = 10;
  uint32_t fl;
  do {
    if (!component(f, &r, &at, depth, o, &fl, budget)) return false;
  } while (fl & MORE);
  return true;
}

bool ttf_glyph_outline(const ttf_font *f, uint32_t g, ttf_outline *out,
                       char *err, size_t n) {
  memset(out, 0, sizeof *out);
  uint32_t budget = 0;
  if (glyph_into(f, g, 0, out, &budget)) return true;
  ttf_outline_free(out);
  fail(err, n, "glyph %u of the font is broken", g);
  return false;
}

void ttf_outline_free(ttf_outline *o) {
  free(o->x), free(o->y), free(o->on), free(o->end);
  memset(o, 0, sizeof *o);
}

/* ---- Outlines to segments ----------------------------------------------- */

static void add_segment(ttf_segment *s, uint32_t *n, double x0, double y0,
                        double cx, double cy, double x2, double y2, bool line) {
  if (line && x0 == x2 && y0 == y2) return;
  if (line) cx = (x0 + x2) / 2, cy = (y0 + y2) / 2;
  s[(*n)++] = (ttf_segment){x0, y0, cx, cy, x2, y2, line};
}

/* One contour, points a..b: walk from an on-curve point (or the implied
 * one between the first two control points) round to it again; two
 * control points in a row imply the on-curve point midway. */
static void contour(const ttf_outline *o, uint32_t a, uint32_t b,
                    ttf_segment *s, uint32_t *n) {
  uint32_t m = b - a + 1, start = 0;
  while (start < m && !o->on[a + start]) start++;
  double sx, sy;
  if (start < m) {
    sx = o->x[a + start], sy = o->y[a + start];
  } else { /* all control points: start midway between the first two */
    start = 0;
    sx = (o->x[a] + o->x[a + (1 % m)]) / 2;
    sy = (o->y[a] + o->y[a + (1 % m)]) / 2;
  }
  double px = sx, py = sy; /* the last on-curve point */
  bool have_c = false, all_off = !o->on[a + start];
  double cx = 0, cy = 0;
  for (uint32_t k = 1; k <= m; k++) {
    uint32_t i = a + (start + k) % m;
    double x = o->x[i], y = o->y[i];
    if (o->on[i]) {
      add_segment(s, n, px, py, cx, cy, x, y, !have_c);
      px = x, py = y, have_c = false;
    } else if (have_c) {
      double mx = (cx + x) / 2, my = (cy + y) / 2;
      add_segment(s, n, px, py, cx, cy, mx, my, false);
      px = mx, py = my, cx = x, cy = y;
    } else {
      cx = x, cy = y, have_c = true;
    }
  }
  /* a contour of control points only closes at its implied start */
  if (all_off) add_segment(s, n, px, py, cx, cy, sx, sy, !have_c);
}

ttf_segment *ttf_outline_segments(const ttf_outline *o, uint32_t *n) {
  *n = 0;
  if (o->n_points == 0) return NULL;
  /* at most one segment per point, and one more per contour */
  ttf_segment *s = xmalloc((o->n_points + o->n_contours) * sizeof *s);
  uint32_t a = 0;
  for (uint32_t c = 0; c < o->n_contours; c++) {
    uint32_t b = o->end[c];
    if (b >= o->n_points || b < a) break;
    contour(o, a, b, s, n);
    a = b + 1;
  }
  return s;
}
