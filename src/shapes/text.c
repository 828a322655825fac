/* text { ttf FONT STRING thickness, offset }: each glyph's outline
 * (quadratic Bezier contours, shapes/ttf.h) in the x-y plane, extruded
 * along z from 0 to the thickness.  Glyphs are solids of their own (a
 * union): a point is inside when it is between the caps and inside some
 * glyph's outline by the even-odd rule.
 *
 * Every segment is cut at its extremes in y when it is built, so that each
 * piece is monotone in y: then the even-odd test counts a piece exactly
 * when its ends lie on the two sides of the point's height, with no
 * special cases at joints or at tangents.  A piece is kept as the
 * polynomial P(s) = a s^2 + b s + c, s in [0, 1) (a = 0 for a line); the
 * ray meets its wall where the ray's line in x-y crosses the curve, a
 * quadratic in s, solved in closed form. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "math/roots.h"
#include "shapes/shape.h"
#include "shapes/ttf.h"

/* POV-Ray's depth tolerance for text: trace() from in front of a cap
 * finds it at 1.03e-4 but not at 3.5e-5. */
#define TEXT_TOLERANCE 1e-4
/* A ray this close to parallel to the caps never meets them. */
#define TEXT_PARALLEL 1e-12

typedef struct piece {
  double ax, ay, bx, by, cx, cy; /* P(s) = a s^2 + b s + c */
  double y0, y1;                 /* P(0).y and P(1).y */
  bool flip; /* the normal (P'.y, -P'.x) points into the glyph */
} piece;

typedef struct glyph {
  uint32_t first, n; /* its pieces */
  double lo_x, lo_y, hi_x, hi_y;
} glyph;

typedef struct text {
  double z0, z1; /* z0 <= z1 */
  uint32_t n_glyphs, n_pieces;
  glyph *g;
  piece *p;
} text;

static double px_at(const piece *p, double s) {
  return (p->ax * s + p->bx) * s + p->cx;
}
static double py_at(const piece *p, double s) {
  return (p->ay * s + p->by) * s + p->cy;
}

/* ---- Inside ------------------------------------------------------------- */

/* The parameter in [0, 1] where a piece monotone in y has height y (the
 * caller knows that its ends are on the two sides). */
static double s_at_height(const piece *p, double y) {
  double t[2];
  int n = roots_quadratic(p->ay, p->by, p->cy - y, t);
  double best = 0.5, miss = HUGE_VAL;
  for (int i = 0; i < n; i++) {
    double off = t[i] < 0 ? -t[i] : t[i] > 1 ? t[i] - 1 : 0;
    if (off < miss) miss = off, best = fmin(1, fmax(0, t[i]));
  }
  return best;
}

/* Even-odd rule: does the half-line from (x, y) towards +x cross the
 * glyph's outline an odd number of times? */
static bool glyph_inside(const text *t, const glyph *g, double x, double y) {
  if (x < g->lo_x || x > g->hi_x || y < g->lo_y || y > g->hi_y) return false;
  bool in = false;
  for (uint32_t i = g->first; i < g->first + g->n; i++) {
    const piece *p = &t->p[i];
    if ((p->y0 > y) == (p->y1 > y)) continue;
    if (px_at(p, s_at_height(p, y)) > x) in = !in;
  }
  return in;
}

static bool text_inside(const object *o, vec3 q) {
  const text *t = o->shape;
  if (q.z < t->z0 || q.z > t->z1) return false;
  for (uint32_t i = 0; i < t->n_glyphs; i++)
    if (glyph_inside(t, &t->g[i], q.x, q.y)) return true;
  return false;
}

/* ---- Intersection ------------------------------------------------------- */

/* Does the ray's stretch [a, b] pass over the glyph's box in x-y? */
static bool meets_box(const glyph *g, const ray *r, double a, double b) {
  double lo[2] = {g->lo_x, g->lo_y}, hi[2] = {g->hi_x, g->hi_y};
  double o[2] = {r->o.x, r->o.y}, d[2] = {r->d.x, r->d.y};
  for (int k = 0; k < 2; k++) {
    if (d[k] == 0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return false;
      continue;
    }
    double t0 = (lo[k] - o[k]) / d[k], t1 = (hi[k] - o[k]) / d[k];
    if (t0 > t1) {
      double s = t0;
      t0 = t1, t1 = s;
    }
    a = fmax(a, t0), b = fmin(b, t1);
  }
  return a <= b;
}

/* The crossings of piece i's wall with the ray in (lo, hi), added. */
static int wall_crossings(const object *o, uint32_t i, const ray *r, double lo,
                          double hi, hit *out, int n, int max) {
  const text *tx = o->shape;
  const piece *p = &tx->p[i];
  /* the ray's line in x-y: d.x (y(s) - o.y) - d.y (x(s) - o.x) = 0 */
  double k2 = r->d.x * p->ay - r->d.y * p->ax;
  double k1 = r->d.x * p->by - r->d.y * p->bx;
  double k0 = r->d.x * (p->cy - r->o.y) - r->d.y * (p->cx - r->o.x);
  double s[2];
  int m = roots_quadratic(k2, k1, k0, s);
  for (int j = 0; j < m; j++) {
    /* half-open, so that a joint between pieces counts once */
    if (s[j] < 0 || s[j] >= 1) continue;
    double x = px_at(p, s[j]), y = py_at(p, s[j]);
    double t = fabs(r->d.x) > fabs(r->d.y) ? (x - r->o.x) / r->d.x
                                           : (y - r->o.y) / r->d.y;
    if (t <= lo || t >= hi) continue;
    double z = r->o.z + t * r->d.z;
    if (z < tx->z0 || z > tx->z1) continue;
    if (n < max) out[n++] = (hit){.t = t, .obj = o, .part = (int)i};
  }
  return n;
}

/* The cap crossings of one glyph in (lo, hi), added. */
static int cap_crossings(const object *o, const glyph *g, const ray *r,
                         double lo, double hi, hit *out, int n, int max) {
  const text *t = o->shape;
  if (fabs(r->d.z) < TEXT_PARALLEL) return n;
  for (int c = 0; c < 2; c++) {
    double h = c ? t->z1 : t->z0;
    double d = (h - r->o.z) / r->d.z;
    if (d <= lo || d >= hi) continue;
    if (!glyph_inside(t, g, r->o.x + d * r->d.x, r->o.y + d * r->d.y)) continue;
    if (n < max) out[n++] = (hit){.t = d, .obj = o, .part = -1 - c};
  }
  return n;
}

/* Every surface crossing in (lo, hi), at most max of them, unsorted. */
static int crossings(const object *o, const ray *r, double lo, double hi,
                     hit *out, int max) {
  const text *t = o->shape;
  int n = 0;
  lo = fmax(lo, TEXT_TOLERANCE);
  /* the stretch of the ray between the caps */
  double a = lo, b = hi;
  if (fabs(r->d.z) < TEXT_PARALLEL) {
    if (r->o.z < t->z0 || r->o.z > t->z1) return 0;
  } else {
    double t0 = (t->z0 - r->o.z) / r->d.z, t1 = (t->z1 - r->o.z) / r->d.z;
    a = fmax(a, fmin(t0, t1)), b = fmin(b, fmax(t0, t1));
    if (a > b) return 0;
  }
  for (uint32_t i = 0; i < t->n_glyphs; i++) {
    const glyph *g = &t->g[i];
    if (!meets_box(g, r, a, b)) continue;
    n = cap_crossings(o, g, r, lo, hi, out, n, max);
    for (uint32_t k = g->first; k < g->first + g->n; k++)
      n = wall_crossings(o, k, r, lo, hi, out, n, max);
  }
  return n;
}

static bool text_intersect(const object *o, const ray *r, double tmin,
                           double tmax, hit *h) {
  return shape_nearest_crossing(crossings, o, r, tmin, tmax, h);
}

static int text_all_hits(const object *o, const ray *r, double tmin,
                         double tmax, hit *out, int max) {
  return shape_sorted_crossings(crossings, o, r, tmin, tmax, out, max);
}

/* ---- Normals ------------------------------------------------------------ */

/* The parameter of the piece's point nearest (x, y): where
 * (P(s) - q) . P'(s), a cubic, vanishes, or an end. */
static double nearest_s(const piece *p, double x, double y) {
  double ex = p->cx - x, ey = p->cy - y;
  double c[4] = {2 * (p->ax * p->ax + p->ay * p->ay),
                 3 * (p->ax * p->bx + p->ay * p->by),
                 p->bx * p->bx + p->by * p->by + 2 * (p->ax * ex + p->ay * ey),
                 p->bx * ex + p->by * ey};
  double cand[5] = {0, 1}, best = 0, best_d = HUGE_VAL;
  int n = 2 + roots_cubic(c, cand + 2);
  for (int i = 0; i < n; i++) {
    double s = fmin(1, fmax(0, cand[i]));
    double dx = px_at(p, s) - x, dy = py_at(p, s) - y;
    if (dx * dx + dy * dy < best_d) best_d = dx * dx + dy * dy, best = s;
  }
  return best;
}

/* The piece's direction at s (its chord where the derivative vanishes). */
static void tangent(const piece *p, double s, double *tx, double *ty) {
  *tx = 2 * p->ax * s + p->bx, *ty = 2 * p->ay * s + p->by;
  if (*tx == 0 && *ty == 0) *tx = p->ax + p->bx, *ty = p->ay + p->by;
}

static vec3 text_normal(const object *o, vec3 q, const hit *h) {
  const text *t = o->shape;
  if (h->part == -1) return v3(0, 0, -1);
  if (h->part == -2) return v3(0, 0, 1);
  const piece *p = &t->p[h->part];
  double tx, ty;
  tangent(p, nearest_s(p, q.x, q.y), &tx, &ty);
  double k = p->flip ? -1 : 1;
  return v3(k * ty, -k * tx, 0);
}

static bool text_bounds(const object *o, bbox *b) {
  const text *t = o->shape;
  if (!t->n_glyphs) return false;
  b->lo = v3(t->g[0].lo_x, t->g[0].lo_y, t->z0);
  b->hi = v3(t->g[0].hi_x, t->g[0].hi_y, t->z1);
  for (uint32_t i = 1; i < t->n_glyphs; i++) {
    b->lo.x = fmin(b->lo.x, t->g[i].lo_x),
    b->lo.y = fmin(b->lo.y, t->g[i].lo_y);
    b->hi.x = fmax(b->hi.x, t->g[i].hi_x),
    b->hi.y = fmax(b->hi.y, t->g[i].hi_y);
  }
  return true;
}

static bool text_absorb(object *o, const xform *t) {
  (void)o, (void)t;
  return false;
}

static void *text_copy(arena *a, const void *shape) {
  return arena_dup(a, shape, sizeof(text));
}

const shape_ops text_ops = {SHAPE_TEXT,  text_intersect, text_all_hits,
                            text_inside, text_normal,    text_bounds,
                            text_absorb, text_copy};

/* ---- Building ----------------------------------------------------------- */

/* A growing text: the arena arrays are made at the end. */
typedef struct text_builder {
  double z0, z1;
  glyph *g;
  piece *p;
  uint32_t n_glyphs, cap_glyphs, n_pieces, cap_pieces;
} text_builder;

static text_builder *builder_new(double thickness) {
  text_builder *b = calloc(1, sizeof *b);
  if (!b) abort();
  b->z0 = fmin(0, thickness), b->z1 = fmax(0, thickness);
  return b;
}

static void add_piece(text_builder *b, double x0, double y0, double x1,
                      double y1, double x2, double y2, bool line) {
  piece p = {.cx = x0, .cy = y0, .y0 = y0, .y1 = y2};
  if (line) {
    p.bx = x2 - x0, p.by = y2 - y0;
  } else {
    p.bx = 2 * (x1 - x0), p.by = 2 * (y1 - y0);
    p.ax = x0 - 2 * x1 + x2, p.ay = y0 - 2 * y1 + y2;
  }
  if (p.ax == 0 && p.ay == 0 && p.bx == 0 && p.by == 0) return; /* a dot */
  if (b->n_pieces == b->cap_pieces) {
    b->cap_pieces = b->cap_pieces ? 2 * b->cap_pieces : 64;
    b->p = realloc(b->p, b->cap_pieces * sizeof *b->p);
    if (!b->p) abort();
  }
  b->p[b->n_pieces++] = p;
}

/* A segment (in the glyph's final place), cut where it turns in y: its
 * two halves by de Casteljau's construction, the turning point's height
 * given to both controls so that each half is monotone. */
static void add_segment(text_builder *b, const ttf_segment *s) {
  double den = s->y0 - 2 * s->y1 + s->y2;
  double u = den != 0 ? (s->y0 - s->y1) / den : -1;
  if (s->line || !(u > 0 && u < 1)) {
    add_piece(b, s->x0, s->y0, s->x1, s->y1, s->x2, s->y2, s->line);
    return;
  }
  double qx0 = s->x0 + u * (s->x1 - s->x0), qx1 = s->x1 + u * (s->x2 - s->x1);
  double qy0 = s->y0 + u * (s->y1 - s->y0), qy1 = s->y1 + u * (s->y2 - s->y1);
  double mx = qx0 + u * (qx1 - qx0), my = qy0 + u * (qy1 - qy0);
  add_piece(b, s->x0, s->y0, qx0, my, mx, my, false);
  add_piece(b, mx, my, qx1, my, s->x2, s->y2, false);
}

/* Turns each piece's normal outward: the point just off its middle along
 * the normal must be outside the glyph. */
static void orient(text *t, const glyph *g) {
  double size = fmax(g->hi_x - g->lo_x, g->hi_y - g->lo_y);
  double eps = OUTLINE_SIDE_PROBE * (size > 0 ? size : 1);
  for (uint32_t i = g->first; i < g->first + g->n; i++) {
    piece *p = &t->p[i];
    double tx, ty;
    tangent(p, 0.5, &tx, &ty);
    double len = sqrt(tx * tx + ty * ty);
    double mx = px_at(p, 0.5), my = py_at(p, 0.5);
    p->flip = glyph_inside(t, g, mx + eps * ty / len, my - eps * tx / len);
  }
}

static void builder_add(text_builder *b, const ttf_segment *s, uint32_t n,
                        double scale, double dx, double dy) {
  uint32_t first = b->n_pieces;
  for (uint32_t i = 0; i < n; i++) {
    ttf_segment m = {s[i].x0 * scale + dx,
                     s[i].y0 * scale + dy,
                     s[i].x1 * scale + dx,
                     s[i].y1 * scale + dy,
                     s[i].x2 * scale + dx,
                     s[i].y2 * scale + dy,
                     s[i].line};
    add_segment(b, &m);
  }
  if (b->n_pieces == first) return;
  glyph g = {first,    b->n_pieces - first, HUGE_VAL,
             HUGE_VAL, -HUGE_VAL,           -HUGE_VAL};
  /* the pieces lie in the hull of their ends and control points */
  for (uint32_t i = 0; i < n; i++) {
    double xs[3] = {s[i].x0, s[i].x1, s[i].x2},
           ys[3] = {s[i].y0, s[i].y1, s[i].y2};
    for (int k = 0; k < 3; k++) {
      g.lo_x = fmin(g.lo_x, xs[k] * scale + dx);
      g.hi_x = fmax(g.hi_x, xs[k] * scale + dx);
      g.lo_y = fmin(g.lo_y, ys[k] * scale + dy);
      g.hi_y = fmax(g.hi_y, ys[k] * scale + dy);
    }
  }
  if (b->n_glyphs == b->cap_glyphs) {
    b->cap_glyphs = b->cap_glyphs ? 2 * b->cap_glyphs : 16;
    b->g = realloc(b->g, b->cap_glyphs * sizeof *b->g);
    if (!b->g) abort();
  }
  b->g[b->n_glyphs++] = g;
}

static object *builder_finish(arena *a, text_builder *b) {
  text *t = ARENA_NEW(a, text);
  t->z0 = b->z0, t->z1 = b->z1;
  t->n_glyphs = b->n_glyphs, t->n_pieces = b->n_pieces;
  t->g = ARENA_ARRAY(a, glyph, b->n_glyphs ? b->n_glyphs : 1);
  t->p = ARENA_ARRAY(a, piece, b->n_pieces ? b->n_pieces : 1);
  if (b->n_glyphs) memcpy(t->g, b->g, b->n_glyphs * sizeof *t->g);
  if (b->n_pieces) memcpy(t->p, b->p, b->n_pieces * sizeof *t->p);
  for (uint32_t i = 0; i < t->n_glyphs; i++) orient(t, &t->g[i]);
  free(b->g), free(b->p), free(b);
  return object_new(a, &text_ops, t);
}

/* POV-Ray's layout, measured with trace() (tests/scenes/text-layout.pov):
 * glyph k is drawn at the pen, which starts at minus the first glyph's
 * left side bearing and moves on by each advance plus the kerning of the
 * pair; all in ems (font units / units per em); glyph k is moved further
 * by k times the offset's x and y (its z is not used by POV-Ray). */
object *text_new(arena *a, const ttf_font *f, const uint32_t *codes, uint32_t n,
                 double thickness, vec3 offset, char *err, size_t err_size) {
  text_builder *b = builder_new(thickness);
  double scale = 1.0 / ttf_units_per_em(f);
  double pen = 0;
  uint32_t prev = 0;
  for (uint32_t k = 0; k < n; k++) {
    uint32_t g = ttf_glyph_index(f, codes[k]);
    int lsb, adv = ttf_advance(f, g, &lsb);
    if (k == 0)
      pen = -lsb;
    else
      pen += ttf_kerning(f, prev, g);
    ttf_outline ol;
    if (!ttf_glyph_outline(f, g, &ol, err, err_size)) {
      free(b->g), free(b->p), free(b);
      return NULL;
    }
    uint32_t m;
    ttf_segment *s = ttf_outline_segments(&ol, &m);
    builder_add(b, s, m, scale, pen * scale + k * offset.x, k * offset.y);
    free(s);
    ttf_outline_free(&ol);
    pen += adv;
    prev = g;
  }
  return builder_finish(a, b);
}
