/* Evaluation of pigments, normals, textures and materials: patterns and
 * their modifiers, maps, warps and images (POV-Ray reference 3.4.6 to
 * 3.4.9).  Each block is read as POV-Ray's Parse_Pattern reads it: an
 * optional identifier to start from, an optional pattern (or colour),
 * then modifiers in any order.
 *
 * Memory: patterns, maps, normals and images go straight into the scene
 * arena (they are immutable once built and shared by every texture that
 * uses them); pigments and texture layers are built in the statement
 * arena and made permanent by eval.c's keep functions, which share equal
 * ones. */
#include "lang/evaltex.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lang/eval.h"
#include "lang/expr.h"
#include "lang/fn.h"
#include "lang/lang.h"
#include "lang/lex.h"
#include "parser.h"
#include "texture/image_map.h"
#include "texture/noise.h"
#include "texture/pigment.h"
#include "texture/warp.h"

/* POV-Ray's EPSILON: brick's mortar is stored this much (twice) smaller
 * than given, so that mortar of 0 still leaves bricks touching. */
#define MORTAR_EPSILON 1.0e-10
/* the largest exponent mandel and julia take (POV-Ray's) */
#define FRACTAL_MAX_EXPONENT 33

/* One image file as one use of it needs it: decoded for colour, or raw
 * (bump maps and image patterns take the file's numbers as they are). */
typedef struct image_entry {
  char *path;
  int mode;     /* IMG_COLOUR, IMG_RAW */
  double gamma; /* a gamma given in the block (0: the file's) */
  image_data *data;
} image_entry;

enum { IMG_COLOUR, IMG_RAW };

/* What the evaluator keeps for one parse. */
typedef struct evtex_state {
  image_entry *images;
  int n_images, cap_images;
  const tnormal *default_normal; /* #default { normal { } } */
} evtex_state;

static evtex_state *state(lang *L) {
  if (!L->tex) L->tex = xcalloc(1, sizeof(evtex_state));
  return L->tex;
}

static double item_float(lang *L, ast *it, int i) {
  return expr_get_float(L, &it->v[i], it->vloc[i], lex_token_name(it->kind));
}

static vec3 item_vec3(lang *L, ast *it, int i) {
  return expr_get_vec3(L, &it->v[i], it->vloc[i], lex_token_name(it->kind));
}

/* A pattern to modify: a copy of base (patterns are shared once built). */
static pattern *pattern_copy(lang *L, const pattern *base) {
  pattern *p = ARENA_NEW(L->mem, pattern);
  if (base) *p = *base;
  return p;
}

/* ---- Pattern types ----------------------------------------------------- */

/* The pattern a keyword names, PAT_NONE if it names none. */
static pattern_kind pattern_of_keyword(int kw) {
  switch (kw) {
  case K_AGATE: return PAT_AGATE;
  case K_AOI: return PAT_AOI;
  case K_AVERAGE: return PAT_AVERAGE;
  case K_BOXED: return PAT_BOXED;
  case K_BOZO: return PAT_BOZO;
  case K_BRICK: return PAT_BRICK;
  case K_BUMPS: return PAT_BUMPS;
  case K_CELLS: return PAT_CELLS;
  case K_CHECKER: return PAT_CHECKER;
  case K_CRACKLE: return PAT_CRACKLE;
  case K_CUBIC: return PAT_CUBIC;
  case K_CYLINDRICAL: return PAT_CYLINDRICAL;
  case K_DENTS: return PAT_DENTS;
  case K_FACETS: return PAT_FACETS;
  case K_FUNCTION: return PAT_FUNCTION;
  case K_GRADIENT: return PAT_GRADIENT;
  case K_GRANITE: return PAT_GRANITE;
  case K_HEXAGON: return PAT_HEXAGON;
  case K_IMAGE_MAP:
  case K_BUMP_MAP: return PAT_IMAGE;
  case K_IMAGE_PATTERN: return PAT_IMAGE_PATTERN;
  case K_JULIA: return PAT_JULIA;
  case K_LEOPARD: return PAT_LEOPARD;
  case K_MAGNET: return PAT_MAGNET;
  case K_MANDEL: return PAT_MANDEL;
  case K_MARBLE: return PAT_MARBLE;
  case K_OBJECT: return PAT_OBJECT;
  case K_ONION: return PAT_ONION;
  case K_PIGMENT_PATTERN: return PAT_PIGMENT_PATTERN;
  case K_PLANAR: return PAT_PLANAR;
  case K_QUILTED: return PAT_QUILTED;
  case K_RADIAL: return PAT_RADIAL;
  case K_RIPPLES: return PAT_RIPPLES;
  case K_SLOPE: return PAT_SLOPE;
  case K_SPHERICAL: return PAT_SPHERICAL;
  case K_SPIRAL1: return PAT_SPIRAL1;
  case K_SPIRAL2: return PAT_SPIRAL2;
  case K_SPOTTED: return PAT_SPOTTED;
  case K_SQUARE: return PAT_SQUARE;
  case K_TRIANGULAR: return PAT_TRIANGULAR;
  case K_WAVES: return PAT_WAVES;
  case K_WOOD: return PAT_WOOD;
  case K_WRINKLES: return PAT_WRINKLES;
  default: return PAT_NONE;
  }
}

static void fractal_args(lang *L, pattern *p, ast *it) {
  fractal_params *f = &p->u.fractal;
  if (it->kind == K_MANDEL) {
    f->iterations = value_to_int(item_float(L, it, 0));
  } else if (it->kind == K_JULIA) {
    vec3 c = item_vec3(L, it, 0);
    f->cr = c.x, f->ci = c.y;
    f->iterations = value_to_int(item_float(L, it, 1));
  } else { /* magnet TYPE mandel N | magnet TYPE julia UV, N */
    int type = value_to_int(item_float(L, it, 0));
    if (type != 1 && type != 2)
      diag_error(it->vloc[0], "magnet is of type 1 or 2, not %d", type);
    f->magnet = type == 2 ? 2 : 1;
    ast *k = it->kids;
    f->magnet_julia = k->kind == K_JULIA;
    if (f->magnet_julia) {
      vec3 c = item_vec3(L, k, 0);
      f->cr = c.x, f->ci = c.y;
      f->iterations = value_to_int(item_float(L, k, 1));
    } else {
      f->iterations = value_to_int(item_float(L, k, 0));
    }
  }
  if (f->iterations < 1) f->iterations = 1;
}

/* slope { [point_at] V [, LOW, HIGH] [altitude V [, LOW, HIGH]] } and the
 * simple slope V, with POV-Ray's normalisation of the two weights. */
static void slope_args(lang *L, pattern *p, ast *it) {
  if (it->n) {
    p->u.slope.direction = item_vec3(L, it, 0);
  } else {
    for (ast *k = it->kids; k; k = k->next) {
      if (k->kind == K_SLOPE || k->kind == K_POINT_AT) {
        p->u.slope.direction = item_vec3(L, k, 0);
        p->u.slope.point_at = k->kind == K_POINT_AT;
      } else if (k->kind == K_RANGE) {
        double lo = item_float(L, k, 0), hi = item_float(L, k, 1);
        if (hi != 0 && hi == lo) {
          diag_warning(k->loc, "zero slope range, ignored");
        } else {
          p->u.slope.low = lo, p->u.slope.width = hi - lo;
        }
      } else if (k->kind == K_ALTITUDE) {
        p->u.slope.altitude = item_vec3(L, k, 0);
        for (ast *r = k->kids; r; r = r->next) {
          double lo = item_float(L, r, 0), hi = item_float(L, r, 1);
          if (hi != 0 && hi == lo)
            diag_warning(r->loc, "zero gradient range, ignored");
          else
            p->u.slope.alt_low = lo, p->u.slope.alt_width = hi - lo;
        }
      }
    }
  }
  if (p->u.slope.point_at) {
    p->u.slope.slope_len = 1, p->u.slope.alt_len = 0;
    return;
  }
  double sl = v3_len(p->u.slope.direction), al = v3_len(p->u.slope.altitude);
  if (sl + al == 0) {
    diag_error(it->loc, "slope needs a direction (both lengths are zero)");
    p->u.slope.slope_len = 1;
    return;
  }
  p->u.slope.direction = v3_norm(p->u.slope.direction);
  p->u.slope.altitude = v3_norm(p->u.slope.altitude);
  p->u.slope.slope_len = sl / (sl + al);
  p->u.slope.alt_len = 1 - p->u.slope.slope_len;
}

static const image_map *image_block(lang *L, ast *it, bool bump,
                                    double *bump_size);

/* Sets p to the pattern of a pattern node, with its arguments. */
static void pattern_type(lang *L, pattern *p, ast *it) {
  /* a new pattern keeps the modifiers given before it (POV-Ray changes
   * the pattern of the pigment it copied) */
  const warp *warps = p->warps;
  uint32_t n_warps = p->n_warps;
  bool has_turb = p->has_turb;
  turb_params turb = p->turb;
  bool had = p->kind != PAT_NONE;
  wave_kind wave = p->wave;
  double frequency = p->frequency, phase = p->phase, exponent = p->exponent;
  pattern_kind kind = pattern_of_keyword(it->kind);
  pattern_init(p, kind);
  p->warps = warps, p->n_warps = n_warps;
  if (has_turb) p->has_turb = true, p->turb = turb;
  /* ... and its wave: the form (unless the new pattern brings its own,
   * as marble, wood and the spirals bring the triangle wave), frequency
   * (unless the new one takes none), phase and poly_wave's exponent */
  if (had) {
    if (p->wave == WAVE_RAMP) p->wave = wave;
    if (p->frequency != 0) p->frequency = frequency;
    p->phase = phase;
    p->exponent = exponent;
  }
  switch (kind) {
  case PAT_GRADIENT: {
    vec3 g = item_vec3(L, it, 0);
    if (v3_len(g) == 0) {
      diag_error(it->vloc[0], "gradient needs a direction, not <0, 0, 0>");
      g = v3(1, 0, 0);
    }
    p->u.gradient = v3_norm(g);
    break;
  }
  case PAT_SPIRAL1:
  case PAT_SPIRAL2:
    p->u.arms = (short)value_to_int(item_float(L, it, 0));
    break;
  case PAT_MANDEL:
  case PAT_JULIA:
  case PAT_MAGNET: fractal_args(L, p, it); break;
  case PAT_SLOPE: slope_args(L, p, it); break;
  case PAT_FUNCTION: {
    const value *v = &it->v[0];
    if (v->kind != VAL_FUNCTION) break;
    if (v->u.fn->missing)
      diag_error(it->loc,
                 "this function needs %s, which scry does not implement yet",
                 v->u.fn->missing);
    p->u.fn = v->u.fn;
    break;
  }
  case PAT_IMAGE_PATTERN: p->u.image = image_block(L, it, false, NULL); break;
  default: break;
  }
}

static bool is_pattern_node(const ast *it) {
  return it->kind != K_NORMAL && it->kind != K_PIGMENT &&
         pattern_of_keyword(it->kind) != PAT_NONE;
}

/* ---- Warps -------------------------------------------------------------- */

/* black_hole repeat: POV-Ray moves the centre and widens the repeat so
 * that holes never overlap (Check_BH_Parameters). */
static void black_hole_check(warp *w, srcloc at) {
  if (!w->u.black_hole.repeating) return;
  double *c[3] = {&w->u.black_hole.centre.x, &w->u.black_hole.centre.y,
                  &w->u.black_hole.centre.z};
  double *r[3] = {&w->u.black_hole.repeat.x, &w->u.black_hole.repeat.y,
                  &w->u.black_hole.repeat.z};
  double u[3] = {w->u.black_hole.uncertainty.x, w->u.black_hole.uncertainty.y,
                 w->u.black_hole.uncertainty.z};
  double rad = w->u.black_hole.radius;
  for (int i = 0; i < 3; i++) {
    if (*r[i] <= 0) continue;
    if (*c[i] < rad) *c[i] = rad;
    if (*r[i] < *c[i] + rad + u[i]) {
      *r[i] = *c[i] + rad + u[i];
      diag_warning(at, "black_hole repeat %c too small: increased to %g",
                   "xyz"[i], *r[i]);
    }
  }
}

static void warp_item(lang *L, warp *w, ast *k) {
  switch (k->kind) {
  case K_OCTAVES: {
    double o = item_float(L, k, 0);
    w->u.turb.octaves = o < TURB_OCTAVES_MIN   ? TURB_OCTAVES_MIN
                        : o > TURB_OCTAVES_MAX ? TURB_OCTAVES_MAX
                                               : (int)o;
    return;
  }
  case K_OMEGA: w->u.turb.omega = item_float(L, k, 0); return;
  case K_LAMBDA: w->u.turb.lambda = item_float(L, k, 0); return;
  case K_OFFSET: w->u.repeat.offset = item_vec3(L, k, 0); return;
  case K_FLIP: {
    vec3 f = item_vec3(L, k, 0);
    w->u.repeat.flip =
        v3(f.x != 0 ? -1 : 1, f.y != 0 ? -1 : 1, f.z != 0 ? -1 : 1);
    return;
  }
  case K_STRENGTH: w->u.black_hole.strength = item_float(L, k, 0); return;
  case K_FALLOFF: w->u.black_hole.power = item_float(L, k, 0); return;
  case K_INVERSE: w->u.black_hole.inverse = true; return;
  case K_TYPE: return; /* black_hole type 0 is the only one */
  case K_REPEAT:
    w->u.black_hole.repeat = item_vec3(L, k, 0);
    w->u.black_hole.repeating = true;
    black_hole_check(w, k->loc);
    return;
  case K_TURBULENCE:
    w->u.black_hole.uncertainty = item_vec3(L, k, 0);
    w->u.black_hole.uncertain = true;
    black_hole_check(w, k->loc);
    return;
  case K_ORIENTATION:
    w->u.map.orientation = v3_norm(item_vec3(L, k, 0));
    return;
  case K_DIST_EXP: w->u.map.dist_exp = item_float(L, k, 0); return;
  case K_MAJOR_RADIUS: w->u.map.major_radius = item_float(L, k, 0); return;
  }
}

/* Which items each warp takes (POV-Ray's Parse_Warp). */
static bool warp_takes(warp_kind w, int item) {
  switch (w) {
  case WARP_TURBULENCE:
    return item == K_OCTAVES || item == K_OMEGA || item == K_LAMBDA;
  case WARP_REPEAT: return item == K_OFFSET || item == K_FLIP;
  case WARP_BLACK_HOLE:
    return item == K_STRENGTH || item == K_FALLOFF || item == K_INVERSE ||
           item == K_TYPE || item == K_REPEAT || item == K_TURBULENCE;
  case WARP_TOROIDAL:
    if (item == K_MAJOR_RADIUS) return true;
    /* fall through */
  case WARP_CYLINDRICAL:
  case WARP_SPHERICAL: return item == K_ORIENTATION || item == K_DIST_EXP;
  default: return false;
  }
}

/* repeat V: the one axis V is along and its width. */
static void repeat_axis(lang *L, warp *w, ast *head) {
  vec3 v = item_vec3(L, head, 0);
  double c[3] = {v.x, v.y, v.z};
  w->u.repeat.axis = -1;
  for (int i = 0; i < 3; i++) {
    if (c[i] == 0) continue;
    if (w->u.repeat.axis >= 0) {
      diag_error(head->vloc[0], "warp repeat works along one axis only");
      break;
    }
    w->u.repeat.axis = i;
  }
  if (w->u.repeat.axis < 0) {
    diag_error(head->vloc[0], "warp repeat needs an axis (a non-zero width)");
    w->u.repeat.axis = 0, c[0] = 1;
  }
  w->u.repeat.width = c[w->u.repeat.axis];
  w->u.repeat.flip = v3(1, 1, 1);
}

static void eval_warp(lang *L, pattern *p, ast *node) {
  warp w;
  memset(&w, 0, sizeof w);
  ast *head = node->kids;
  switch (head->kind) {
  case K_TURBULENCE:
    w.kind = WARP_TURBULENCE;
    warp_turb_default(&w.u.turb);
    w.u.turb.amount = item_vec3(L, head, 0);
    break;
  case K_REPEAT:
    w.kind = WARP_REPEAT;
    repeat_axis(L, &w, head);
    break;
  case K_BLACK_HOLE:
    w.kind = WARP_BLACK_HOLE;
    w.u.black_hole.centre = item_vec3(L, head, 0);
    w.u.black_hole.radius = item_float(L, head, 1);
    w.u.black_hole.strength = 1;
    w.u.black_hole.power = 2;
    break;
  case K_PLANAR:
    w.kind = WARP_PLANAR;
    w.u.map.orientation = v3(0, 0, 1);
    if (head->n == 2) {
      w.u.map.orientation = v3_norm(item_vec3(L, head, 0));
      w.u.map.offset = item_float(L, head, 1);
    }
    break;
  case K_CYLINDRICAL:
  case K_SPHERICAL:
  case K_TOROIDAL:
    w.kind = head->kind == K_CYLINDRICAL ? WARP_CYLINDRICAL
             : head->kind == K_SPHERICAL ? WARP_SPHERICAL
                                         : WARP_TOROIDAL;
    w.u.map.orientation = v3(0, 0, 1);
    w.u.map.major_radius = 1;
    break;
  default: w.kind = WARP_CUBIC; break;
  }
  for (ast *k = head->next; k; k = k->next) {
    if (warp_takes(w.kind, k->kind))
      warp_item(L, &w, k);
    else
      eval_misplaced(k, "this warp");
  }
  warp_add(L->mem, p, &w);
}

/* ---- Pattern modifiers ------------------------------------------------- */

typedef enum block_kind { IN_PIGMENT, IN_NORMAL, IN_TEXTURE } block_kind;

/* A modifier that needs a pattern of one kind. */
static bool needs_kind(ast *it, const pattern *p, bool ok, const char *what) {
  if (ok) return true;
  diag_error(it->loc, "%s can be used only with %s, not with %s",
             lex_token_name(it->kind), what, pattern_kind_names[p->kind]);
  return false;
}

static bool is_fractal(pattern_kind k) {
  return k == PAT_MANDEL || k == PAT_JULIA || k == PAT_MAGNET;
}

static void turbulence_on(pattern *p) {
  p->has_turb = true;
}

/* The modifiers every pattern takes (and the kind-specific ones); maps
 * and the normal's own items are handled by each block.  False if the
 * item is none of these. */
static bool pattern_mod(lang *L, pattern *p, ast *it) {
  xform t;
  switch (it->kind) {
  case K_TURBULENCE:
    turbulence_on(p);
    p->turb.amount = item_vec3(L, it, 0);
    return true;
  case K_OCTAVES: {
    turbulence_on(p);
    double o = item_float(L, it, 0);
    p->turb.octaves = o < TURB_OCTAVES_MIN   ? TURB_OCTAVES_MIN
                      : o > TURB_OCTAVES_MAX ? TURB_OCTAVES_MAX
                                             : (int)o;
    return true;
  }
  case K_OMEGA:
    turbulence_on(p);
    p->turb.omega = item_float(L, it, 0);
    return true;
  case K_LAMBDA:
    turbulence_on(p);
    p->turb.lambda = item_float(L, it, 0);
    return true;
  case K_FREQUENCY: p->frequency = item_float(L, it, 0); return true;
  case K_PHASE: p->phase = item_float(L, it, 0); return true;
  case K_RAMP_WAVE: p->wave = WAVE_RAMP; return true;
  case K_TRIANGLE_WAVE: p->wave = WAVE_TRIANGLE; return true;
  case K_SINE_WAVE: p->wave = WAVE_SINE; return true;
  case K_SCALLOP_WAVE: p->wave = WAVE_SCALLOP; return true;
  case K_CUBIC_WAVE: p->wave = WAVE_CUBIC; return true;
  case K_POLY_WAVE:
    p->wave = WAVE_POLY;
    if (it->n) p->exponent = item_float(L, it, 0);
    return true;
  case K_NOISE_GENERATOR: {
    double g = item_float(L, it, 0);
    if (g < NOISE_ORIGINAL || g > NOISE_PERLIN)
      diag_error(it->vloc[0], "noise_generator is 1, 2 or 3, not %g", g);
    else
      p->noise_generator = (uint8_t)g;
    return true;
  }
  case K_WARP: eval_warp(L, p, it); return true;
  case K_QUICK_COLOR: return true; /* only for POV-Ray's quick previews */
  case K_AGATE_TURB:
    if (needs_kind(it, p, p->kind == PAT_AGATE, "agate")) {
      p->u.agate_turb = item_float(L, it, 0);
      turbulence_on(p);
    }
    return true;
  case K_BRICK_SIZE:
    if (needs_kind(it, p, p->kind == PAT_BRICK, "brick"))
      p->u.brick.size = item_vec3(L, it, 0);
    return true;
  case K_MORTAR:
    if (needs_kind(it, p, p->kind == PAT_BRICK, "brick"))
      p->u.brick.mortar = item_float(L, it, 0) - MORTAR_EPSILON * 2;
    return true;
  case K_CONTROL0:
  case K_CONTROL1:
    if (needs_kind(it, p, p->kind == PAT_QUILTED, "quilted")) {
      double c = item_float(L, it, 0);
      if (it->kind == K_CONTROL0)
        p->u.quilted.control0 = c;
      else
        p->u.quilted.control1 = c;
    }
    return true;
  case K_METRIC:
    if (needs_kind(it, p, p->kind == PAT_CRACKLE || p->kind == PAT_FACETS,
                   "crackle or facets")) {
      /* a vector for old scenes; only its x is used (as in POV-Ray) */
      double m = item_vec3(L, it, 0).x;
      if (p->kind == PAT_CRACKLE)
        p->u.crackle.metric = m;
      else
        p->u.facets.metric = m;
    }
    return true;
  case K_FORM:
    if (needs_kind(it, p, p->kind == PAT_CRACKLE, "crackle"))
      p->u.crackle.form = item_vec3(L, it, 0);
    return true;
  case K_OFFSET:
    if (needs_kind(it, p, p->kind == PAT_CRACKLE, "crackle"))
      p->u.crackle.offset = item_float(L, it, 0);
    return true;
  case K_SOLID:
    if (needs_kind(it, p, p->kind == PAT_CRACKLE, "crackle"))
      p->u.crackle.solid = true;
    return true;
  case K_EXTERIOR:
  case K_INTERIOR:
    if (needs_kind(it, p, is_fractal(p->kind), "mandel, julia or magnet")) {
      int type = value_to_int(item_float(L, it, 0));
      int max = it->kind == K_EXTERIOR ? 8 : 6;
      if (type < 0 || type > max)
        diag_error(it->vloc[0], "%s type is 0 to %d, not %d",
                   lex_keyword_name(it->kind), max, type);
      else if (it->kind == K_EXTERIOR)
        p->u.fractal.exterior = type,
        p->u.fractal.exterior_factor = item_float(L, it, 1);
      else
        p->u.fractal.interior = type,
        p->u.fractal.interior_factor = item_float(L, it, 1);
    }
    return true;
  case K_EXPONENT:
    if (needs_kind(it, p, p->kind == PAT_MANDEL || p->kind == PAT_JULIA,
                   "mandel or julia")) {
      int e = value_to_int(item_float(L, it, 0));
      if (e < 2 || e > FRACTAL_MAX_EXPONENT) {
        diag_warning(it->vloc[0],
                     "the exponent of mandel and julia is 2 to %d: 2 used",
                     FRACTAL_MAX_EXPONENT);
        e = 2;
      }
      p->u.fractal.exponent = e;
    }
    return true;
  case K_COORDS:
    if (needs_kind(it, p, p->kind == PAT_FACETS, "facets"))
      p->u.facets.coords = item_float(L, it, 0);
    return true;
  case K_SIZE:
    if (needs_kind(it, p, p->kind == PAT_FACETS, "facets"))
      p->u.facets.size = item_float(L, it, 0);
    return true;
  }
  if (eval_transform_item(L, it, &t)) {
    warp_add_transform(L->mem, p, &t);
    return true;
  }
  return false;
}

/* ---- Maps ---------------------------------------------------------------- */

static map_kind map_kind_of(int kw) {
  switch (kw) {
  case K_PIGMENT_MAP: return MAP_PIGMENT;
  case K_NORMAL_MAP: return MAP_NORMAL;
  case K_TEXTURE_MAP: return MAP_TEXTURE;
  case K_SLOPE_MAP: return MAP_SLOPE;
  default: return MAP_COLOUR;
  }
}

static value_kind map_value_kind(map_kind k) {
  switch (k) {
  case MAP_PIGMENT: return VAL_PIGMENT_MAP;
  case MAP_NORMAL: return VAL_NORMAL_MAP;
  case MAP_TEXTURE: return VAL_TEXTURE_MAP;
  case MAP_SLOPE: return VAL_SLOPE_MAP;
  default: return VAL_COLOUR_MAP;
  }
}

static const tnormal *default_normal(lang *L) {
  return state(L)->default_normal;
}

/* One entry's payload. */
static void map_entry_value(lang *L, map_kind kind, ast *e, map_entry *out) {
  switch (kind) {
  case MAP_COLOUR: break; /* colour maps are read by colour_map_entries */
  case MAP_PIGMENT:
    out->u.pigment = eval_keep_pigment(L, evtex_pigment(L, e, NULL));
    break;
  case MAP_NORMAL: out->u.normal = evtex_normal(L, e, default_normal(L)); break;
  case MAP_TEXTURE:
    out->u.texture =
        evtex_keep_texture(L, evtex_texture_items(L, e->kids, e->loc));
    break;
  case MAP_SLOPE: {
    vec3 v = item_vec3(L, e, 1);
    out->u.slope.height = v.x, out->u.slope.slope = v.y;
    break;
  }
  }
}

/* A colour map's entries: [V COLOUR], or the old [V1, V2 C1 C2]
 * (two entries); then POV-Ray's removal of repeated entries. */
static uint32_t colour_map_entries(lang *L, ast *node, map_entry *e) {
  uint32_t n = 0;
  for (ast *k = node->kids; k; k = k->next) {
    if (n + 2 > MAP_MAX_ENTRIES) {
      diag_error(k->loc, "a map has at most %d entries", MAP_MAX_ENTRIES);
      break;
    }
    ast *c = k->kids;
    e[n].value = (float)item_float(L, k, 0);
    if (c->next) { /* [V1, V2 C1 C2] */
      e[n + 1].value =
          (float)expr_get_float(L, &c->v[0], c->vloc[0], "the second value");
      e[n].u.colour = expr_get_colour(L, &c->next->v[0], c->next->vloc[0],
                                      "a color_map entry");
      e[n + 1].u.colour = expr_get_colour(
          L, &c->next->next->v[0], c->next->next->vloc[0], "a color_map entry");
      n += 2;
    } else {
      e[n++].u.colour =
          expr_get_colour(L, &c->v[0], c->vloc[0], "a color_map entry");
    }
  }
  uint32_t m = 0;
  for (uint32_t i = 0; i < n; i++) {
    if (m && memcmp(&e[m - 1], &e[i], sizeof *e) == 0) continue;
    e[m++] = e[i];
  }
  return m;
}

/* KIND_map { ID } or { [V ENTRY]... } */
static const blend_map *eval_map(lang *L, ast *node) {
  map_kind kind = map_kind_of(node->kind);
  if (node->n) { /* an identifier */
    const value *v = &node->v[0];
    if (v->kind != map_value_kind(kind)) {
      diag_error(node->vloc[0], "%s needs a %s identifier, not a %s",
                 lex_token_name(node->kind), lex_keyword_name(node->kind),
                 value_kind_name((value_kind)v->kind));
      return NULL;
    }
    return v->u.map;
  }
  map_entry *e = ARENA_ARRAY(L->mem, map_entry, MAP_MAX_ENTRIES);
  uint32_t n = 0;
  bool unweighted = false;
  if (kind == MAP_COLOUR) {
    n = colour_map_entries(L, node, e);
  } else {
    for (ast *k = node->kids; k; k = k->next) {
      if (n == MAP_MAX_ENTRIES) {
        diag_error(k->loc, "a map has at most %d entries", MAP_MAX_ENTRIES);
        break;
      }
      /* an average's entry without a weight weighs 1 (POV-Ray's) */
      e[n].value = k->n ? (float)item_float(L, k, 0) : 1.0f;
      if (!k->n) unweighted = true;
      map_entry_value(L, kind, k, &e[n]);
      n++;
    }
  }
  if (n == 0) {
    diag_error(node->loc, "%s needs at least one entry",
               lex_token_name(node->kind));
    return NULL;
  }
  blend_map *m = ARENA_NEW(L->mem, blend_map);
  m->kind = kind, m->n = n, m->e = e;
  m->unweighted = unweighted;
  return m;
}

/* A map whose entries left out their values serves only average. */
static void check_weights(const blend_map *m, bool average, srcloc at) {
  if (m && m->unweighted && !average)
    diag_error(at, "map entries need a value (only average's may leave "
                   "it out)");
}

value evtex_map_value(lang *L, ast *node) {
  value v = {.kind = VAL_NONE};
  const blend_map *m = eval_map(L, node);
  if (!m) return v;
  v.kind = map_value_kind(m->kind);
  v.u.map = m;
  return v;
}

/* A list pattern's items (checker A B, hexagon A B C...) as a map with
 * values 0, 1, 2...; missing items come from the default map (colours)
 * or are the default pigment, normal or texture.  A normal without items
 * has no map (it bends by the pattern's slope instead). */
static const blend_map *list_map(lang *L, ast *node, ast *items,
                                 pattern_kind pk, block_kind in) {
  int count = pk == PAT_OBJECT ? 2 : pattern_list_size(pk);
  int given = 0;
  for (ast *k = items; k; k = k->next) given++;
  if (in == IN_NORMAL && given == 0) return NULL;
  map_kind kind = in == IN_NORMAL                     ? MAP_NORMAL
                  : in == IN_TEXTURE                  ? MAP_TEXTURE
                  : items && items->kind == K_PIGMENT ? MAP_PIGMENT
                                                      : MAP_COLOUR;
  if (given > count)
    diag_error(node->loc, "%s takes at most %d items, not %d",
               lex_token_name(node->kind), count, given);
  map_entry *e = ARENA_ARRAY(L->mem, map_entry, (size_t)count);
  const blend_map *def = map_default(pk);
  int i = 0;
  for (ast *k = items; k && i < count; k = k->next, i++) {
    e[i].value = (float)i;
    if (kind == MAP_NORMAL) {
      e[i].u.normal = evtex_normal(L, k, default_normal(L));
    } else if (kind == MAP_TEXTURE) {
      e[i].u.texture = evtex_keep_texture(L, evtex_texture(L, k));
    } else if ((k->kind == K_PIGMENT) != (kind == MAP_PIGMENT)) {
      diag_error(k->loc, "a list of %s cannot mix colors and pigments",
                 lex_token_name(node->kind));
    } else if (kind == MAP_PIGMENT) {
      e[i].u.pigment = eval_keep_pigment(L, evtex_pigment(L, k, NULL));
    } else {
      e[i].u.colour = expr_get_colour(L, &k->v[0], k->vloc[0], "a color");
    }
  }
  for (; i < count; i++) {
    e[i].value = (float)i;
    if (kind == MAP_COLOUR)
      e[i].u.colour = def->e[i].u.colour;
    else if (kind == MAP_PIGMENT)
      e[i].u.pigment = eval_keep_pigment(L, L->default_pigment);
    else if (kind == MAP_NORMAL)
      e[i].u.normal = default_normal(L);
    else
      e[i].u.texture =
          evtex_keep_texture(L, evtex_texture_items(L, NULL, node->loc));
  }
  blend_map *m = ARENA_NEW(L->mem, blend_map);
  m->kind = kind, m->n = (uint32_t)count, m->e = e;
  return m;
}

/* ---- Images ------------------------------------------------------------ */

static bool readable(const char *path) {
  return access(path, R_OK) == 0;
}

/* An image file is looked for where an include file would be: the scene's
 * folder, each +L path, the installed include folder. */
char *evtex_find_file(lang *L, const char *name) {
  if (name[0] == '/') return readable(name) ? xstrdup(name) : NULL;
  const char *dirs[66];
  int n = 0;
  dirs[n++] = L->src.scene_dir ? L->src.scene_dir : ".";
  for (int i = 0; i < L->opt->n_include_paths && n < 64; i++)
    dirs[n++] = L->opt->include_paths[i];
  if (L->opt->install_include_dir) dirs[n++] = L->opt->install_include_dir;
  for (int i = 0; i < n; i++) {
    size_t len = strlen(dirs[i]) + strlen(name) + 2;
    char *path = xmalloc(len);
    snprintf(path, len, "%s/%s", dirs[i], name);
    if (readable(path)) return path;
    free(path);
  }
  return NULL;
}

static const image_data *load_image(lang *L, const value *name, srcloc at,
                                    int mode, double gamma) {
  if (L->opt->no_file_access) {
    diag_error(at, "reading image files is turned off");
    return NULL;
  }
  const vstring *s = expr_get_string(L, name, at, "the image file's name");
  char *path = evtex_find_file(L, s->s);
  if (!path) {
    diag_error(at, "cannot find the image file '%s'", s->s);
    return NULL;
  }
  evtex_state *st = state(L);
  for (int i = 0; i < st->n_images; i++) {
    image_entry *e = &st->images[i];
    if (e->mode == mode && e->gamma == gamma && strcmp(e->path, path) == 0) {
      free(path);
      return e->data;
    }
  }
  char err[512];
  image_data *d = image_data_read(path, L->mem, err, sizeof err);
  if (!d) {
    diag_error(at, "%s", err);
    free(path);
    return NULL;
  }
  if (st->n_images == st->cap_images) {
    st->cap_images = st->cap_images ? 2 * st->cap_images : 8;
    st->images = xrealloc(st->images, sizeof *st->images * st->cap_images);
  }
  st->images[st->n_images++] = (image_entry){path, mode, gamma, d};
  return d;
}

/* filter I, F / transmit I, T on a palette image: the map's own copy of
 * the palette is changed. */
static void palette_item(lang *L, image_map *m, ast *k, rgbft **pal) {
  if (!m->data->indexed) {
    diag_error(k->loc, "%s with an index needs a palette image",
               lex_token_name(k->kind));
    return;
  }
  int reg = (int)(item_float(L, k, 0) + 0.01);
  if (reg < 0 || reg >= m->data->n_palette) {
    diag_error(k->vloc[0], "palette index %d out of range (0 to %d)", reg,
               m->data->n_palette - 1);
    return;
  }
  if (!*pal) {
    *pal = ARENA_ARRAY(L->mem, rgbft, 256);
    memcpy(*pal, m->data->palette, sizeof(rgbft) * 256);
  }
  double v = item_float(L, k, 1);
  if (k->kind == K_FILTER)
    (*pal)[reg].f = v;
  else
    (*pal)[reg].t = v;
}

/* filter all F / transmit all T */
static void all_item(lang *L, image_map *m, ast *k, rgbft **pal) {
  double v = item_float(L, k, 0);
  if (k->kind == K_FILTER)
    m->all_filter = v;
  else
    m->all_transmit = v;
  if (!m->data->indexed) return;
  if (!*pal) {
    *pal = ARENA_ARRAY(L->mem, rgbft, 256);
    memcpy(*pal, m->data->palette, sizeof(rgbft) * 256);
  }
  for (int i = 0; i < 256; i++) {
    if (k->kind == K_FILTER)
      (*pal)[i].f = v;
    else
      (*pal)[i].t = v;
  }
}

/* The gamma a block gives its file (gamma G or gamma srgb), or 0. */
static double block_gamma(lang *L, ast *it) {
  for (ast *k = it->kids; k; k = k->next) {
    if (k->kind == K_SRGB) return -1;
    if (k->kind == K_GAMMA) {
      double g = item_float(L, k, 0);
      if (g <= 0) {
        diag_error(k->vloc[0], "gamma must be positive, not %g", g);
        return 0;
      }
      return g;
    }
  }
  return 0;
}

static void image_item(lang *L, image_map *m, ast *k, bool strict,
                       double *bump_size, rgbft **pal) {
  switch (k->kind) {
  case K_ONCE: m->once = true; return;
  case K_INTERPOLATE: {
    int i = value_to_int(item_float(L, k, 0));
    if (strict && i != IMAGE_INTERP_BILINEAR && i != IMAGE_INTERP_BICUBIC &&
        i != IMAGE_INTERP_NORMALIZED)
      diag_error(k->vloc[0], "interpolate is 2, 3 or 4, not %d", i);
    else
      m->interpolate = i;
    return;
  }
  case K_MAP_TYPE: {
    int t = value_to_int(item_float(L, k, 0));
    if (strict && t != IMAGE_MAP_PLANAR && t != IMAGE_MAP_SPHERICAL &&
        t != IMAGE_MAP_CYLINDRICAL && t != IMAGE_MAP_TORUS)
      diag_error(k->vloc[0], "map_type is 0, 1, 2 or 5, not %d", t);
    else
      m->map_type = t;
    return;
  }
  case K_USE_COLOR: m->use = IMAGE_USE_COLOUR; return;
  case K_USE_INDEX: m->use = IMAGE_USE_INDEX; return;
  case K_USE_ALPHA: m->use = IMAGE_USE_ALPHA; return;
  case K_REPEAT: {
    vec3 r = item_vec3(L, k, 0);
    if (r.x <= 0 || r.y <= 0) {
      diag_error(k->vloc[0], "an image's repeat must be positive");
      return;
    }
    m->width = m->data->width * r.x;
    m->height = m->data->height * r.y;
    return;
  }
  case K_OFFSET: {
    vec3 o = item_vec3(L, k, 0);
    m->offset_u = o.x * -m->data->width;
    m->offset_v = o.y * -m->data->height;
    return;
  }
  case K_GAMMA:
  case K_SRGB:
  case K_PREMULTIPLIED: return; /* read by block_gamma; alpha is straight */
  case K_BUMP_SIZE:
    if (bump_size) {
      *bump_size = item_float(L, k, 0);
      return;
    }
    break;
  case K_FILTER:
  case K_TRANSMIT:
    if (!strict) break;
    if (k->n == 1)
      all_item(L, m, k, pal);
    else
      palette_item(L, m, k, pal);
    return;
  }
  eval_misplaced(k, "this image");
}

/* image_map { }, bump_map { }, image_pattern { }, material_map { }: the
 * file and its options. */
static const image_map *image_block(lang *L, ast *it, bool bump,
                                    double *bump_size) {
  bool colour = it->kind == K_IMAGE_MAP || it->kind == K_MATERIAL_MAP;
  double gamma = block_gamma(L, it);
  const image_data *d = load_image(L, &it->v[0], it->vloc[0],
                                   colour ? IMG_COLOUR : IMG_RAW, gamma);
  if (!d) return NULL;
  image_map *m = ARENA_NEW(L->mem, image_map);
  image_map_init(m, d);
  if (bump) m->use = IMAGE_USE_COLOUR;
  rgbft *pal = NULL;
  for (ast *k = it->kids; k; k = k->next) {
    if (k->kind == K_TEXTURE) continue; /* material_map's textures */
    if (k->kind == K_USE_INDEX && it->kind == K_IMAGE_PATTERN) {
      /* POV-Ray reads it and goes on with the pixels' grey */
      diag_warning(k->loc, "use_index has no effect in image_pattern "
                           "(it reads the grey, or use_alpha the alpha)");
      continue;
    }
    image_item(L, m, k, it->kind == K_IMAGE_MAP, bump_size, &pal);
  }
  m->palette = pal;
  return m;
}

/* ---- Pigments ------------------------------------------------------------ */

/* The pigment block's pattern and map decisions (POV-Ray's checks). */
static bool map_allowed(ast *it, const pigment *p, const pattern *pat) {
  if (p->kind == PIGMENT_SOLID || p->kind == PIGMENT_IMAGE ||
      (pattern_is_discrete(pat->kind) && it->kind == K_COLOR_MAP) ||
      (pattern_is_discrete(pat->kind) && it->kind == K_PIGMENT_MAP)) {
    diag_error(it->loc, "%s cannot be used with %s", lex_token_name(it->kind),
               p->kind == PIGMENT_SOLID   ? "a plain color"
               : p->kind == PIGMENT_IMAGE ? "an image_map"
                                          : pattern_kind_names[pat->kind]);
    return false;
  }
  if (p->kind == PIGMENT_AVERAGE && it->kind == K_COLOR_MAP) {
    diag_error(it->loc, "average needs a pigment_map, not a color_map");
    return false;
  }
  return true;
}

static void pigment_pattern_node(lang *L, pigment *p, pattern *pat, ast *it) {
  pattern_type(L, pat, it);
  p->kind = pat->kind == PAT_IMAGE     ? PIGMENT_IMAGE
            : pat->kind == PAT_AVERAGE ? PIGMENT_AVERAGE
                                       : PIGMENT_PATTERN;
  /* a continuous pattern given over a pigment identifier keeps its
   * colour or pigment map, as in POV-Ray; lists and images bring their
   * own */
  if (pattern_is_discrete(pat->kind) || pat->kind == PAT_IMAGE) p->map = NULL;
  if (pattern_normal_only(pat->kind))
    diag_error(it->loc, "%s can be used only in a normal",
               lex_token_name(it->kind));
  switch (pat->kind) {
  case PAT_IMAGE: pat->u.image = image_block(L, it, false, NULL); break;
  case PAT_PIGMENT_PATTERN:
    pat->u.pigment = eval_keep_pigment(L, evtex_pigment(L, it, NULL));
    break;
  case PAT_OBJECT:
    pat->u.object = eval_object_value(L, it->kids).u.obj;
    p->map = list_map(L, it, it->kids->next, PAT_OBJECT, IN_PIGMENT);
    break;
  default:
    if (pattern_list_size(pat->kind))
      p->map = list_map(L, it, it->kids, pat->kind, IN_PIGMENT);
    break;
  }
  if (pat->kind == PAT_IMAGE && !pat->u.image) p->kind = PIGMENT_SOLID;
}

static void pigment_item(lang *L, pigment *p, pattern *pat, ast *it) {
  switch (it->kind) {
  case AST_IDENT:
    if (it->v[0].kind != VAL_PIGMENT) break; /* transform T: below */
    *p = *it->v[0].u.pig;
    *pat = p->pat ? *p->pat : *pat;
    return;
  case AST_COLOUR:
    p->kind = PIGMENT_SOLID;
    p->colour = expr_get_colour(L, &it->v[0], it->vloc[0], "a pigment");
    return;
  case K_UV_MAPPING: {
    map_entry *e = ARENA_NEW(L->mem, map_entry);
    e->u.pigment = eval_keep_pigment(L, evtex_pigment(L, it, NULL));
    blend_map *m = ARENA_NEW(L->mem, blend_map);
    m->kind = MAP_PIGMENT, m->n = 1, m->e = e;
    p->kind = PIGMENT_UV;
    p->map = m;
    return;
  }
  case K_COLOR_MAP:
  case K_PIGMENT_MAP:
    if (map_allowed(it, p, pat)) {
      const blend_map *m = eval_map(L, it);
      if (m) p->map = m;
    }
    return;
  }
  if (is_pattern_node(it)) {
    pigment_pattern_node(L, p, pat, it);
    return;
  }
  if (!pattern_mod(L, pat, it)) eval_misplaced(it, "a pigment");
}

const pigment *evtex_pigment(lang *L, ast *node, const pigment *base) {
  pigment *p = ARENA_NEW(&L->ast_mem, pigment);
  *p = base ? *base : *L->default_pigment;
  /* the pattern is built in the statement's memory and kept only if the
     pigment has one: a scene of a million plain pigments keeps none */
  pattern *pat = ARENA_NEW(&L->ast_mem, pattern);
  if (p->pat) *pat = *p->pat;
  for (ast *it = node->kids; it; it = it->next) pigment_item(L, p, pat, it);
  if (p->kind == PIGMENT_SOLID) {
    p->pat = NULL;
    p->map = NULL;
  } else if (p->kind != PIGMENT_UV) {
    p->pat = arena_dup(L->mem, pat, sizeof *pat);
  }
  if (p->kind == PIGMENT_AVERAGE && (!p->map || p->map->kind != MAP_PIGMENT)) {
    diag_error(node->loc, "average needs a pigment_map");
    p->kind = PIGMENT_SOLID;
  }
  check_weights(p->map, p->kind == PIGMENT_AVERAGE, node->loc);
  return p;
}

/* ---- Normals ------------------------------------------------------------- */

static void normal_pattern_node(lang *L, tnormal *n, pattern *pat, ast *it) {
  pattern_type(L, pat, it);
  n->map = NULL;
  n->uv = false;
  if (pat->kind == PAT_IMAGE) {
    pat->u.image = image_block(L, it, true, &n->amount);
  } else if (pat->kind == PAT_PIGMENT_PATTERN) {
    pat->u.pigment = eval_keep_pigment(L, evtex_pigment(L, it, NULL));
  } else if (pat->kind == PAT_OBJECT) {
    pat->u.object = eval_object_value(L, it->kids).u.obj;
    n->map = list_map(L, it, it->kids->next, PAT_OBJECT, IN_NORMAL);
  } else if (pattern_list_size(pat->kind)) {
    n->map = list_map(L, it, it->kids, pat->kind, IN_NORMAL);
  }
  if (pattern_is_discrete(pat->kind)) n->delta = NORMAL_DELTA_DEFAULT;
}

static void normal_item(lang *L, tnormal *n, pattern *pat, ast *it) {
  switch (it->kind) {
  case AST_IDENT:
    if (it->v[0].kind != VAL_NORMAL) break; /* transform T: below */
    *n = *it->v[0].u.nor;
    *pat = n->pat ? *n->pat : *pat;
    return;
  case K_UV_MAPPING: {
    map_entry *e = ARENA_NEW(L->mem, map_entry);
    e->u.normal = evtex_normal(L, it, default_normal(L));
    blend_map *m = ARENA_NEW(L->mem, blend_map);
    m->kind = MAP_NORMAL, m->n = 1, m->e = e;
    n->uv = true;
    n->map = m;
    return;
  }
  case K_BUMP_SIZE: n->amount = item_float(L, it, 0); return;
  case K_ACCURACY: n->delta = item_float(L, it, 0); return;
  case K_NO_BUMP_SCALE:
    n->no_bump_scale = expr_truth(item_float(L, it, 0));
    return;
  case K_NORMAL_MAP:
  case K_SLOPE_MAP:
    if (pattern_is_discrete(pat->kind) || pat->kind == PAT_IMAGE) {
      diag_error(it->loc, "%s cannot be used with %s", lex_token_name(it->kind),
                 pattern_kind_names[pat->kind]);
      return;
    }
    n->map = eval_map(L, it);
    return;
  }
  if (is_pattern_node(it)) {
    normal_pattern_node(L, n, pat, it);
    return;
  }
  if (!pattern_mod(L, pat, it)) eval_misplaced(it, "a normal");
}

const tnormal *evtex_normal(lang *L, ast *node, const tnormal *base) {
  tnormal *n = ARENA_NEW(L->mem, tnormal);
  if (base) {
    *n = *base;
  } else {
    n->amount = NORMAL_AMOUNT_DEFAULT;
    n->delta = NORMAL_DELTA_DEFAULT;
  }
  pattern *pat = pattern_copy(L, n->pat);
  for (ast *it = node->kids; it; it = it->next) normal_item(L, n, pat, it);
  n->pat = pat;
  /* a normal without a pattern bends nothing, but passes its bump_size
   * and accuracy on (#default { normal { bump_size 1.5 } }) */
  if (pat->kind == PAT_AVERAGE && (!n->map || n->map->kind != MAP_NORMAL)) {
    diag_error(node->loc, "average needs a normal_map");
    n->map = NULL;
    pat->kind = PAT_NONE;
  }
  check_weights(n->map, pat->kind == PAT_AVERAGE, node->loc);
  return n;
}

value evtex_normal_value(lang *L, ast *node) {
  value v = {.kind = VAL_NORMAL};
  v.u.nor = evtex_normal(L, node, default_normal(L));
  return v;
}

/* ---- Textures ------------------------------------------------------------ */

static texture *layer_new(lang *L) {
  texture *t = ARENA_NEW(&L->ast_mem, texture);
  t->pigment = L->default_pigment;
  t->finish = L->default_finish;
  t->normal = default_normal(L);
  return t;
}

static texture *copy_layers(lang *L, const texture *src) {
  if (!src) return NULL;
  texture *t = arena_dup(&L->ast_mem, src, sizeof *t);
  t->next = copy_layers(L, src->next);
  return t;
}

/* Transformations of a whole texture move every layer's pattern space. */
static void move_layers(lang *L, texture *t, const xform *x) {
  for (; t; t = t->next) {
    xform *p = ARENA_NEW(&L->ast_mem, xform);
    if (t->pattern)
      *p = *t->pattern;
    else
      xform_identity(p);
    xform_then(p, x);
    t->pattern = p;
  }
}

/* texture { } on top of layers: the new layers go on top (POV-Ray's
 * Link_Textures). */
static texture *link_layers(texture *below, texture *top) {
  if (!top) return below;
  texture *last = top;
  while (last->next) last = last->next;
  last->next = below;
  return top;
}

static bool is_patterned_item(const ast *it) {
  return is_pattern_node(it) || it->kind == K_TILES ||
         it->kind == K_MATERIAL_MAP || it->kind == K_UV_MAPPING;
}

/* A pattern with one more transformation, the last declared. */
static const pattern *pattern_then(lang *L, const pattern *p, const xform *x) {
  pattern *q = arena_dup(L->mem, p, sizeof *q);
  warp_add_transform(L->mem, q, x);
  return q;
}

static const pigment *pigment_then(lang *L, const pigment *p, const xform *x) {
  if (!p || !p->pat) return p;
  pigment *q = arena_dup(L->mem, p, sizeof *q);
  q->pat = pattern_then(L, p->pat, x);
  return q;
}

static const tnormal *normal_then(lang *L, const tnormal *n, const xform *x) {
  if (!n || !n->pat || n->pat->kind == PAT_NONE) return n;
  tnormal *q = arena_dup(L->mem, n, sizeof *q);
  q->pat = pattern_then(L, n->pat, x);
  return q;
}

/* A texture's transformations in POV-Ray belong to its pigment and normal
 * (it transforms them when the texture is transformed), so a pigment or
 * normal given to the texture afterwards is not under them, and the
 * transformations of a pigment or normal block that changes the
 * texture's come after them.  Here they are the layer's pattern space,
 * which applies before the pigment's and normal's own: a new pigment or
 * normal gets their inverse as its last transformation, and a block is
 * read between them and their inverse.  Returns them (and their inverse
 * in *undo), or NULL when there are none. */
static const xform *layer_space(const texture *t, xform *undo) {
  const xform *x = t->pattern;
  if (!x || xform_is_identity(x)) return NULL;
  *undo = (xform){x->inv, x->fwd};
  return x;
}

static const pigment *texture_pigment(lang *L, const texture *t, ast *it) {
  xform undo;
  const xform *x = layer_space(t, &undo);
  if (it->kind == AST_IDENT)
    return x ? pigment_then(L, it->v[0].u.pig, &undo) : it->v[0].u.pig;
  if (!x) return evtex_pigment(L, it, t->pigment);
  const pigment *base = pigment_then(L, t->pigment, x);
  return pigment_then(L, evtex_pigment(L, it, base), &undo);
}

static const tnormal *texture_normal(lang *L, const texture *t, ast *it) {
  xform undo;
  const xform *x = layer_space(t, &undo);
  if (it->kind == AST_IDENT)
    return x ? normal_then(L, it->v[0].u.nor, &undo) : it->v[0].u.nor;
  if (!x) return evtex_normal(L, it, t->normal);
  const tnormal *base = normal_then(L, t->normal, x);
  return normal_then(L, evtex_normal(L, it, base), &undo);
}

/* The items of a plain texture: identifiers of its parts, its blocks and
 * transformations. */
static void plain_item(lang *L, texture **tp, ast *it) {
  texture *t = *tp;
  xform x;
  switch (it->kind) {
  case AST_IDENT:
    switch (it->v[0].kind) {
    case VAL_TEXTURE: *tp = copy_layers(L, it->v[0].u.tex); return;
    case VAL_PIGMENT: t->pigment = texture_pigment(L, t, it); return;
    case VAL_NORMAL: t->normal = texture_normal(L, t, it); return;
    case VAL_FINISH: t->finish = it->v[0].u.fin; return;
    }
    break;
  case K_PIGMENT: t->pigment = texture_pigment(L, t, it); return;
  case K_NORMAL: t->normal = texture_normal(L, t, it); return;
  case K_FINISH: t->finish = eval_finish_block(L, it, t->finish); return;
  case K_NO_BUMP_SCALE:
    if (t->normal) {
      tnormal *n = arena_dup(L->mem, t->normal, sizeof *n);
      n->no_bump_scale = expr_truth(item_float(L, it, 0));
      t->normal = n;
    }
    return;
  }
  if (eval_transform_item(L, it, &x)) {
    move_layers(L, t, &x);
    return;
  }
  eval_misplaced(it, "a texture");
}

/* tiles { texture {A} ... tile2 texture {B} ... }: a checker of the two,
 * the first tile at value 1 (POV-Ray keeps that order from its old
 * tiles). */
static void tiles(lang *L, texture *t, pattern *pat, ast *it) {
  pattern_type(L, pat, &(ast){.kind = K_CHECKER, .loc = it->loc});
  texture *tile[2] = {NULL, NULL};
  int which = 1;
  for (ast *k = it->kids; k; k = k->next) {
    if (k->kind == K_TILE2) {
      which = 0;
      continue;
    }
    tile[which] = link_layers(tile[which], evtex_texture(L, k));
  }
  if (!tile[1]) diag_error(it->loc, "tiles needs a first texture");
  map_entry *e = ARENA_ARRAY(L->mem, map_entry, 2);
  for (int i = 0; i < 2; i++) {
    e[i].value = (float)i;
    e[i].u.texture = evtex_keep_texture(L, tile[i] ? tile[i] : layer_new(L));
  }
  blend_map *m = ARENA_NEW(L->mem, blend_map);
  m->kind = MAP_TEXTURE, m->n = 2, m->e = e;
  t->map = m;
}

/* material_map { IMAGE ... texture {} texture {} ... } */
static void material_map(lang *L, texture *t, pattern *pat, ast *it) {
  pattern_type(L, pat, &(ast){.kind = K_IMAGE_MAP, .loc = it->loc});
  pat->u.image = image_block(L, it, false, NULL);
  uint32_t n = 0;
  for (ast *k = it->kids; k; k = k->next) n += k->kind == K_TEXTURE;
  const texture **m = ARENA_ARRAY(L->mem, const texture *, n ? n : 1);
  n = 0;
  for (ast *k = it->kids; k; k = k->next)
    if (k->kind == K_TEXTURE)
      m[n++] = evtex_keep_texture(L, evtex_texture(L, k));
  if (!n) diag_error(it->loc, "material_map needs at least one texture");
  t->materials = (const texture *const *)m;
  t->n_materials = n;
  t->kind = TEXTURE_MATERIAL;
}

/* uv_mapping: the rest of the block is a texture seen at (u, v, 0). */
static void uv_texture(lang *L, texture *t, ast *it) {
  map_entry *e = ARENA_NEW(L->mem, map_entry);
  e->u.texture =
      evtex_keep_texture(L, evtex_texture_items(L, it->next, it->loc));
  blend_map *m = ARENA_NEW(L->mem, blend_map);
  m->kind = MAP_TEXTURE, m->n = 1, m->e = e;
  t->kind = TEXTURE_UV;
  t->map = m;
}

/* A patterned texture: PATTERN [list] texture_map, tiles, material_map or
 * uv_mapping, with the pattern's modifiers. */
static texture *patterned(lang *L, ast *items, srcloc at) {
  texture *t = ARENA_NEW(&L->ast_mem, texture);
  t->kind = TEXTURE_MAP;
  pattern *pat = pattern_copy(L, NULL);
  for (ast *it = items; it; it = it->next) {
    if (it->kind == K_UV_MAPPING) {
      uv_texture(L, t, it);
      return t;
    }
    if (it->kind == K_TILES) {
      tiles(L, t, pat, it);
    } else if (it->kind == K_MATERIAL_MAP) {
      material_map(L, t, pat, it);
    } else if (is_pattern_node(it)) {
      pattern_type(L, pat, it);
      t->kind = pat->kind == PAT_AVERAGE ? TEXTURE_AVERAGE : TEXTURE_MAP;
      t->map = NULL;
      if (pattern_list_size(pat->kind))
        t->map = list_map(L, it, it->kids, pat->kind, IN_TEXTURE);
      if (pattern_normal_only(pat->kind) || pat->kind == PAT_IMAGE)
        diag_error(it->loc, "%s cannot pattern a texture",
                   lex_token_name(it->kind));
    } else if (it->kind == K_TEXTURE_MAP) {
      if (pattern_is_discrete(pat->kind))
        diag_error(it->loc, "texture_map cannot be used with %s",
                   pattern_kind_names[pat->kind]);
      else
        t->map = eval_map(L, it);
    } else if (!pattern_mod(L, pat, it)) {
      eval_misplaced(it, "a patterned texture");
    }
  }
  t->pat = pat;
  check_weights(t->map, t->kind == TEXTURE_AVERAGE, at);
  if (t->kind != TEXTURE_MATERIAL && !t->map) {
    diag_error(at, "a patterned texture needs a texture_map");
    return layer_new(L);
  }
  return t;
}

texture *evtex_texture_items(lang *L, ast *items, srcloc at) {
  bool pattern_seen = false;
  for (ast *it = items; it; it = it->next)
    if (is_patterned_item(it)) pattern_seen = true;
  ast *first = items;
  bool from_id =
      first && first->kind == AST_IDENT && first->v[0].kind == VAL_TEXTURE;
  if (pattern_seen && !from_id) return patterned(L, items, at);
  texture *t = layer_new(L);
  for (ast *it = items; it; it = it->next) {
    if (t->kind != TEXTURE_PLAIN) { /* from a patterned texture's name */
      xform x;
      if (eval_transform_item(L, it, &x))
        move_layers(L, t, &x);
      else
        eval_misplaced(it, "a patterned texture taken by name");
      continue;
    }
    if (is_patterned_item(it)) {
      diag_error(it->loc, "%s cannot follow a texture identifier",
                 lex_token_name(it->kind));
      continue;
    }
    plain_item(L, &t, it);
  }
  return t;
}

texture *evtex_texture(lang *L, ast *node) {
  return evtex_texture_items(L, node->kids, node->loc);
}

texture *evtex_keep_texture(lang *L, const texture *t) {
  return eval_keep_texture(L, t);
}

bool evtex_can_layer(const texture *below, const texture *top, srcloc at) {
  if (!below || !top) return true;
  if (top->kind != TEXTURE_PLAIN) {
    diag_error(at, "cannot layer a patterned texture over another");
    return false;
  }
  for (const texture *l = below; l; l = l->next)
    if (l->kind != TEXTURE_PLAIN) {
      diag_error(at, "cannot layer over a patterned texture");
      return false;
    }
  return true;
}

value evtex_layer_value(lang *L, value below, value top, srcloc at) {
  /* the source calls this only after a texture { } block */
  assert(below.kind == VAL_TEXTURE && top.kind == VAL_TEXTURE);
  if (!evtex_can_layer(below.u.tex, top.u.tex, at)) return below;
  below.u.tex =
      eval_keep_texture(L, link_layers(below.u.tex, copy_layers(L, top.u.tex)));
  return below;
}

/* ---- Materials and object modifiers -------------------------------------- */

static material *eval_material(lang *L, ast *node) {
  material *m = ARENA_NEW(L->mem, material);
  texture *tex = NULL, *itex = NULL;
  for (ast *it = node->kids; it; it = it->next) {
    xform x;
    switch (it->kind) {
    case AST_IDENT:
      tex = copy_layers(L, it->v[0].u.mat->tex);
      itex = copy_layers(L, it->v[0].u.mat->interior_tex);
      m->interior = it->v[0].u.mat->interior;
      break;
    case K_TEXTURE: {
      texture *t = evtex_texture(L, it);
      if (evtex_can_layer(tex, t, it->loc)) tex = link_layers(tex, t);
      break;
    }
    case K_INTERIOR_TEXTURE: {
      texture *t = evtex_texture(L, it);
      if (evtex_can_layer(itex, t, it->loc)) itex = link_layers(itex, t);
      break;
    }
    case K_INTERIOR:
      m->interior = eval_interior_block(L, it, m->interior);
      break;
    default:
      if (eval_transform_item(L, it, &x)) {
        move_layers(L, tex, &x);
        move_layers(L, itex, &x);
      } else {
        eval_misplaced(it, "a material");
      }
    }
  }
  m->tex = eval_keep_texture(L, tex);
  m->interior_tex = eval_keep_texture(L, itex);
  return m;
}

value evtex_material_value(lang *L, ast *node) {
  value v = {.kind = VAL_MATERIAL};
  v.u.mat = eval_material(L, node);
  return v;
}

bool evtex_object_mod(lang *L, object *o, ast *it) {
  switch (it->kind) {
  case K_MATERIAL: {
    material *m = eval_material(L, it);
    if (m->tex) o->tex = link_layers(o->tex, copy_layers(L, m->tex));
    if (m->interior_tex) {
      object_more *more = object_more_of(L->mem, o);
      more->interior_tex =
          eval_keep_texture(L, link_layers(copy_layers(L, more->interior_tex),
                                           copy_layers(L, m->interior_tex)));
    }
    if (m->interior) o->interior = (interior *)m->interior;
    return true;
  }
  case K_INTERIOR_TEXTURE: {
    object_more *more = object_more_of(L->mem, o);
    more->interior_tex =
        eval_keep_texture(L, link_layers(copy_layers(L, more->interior_tex),
                                         evtex_texture(L, it)));
    return true;
  }
  case K_UV_MAPPING: o->flags |= OBJ_UV_MAPPING; return true;
  }
  return false;
}

void evtex_default_normal(lang *L, ast *node) {
  state(L)->default_normal = evtex_normal(L, node, default_normal(L));
}

void evtex_set_default_normal(lang *L, const tnormal *n) {
  state(L)->default_normal = n;
}

const tnormal *evtex_current_default_normal(lang *L) {
  return default_normal(L);
}

/* ---- Pattern functions (reference 3.3.1.8.4) ------------------------------
 */

/* The pattern's value (with its warps and wave form) at x, y, z. */
static double pattern_fn(const void *data, const double *xyz) {
  return pattern_eval(data, v3(xyz[0], xyz[1], xyz[2]), NULL);
}

/* The pigment's colour at x, y, z, as five numbers. */
static void pigment_fn(const void *data, const double *xyz, double *out) {
  rgbft c = pigment_eval(data, v3(xyz[0], xyz[1], xyz[2]), NULL, NULL);
  out[0] = c.r, out[1] = c.g, out[2] = c.b, out[3] = c.f, out[4] = c.t;
}

static double pigment_grey_fn(const void *data, const double *xyz) {
  double c[5];
  pigment_fn(data, xyz, c);
  return 0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2];
}

value evtex_pattern_function(lang *L, ast *node, srcloc at) {
  const pigment *pg = eval_keep_pigment(L, evtex_pigment(L, node, NULL));
  value v = {.kind = VAL_FUNCTION};
  if (node->kind == K_PATTERN) {
    if (!pg->pat) {
      diag_error(node->loc, "pattern { } needs a pattern");
      pattern *p = ARENA_NEW(L->mem, pattern);
      pattern_init(p, PAT_NONE);
      v.u.fn = fn_external(L->mem, pattern_fn, p, NULL, NULL, at);
      return v;
    }
    v.u.fn = fn_external(L->mem, pattern_fn, pg->pat, NULL, NULL, at);
    return v;
  }
  v.u.fn = fn_external(L->mem, pigment_grey_fn, pg, pigment_fn, pg, at);
  return v;
}

/* ---- The end of a parse ----------------------------------------------------
 */

void evtex_finish_scene(lang *L) {
  /* the noise tables are filled here, before any render thread starts,
   * rather than by whichever thread first asks for noise */
  noise_init();
  evtex_state *st = L->tex;
  if (!st) return;
  const scene *s = L->scene;
  double working = s->assumed_gamma > 0 ? s->assumed_gamma : 1;
  for (int i = 0; i < st->n_images; i++) {
    image_entry *e = &st->images[i];
    if (e->gamma > 0) e->data->file_gamma = e->gamma;
    if (e->gamma < 0) e->data->file_gamma = 0; /* gamma srgb */
    if (e->mode == IMG_COLOUR)
      image_data_gamma(e->data, s->gamma_on, working);
    else /* decoded (if a gamma was given), not re-encoded */
      image_data_gamma(e->data, e->gamma != 0, 1.0);
    free(e->path);
  }
  free(st->images);
  free(st);
  L->tex = NULL;
}
