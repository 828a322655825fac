/* A TrueType font reader, written from the TrueType specification
 * (Apple's TrueType Reference Manual and Microsoft's OpenType
 * specification, the chapters on the tables named below).  It reads what
 * the text shape needs: the glyph outlines (glyf through loca, simple and
 * composite glyphs), the character map (cmap formats 0, 4, 6 and 12), the
 * metrics (head, maxp, hhea, hmtx) and the pair kerning of a kern table's
 * format 0 subtable.  Hinting instructions are skipped: the outlines are
 * used as drawn, in font units.
 *
 * Every read is checked against the file's length: a broken font is an
 * error with a message, never a read outside the data. */
#ifndef SCRY_SHAPES_TTF_H
#define SCRY_SHAPES_TTF_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct ttf_font ttf_font;

/* A glyph's outline in font units: n_contours closed contours, contour i
 * made of the points end[i - 1] + 1 .. end[i] (from 0 for the first); on
 * says whether a point is on the curve (otherwise it is the control point
 * of a quadratic Bezier segment, with the on-curve point midway between
 * two consecutive control points implied, as TrueType draws them). */
typedef struct ttf_outline {
  uint32_t n_points, n_contours;
  double *x, *y;
  bool *on;
  uint32_t *end;
} ttf_outline;

/* One piece of an outline: a quadratic Bezier from p0 to p2 with control
 * point p1 (a straight line has p1 midway). */
typedef struct ttf_segment {
  double x0, y0, x1, y1, x2, y2;
  bool line;
} ttf_segment;

/* Reads the font in the file at path (for a TrueType collection, its
 * first font).  NULL with a message in err when the file cannot be read
 * or is not a TrueType font this reader knows. */
ttf_font *ttf_load(const char *path, char *err, size_t err_size);
/* The same from bytes in memory (copied). */
ttf_font *ttf_parse(const uint8_t *data, size_t len, char *err,
                    size_t err_size);
void ttf_free(ttf_font *f);

uint32_t ttf_glyph_count(const ttf_font *f);
/* Font units per em (head.unitsPerEm). */
uint32_t ttf_units_per_em(const ttf_font *f);
/* The glyph of a Unicode code point, 0 (the missing glyph) when the
 * font has none. */
uint32_t ttf_glyph_index(const ttf_font *f, uint32_t code);
/* Advance width and left side bearing of glyph g in font units (hmtx). */
int ttf_advance(const ttf_font *f, uint32_t g, int *lsb);
/* The kerning between glyphs left and right in font units (0 without a
 * pair, or without a kern table). */
int ttf_kerning(const ttf_font *f, uint32_t left, uint32_t right);

/* Glyph g's outline, components of composite glyphs placed and scaled;
 * false with a message when the glyph's data are broken.  An empty glyph
 * (a space) has no contours.  Free with ttf_outline_free. */
bool ttf_glyph_outline(const ttf_font *f, uint32_t g, ttf_outline *out,
                       char *err, size_t err_size);
void ttf_outline_free(ttf_outline *o);

/* The outline's contours as segments (malloc'd, *n of them; NULL when
 * there are none). */
ttf_segment *ttf_outline_segments(const ttf_outline *o, uint32_t *n);

#endif
