/* Expression evaluation: operators, colours and the built-in functions. */
#include "lang/expr.h"

#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lang/lang.h"
#include "lang/lex.h"
#include "lang/srcfile.h"
#include "lang/fn.h"
#include "lang/vspline.h"
#include "math/povrand.h"
#include "math/xform.h"
#include "texture/noise.h"
#include "parser.h"

static const double PI = 3.1415926535897932384626;

/* ---- Helpers --------------------------------------------------------- */

static int dim_of(const value *v) {
  return v->kind == VAL_FLOAT ? 1 : v->dim;
}

bool expr_truth(double f) {
  return fabs(f) >= EXPR_EPSILON;
}

value value_string(lang *L, const char *s, size_t n) {
  vstring *str = arena_alloc(L->mem, sizeof *str + n + 1);
  str->len = n;
  memcpy(str->s, s, n);
  str->s[n] = '\0';
  value v = {.kind = VAL_STRING};
  v.u.str = str;
  return v;
}

static const char *kind_name(const value *v) {
  return value_kind_name((value_kind)v->kind);
}

double expr_get_float(lang *L, const value *v, srcloc at, const char *what) {
  (void)L;
  if (v->kind == VAL_FLOAT) return v->u.v[0];
  diag_error(at, "%s must be a float, not a %s", what, kind_name(v));
  return 0;
}

vec3 expr_get_vec3(lang *L, const value *v, srcloc at, const char *what) {
  (void)L;
  if (value_is_numeric(v)) return value_to_vec3(v);
  diag_error(at, "%s must be a vector, not a %s", what, kind_name(v));
  return v3(0, 0, 0);
}

rgbft expr_get_colour(lang *L, const value *v, srcloc at, const char *what) {
  (void)L;
  if (value_is_numeric(v)) return value_to_rgbft(v);
  diag_error(at, "%s must be a color, not a %s", what, kind_name(v));
  rgbft black = {0, 0, 0, 0, 0};
  return black;
}

const vstring *expr_get_string(lang *L, const value *v, srcloc at,
                               const char *what) {
  if (v->kind == VAL_STRING) return v->u.str;
  diag_error(at, "%s must be a string, not a %s", what, kind_name(v));
  return value_string(L, "", 0).u.str;
}

/* The kind and size of the result of a binary operation: a colour if
 * either operand is one, else a vector of the larger size, else a float. */
static value promote_pair(const value *a, const value *b, double *x,
                          double *y) {
  value r = {.kind = VAL_FLOAT, .dim = 1};
  if (a->kind == VAL_COLOUR || b->kind == VAL_COLOUR) {
    r.kind = VAL_COLOUR;
    r.dim = 5;
  } else if (a->kind == VAL_VECTOR || b->kind == VAL_VECTOR) {
    r.kind = VAL_VECTOR;
    r.dim = (uint8_t)(dim_of(a) > dim_of(b) ? dim_of(a) : dim_of(b));
  }
  value_components(a, r.dim, x);
  value_components(b, r.dim, y);
  return r;
}

/* POV-Ray's comparisons: = and != with its tolerance, < and > exact,
 * <= and >= as < or =, > or = (so a value less than EXPR_EPSILON above
 * b is <= b). */
static double compare(int op, double a, double b) {
  switch (op) {
  case '<': return a < b;
  case LE: return expr_at_most(a, b);
  case '=': return fabs(a - b) < EXPR_EPSILON;
  case NE: return fabs(a - b) >= EXPR_EPSILON;
  case GE: return expr_at_most(b, a);
  case '>': return a > b;
  }
  return 0;
}

static bool is_compare(int op) {
  return op == '<' || op == LE || op == '=' || op == NE || op == GE ||
         op == '>';
}

static value compare_strings(lang *L, int op, value a, value b, srcloc at) {
  const vstring *s = expr_get_string(L, &a, at, "the left operand");
  const vstring *t = expr_get_string(L, &b, at, "the right operand");
  int c = strcmp(s->s, t->s);
  return value_float(compare(op, c, 0));
}

static const char *op_name(int op) {
  static _Thread_local char buf[4];
  switch (op) {
  case LE: return "<=";
  case GE: return ">=";
  case NE: return "!=";
  }
  buf[0] = (char)op;
  buf[1] = '\0';
  return buf;
}

/* ---- Operators ------------------------------------------------------- */

/* + - * / of one component; division by zero gives a huge value */
static double arith(int op, double x, double y) {
  switch (op) {
  case '+': return x + y;
  case '-': return x - y;
  case '*': return x * y;
  default: return y == 0 ? INFINITY : x / y;
  }
}

static bool is_arith(int op) {
  return op == '+' || op == '-' || op == '*' || op == '/';
}

/* One component of a binary operation. */
static double apply(int op, double x, double y, srcloc at) {
  switch (op) {
  case '+':
  case '-':
  case '*': return arith(op, x, y);
  case '/':
    /* POV-Ray warns and goes on with a huge value */
    if (y == 0) diag_warning(at, "division by zero");
    return arith(op, x, y);
  case '&': return expr_truth(x) && expr_truth(y);
  case '|': return expr_truth(x) || expr_truth(y);
  }
  return compare(op, x, y);
}

value expr_binary(lang *L, int op, value a, value b, srcloc at) {
  /* the common cases, two floats or two vectors of one size, without
     the promotion below (which gives the same components for them) */
  if (a.kind == VAL_FLOAT && b.kind == VAL_FLOAT) {
    value r = value_float(apply(op, a.u.v[0], b.u.v[0], at));
    /* a vector's member first: the rest of its vector goes along as it
       is, the float on the right taking part in the first component only
       (value_plain; <1, 2, 3>.y * 2 is <4, 2, 3> where a vector is read) */
    if (a.dim > 1 && is_arith(op)) {
      r.dim = a.dim;
      for (int i = 1; i < a.dim; i++) r.u.v[i] = a.u.v[i];
    }
    return r;
  }
  if (a.kind == VAL_VECTOR && b.kind == VAL_VECTOR && a.dim == b.dim) {
    value r = {.kind = VAL_VECTOR, .dim = a.dim};
    for (int i = 0; i < a.dim; i++)
      r.u.v[i] = apply(op, a.u.v[i], b.u.v[i], at);
    return r;
  }
  if (a.kind == VAL_STRING || b.kind == VAL_STRING) {
    if (is_compare(op) && a.kind == b.kind)
      return compare_strings(L, op, a, b, at);
    diag_error(at, "operator '%s' cannot take a %s and a %s", op_name(op),
               kind_name(&a), kind_name(&b));
    return value_float(0);
  }
  if (!value_is_numeric(&a) || !value_is_numeric(&b)) {
    diag_error(at, "operator '%s' cannot take a %s and a %s", op_name(op),
               kind_name(&a), kind_name(&b));
    return value_float(0);
  }
  double x[5], y[5];
  value r = promote_pair(&a, &b, x, y);
  for (int i = 0; i < r.dim; i++) r.u.v[i] = apply(op, x[i], y[i], at);
  return r;
}

value expr_unary(lang *L, int op, value a, srcloc at) {
  (void)L;
  if (!value_is_numeric(&a)) {
    diag_error(at, "operator '%c' cannot take a %s", op, kind_name(&a));
    return value_float(0);
  }
  /* a vector's member: the operator takes its first component only, the
     rest of its vector goes along (-<1, 2, 3>.y is <-2, 2, 3> where a
     vector is read) */
  int n = dim_of(&a);
  for (int i = 0; i < n; i++) {
    double v = a.u.v[i];
    a.u.v[i] = op == '-' ? -v : op == '!' ? !expr_truth(v) : v;
  }
  return a;
}

/* .x .y .z .t, .u .v, .red .green .blue .filter .transmit, .gray */
value expr_member(lang *L, value a, int member, srcloc at) {
  (void)L;
  if (!value_is_numeric(&a) || a.kind == VAL_FLOAT) {
    diag_error(at, "'.%s' needs a vector or color, not a %s",
               lex_keyword_name(member), kind_name(&a));
    return value_float(0);
  }
  int index;
  switch (member) {
  case K_X:
  case K_U:
  case K_RED: index = 0; break;
  case K_Y:
  case K_V:
  case K_GREEN: index = 1; break;
  case K_Z:
  case K_BLUE: index = 2; break;
  case K_T:
  case K_FILTER: index = 3; break;
  case K_TRANSMIT: index = 4; break;
  case K_GRAY: {
    /* POV-Ray's grey value of a colour */
    double c[3];
    value_components(&a, 3, c);
    return value_float(0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2]);
  }
  default: index = 0; break;
  }
  if (index >= a.dim) {
    diag_error(at, "a %d-component %s has no '.%s'", a.dim, kind_name(&a),
               lex_keyword_name(member));
    return value_float(0);
  }
  if (a.kind != VAL_VECTOR) return value_float(a.u.v[index]);
  /* the float, with the vector it came from (value_plain) */
  value r = a;
  r.kind = VAL_FLOAT;
  r.u.v[0] = a.u.v[index];
  return r;
}

value expr_pack(lang *L, srcloc at, int n, const value *comps) {
  double c[5];
  for (int i = 0; i < n; i++)
    c[i] = expr_get_float(L, &comps[i], at, "a vector component");
  return value_vector(n, c);
}

value expr_select(lang *L, value cond, value a, value b, srcloc at) {
  double c = expr_get_float(L, &cond, at, "the condition of '?:'");
  return expr_truth(c) ? a : b;
}

bool expr_is_constant(int keyword) {
  switch (keyword) {
  case K_PI:
  case K_TRUE:
  case K_YES:
  case K_ON:
  case K_FALSE:
  case K_NO:
  case K_OFF:
  case K_X:
  case K_Y:
  case K_Z:
  case K_T:
  case K_U:
  case K_V:
  case K_VERSION:
  case K_CLOCK:
  case K_CLOCK_ON:
  case K_INITIAL_CLOCK:
  case K_FINAL_CLOCK:
  case K_INITIAL_FRAME:
  case K_FINAL_FRAME:
  case K_FRAME_NUMBER:
  case K_CLOCK_DELTA:
  case K_IMAGE_WIDTH:
  case K_IMAGE_HEIGHT:
  case K_NOW: return true;
  default: return false;
  }
}

value expr_constant(lang *L, int keyword, srcloc at) {
  (void)at;
  static const double X[3] = {1, 0, 0}, Y[3] = {0, 1, 0}, Z[3] = {0, 0, 1};
  static const double T[4] = {0, 0, 0, 1}, U[2] = {1, 0}, V[2] = {0, 1};
  switch (keyword) {
  case K_PI: return value_float(PI);
  case K_TRUE:
  case K_YES:
  case K_ON: return value_float(1);
  case K_FALSE:
  case K_NO:
  case K_OFF: return value_float(0);
  case K_X: return value_vector(3, X);
  case K_Y: return value_vector(3, Y);
  case K_Z: return value_vector(3, Z);
  case K_T: return value_vector(4, T);
  case K_U: return value_vector(2, U);
  case K_V: return value_vector(2, V);
  case K_VERSION: return value_float(L->version);
  case K_CLOCK: return value_float(L->opt->clock);
  case K_CLOCK_ON: return value_float(L->opt->clock_on);
  case K_INITIAL_CLOCK: return value_float(L->opt->initial_clock);
  case K_FINAL_CLOCK: return value_float(L->opt->final_clock);
  case K_INITIAL_FRAME: return value_float(L->opt->initial_frame);
  case K_FINAL_FRAME: return value_float(L->opt->final_frame);
  case K_FRAME_NUMBER: return value_float(L->opt->frame_number);
  case K_CLOCK_DELTA: return value_float(L->opt->clock_delta);
  case K_IMAGE_WIDTH: return value_float(L->opt->image_width);
  case K_IMAGE_HEIGHT: return value_float(L->opt->image_height);
  case K_NOW: {
    /* days since 2000-01-01 00:00:00 UTC */
    const double epoch2000 = 946684800.0;
    return value_float(((double)time(NULL) - epoch2000) / 86400.0);
  }
  }
  return value_float(0);
}

/* ---- Colours --------------------------------------------------------- */

value expr_to_colour(lang *L, value v, srcloc at) {
  rgbft c = expr_get_colour(L, &v, at, "the color");
  return value_colour(c.r, c.g, c.b, c.f, c.t);
}

/* sRGB transfer function, decoding (POVRAY-PARITY.md, gamma). */
static double srgb_decode(double x) {
  return x <= 0.04045 ? x / 12.92 : pow((x + 0.055) / 1.055, 2.4);
}

value expr_rgb(lang *L, int keyword, value v, srcloc at) {
  if (!value_is_numeric(&v)) {
    diag_error(at, "a color needs numbers, not a %s", kind_name(&v));
    return value_colour(0, 0, 0, 0, 0);
  }
  double c[5] = {0, 0, 0, 0, 0};
  bool srgb = keyword == K_SRGB || keyword == K_SRGBF || keyword == K_SRGBT ||
              keyword == K_SRGBFT;
  bool plain = keyword == K_RGB || keyword == K_SRGB;
  if (v.kind == VAL_COLOUR || (plain && v.kind == VAL_VECTOR && v.dim > 3))
    diag_warning(at,
                 "suspicious expression after %s: more than 3 components "
                 "(the rest are kept as filter and transmit)",
                 lex_keyword_name(keyword));
  if (srgb && !(L->scene->assumed_gamma > 0)) {
    diag_error(at, "%s colors cannot be used before assumed_gamma is set",
               lex_keyword_name(keyword));
    return value_colour(0, 0, 0, 0, 0);
  }
  switch (keyword) {
  case K_RGB:
  case K_SRGB:
    /* POV-Ray keeps a 4th and 5th component as filter and transmit */
    value_components(&v, v.kind == VAL_FLOAT ? 3 : 5, c);
    break;
  case K_RGBF:
  case K_SRGBF: value_components(&v, 4, c); break;
  case K_RGBT:
  case K_SRGBT:
    value_components(&v, 4, c);
    c[4] = c[3];
    c[3] = 0;
    break;
  default: value_components(&v, 5, c); break;
  }
  if (srgb) {
    /* sRGB-encoded input goes to the working space: linear when the
     * working gamma is 1, else re-encoded with it */
    double g = L->scene->assumed_gamma;
    for (int i = 0; i < 3; i++) c[i] = pow(srgb_decode(c[i]), 1 / g);
  }
  return value_colour(c[0], c[1], c[2], c[3], c[4]);
}

value expr_colour_items(lang *L, value head, ast_list items, bool force) {
  if (!items.head && !force) return head;
  value c = expr_to_colour(L, head, items.head ? items.head->loc : SRCLOC_NONE);
  for (ast *it = items.head; it; it = it->next) {
    double f = expr_get_float(L, &it->v[0], it->vloc[0], "a color component");
    switch (it->kind) {
    case K_RED: c.u.v[0] = f; break;
    case K_GREEN: c.u.v[1] = f; break;
    case K_BLUE: c.u.v[2] = f; break;
    case K_FILTER: c.u.v[3] = f; break;
    case K_TRANSMIT: c.u.v[4] = f; break;
    }
  }
  return c;
}

/* ---- Splines --------------------------------------------------------- */

static vspline_kind spline_kind_of(int kw) {
  switch (kw) {
  case K_QUADRATIC_SPLINE: return VSPLINE_QUADRATIC;
  case K_CUBIC_SPLINE: return VSPLINE_CUBIC;
  case K_NATURAL_SPLINE: return VSPLINE_NATURAL;
  default: return VSPLINE_LINEAR;
  }
}

/* The items in order: a kind sets the kind, a spline identifier brings
 * its kind and points, and the values pair up as T, POINT. */
value expr_spline(lang *L, srcloc at, ast_list items) {
  int n = 0, cap = 0, dim = 2;
  double *t = NULL;
  double(*p)[5] = NULL;
  vspline_kind kind = VSPLINE_LINEAR;
  const ast *pending = NULL; /* a T waiting for its point */
  double last[5] = {0};      /* the point read last */
  for (const ast *it = items.head; it; it = it->next) {
    int need = it->kind == AST_IDENT ? it->v[0].u.spl->n : 1;
    if (n + need > cap) {
      cap = 2 * (n + need) + 8;
      t = xrealloc(t, (size_t)cap * sizeof *t);
      p = xrealloc(p, (size_t)cap * sizeof *p);
    }
    if (it->kind == AST_IDENT) {
      const vspline *s = it->v[0].u.spl;
      kind = s->kind;
      if (s->dim > dim) dim = s->dim;
      memcpy(t + n, s->t, (size_t)s->n * sizeof *t);
      memcpy(p + n, s->p, (size_t)s->n * sizeof *p);
      n += s->n;
    } else if (it->kind != AST_VALUE) {
      kind = spline_kind_of(it->kind);
    } else if (!pending) {
      pending = it;
    } else {
      t[n] = expr_get_float(L, &pending->v[0], pending->vloc[0],
                            "a spline's parameter");
      const value *v = &it->v[0];
      if (!value_is_numeric(v)) {
        diag_error(it->vloc[0], "a spline's point must be a vector, not a %s",
                   kind_name(v));
      } else {
        /* POV-Ray reads each point over the one before: a point of fewer
           components keeps the rest of the one before (a float is a
           point of two) */
        int d = v->kind == VAL_FLOAT ? 2 : v->dim;
        if (d > dim) dim = d;
        value_components(v, d, last);
      }
      memcpy(p[n], last, sizeof last);
      n++;
      pending = NULL;
    }
  }
  if (pending)
    diag_error(pending->vloc[0],
               "a spline's parameter needs its point after it");
  if (n == 0) diag_error(at, "a spline needs at least one point");
  value r = {.kind = VAL_SPLINE};
  r.u.spl = vspline_new(L->mem, kind, n, t, (const double(*)[5])p, dim);
  free(t);
  free(p);
  return r;
}

value expr_spline_at(lang *L, value s, value t, int kind_kw, srcloc tat) {
  const vspline *sp = s.u.spl;
  double c[5];
  vspline_eval(L->mem, sp, kind_kw ? spline_kind_of(kind_kw) : sp->kind,
               expr_get_float(L, &t, tat, "a spline's parameter"), c);
  return value_vector(sp->dim, c);
}

typedef struct spline_fn {
  arena *mem;
  const vspline *s;
} spline_fn;

static void spline_fn_point(const void *data, const double *x, double *out5) {
  const spline_fn *f = data;
  vspline_eval(f->mem, f->s, f->s->kind, x[0], out5);
}

/* Used as a number, a spline function gives its first component. */
static double spline_fn_first(const void *data, const double *x) {
  double c[5];
  spline_fn_point(data, x, c);
  return c[0];
}

value expr_spline_function(lang *L, value s, srcloc at) {
  spline_fn *f = ARENA_NEW(L->mem, spline_fn);
  f->mem = L->mem;
  f->s = s.u.spl;
  fn_code *code = (fn_code *)fn_external(L->mem, spline_fn_first, f,
                                         spline_fn_point, f, at);
  code->n_params = code->n_locals = 1;
  code->vector_dim = f->s->dim;
  value v = {.kind = VAL_FUNCTION};
  v.u.fn = code;
  return v;
}

/* ---- Random numbers (POVRAY-PARITY.md) ------------------------------- */

static struct {
  uint32_t *state;
  size_t n, cap;
} rnd;

void expr_random_reset(void) {
  free(rnd.state);
  rnd.state = NULL;
  rnd.n = rnd.cap = 0;
}

static double fn_seed(double n) {
  if (rnd.n == rnd.cap) {
    rnd.cap = rnd.cap ? rnd.cap * 2 : 16;
    rnd.state = xrealloc(rnd.state, rnd.cap * sizeof *rnd.state);
  }
  rnd.state[rnd.n] = (uint32_t)value_to_long(n);
  return (double)rnd.n++;
}

bool expr_rand(double stream, double *out) {
  if (!(stream >= 0 && stream < (double)rnd.n)) return false;
  uint32_t *s = &rnd.state[(size_t)stream];
  *s = pov_lcg_step(*s);
  *out = (double)*s / 4294967295.0;
  return true;
}

/* ---- Built-in functions ---------------------------------------------- */

/* Argument kinds in a signature string: f float, v vector, s string, a any
 * number (float or vector), '*' repeats the previous kind (at least one
 * more), '?' makes the rest optional. */
typedef struct builtin {
  int token;
  const char *sig;
} builtin;

static const builtin builtins[] = {
    {K_ABS, "f"},           {K_ACOS, "f"},         {K_ACOSH, "f"},
    {K_ASC, "s"},           {K_ASIN, "f"},         {K_ASINH, "f"},
    {K_ATAN, "f"},          {K_ATAN2, "ff"},       {K_ATANH, "f"},
    {K_CEIL, "f"},          {K_COS, "f"},          {K_COSH, "f"},
    {K_DEGREES, "f"},       {K_DIV, "ff"},         {K_EXP, "f"},
    {K_FLOOR, "f"},         {K_INT, "f"},          {K_LN, "f"},
    {K_LOG, "f"},           {K_MAX, "f*"},         {K_MIN, "f*"},
    {K_MOD, "ff"},          {K_POW, "ff"},         {K_RADIANS, "f"},
    {K_SELECT, "faa?a"},    {K_SIN, "f"},          {K_SINH, "f"},
    {K_SQRT, "f"},          {K_STRCMP, "ss"},      {K_STRLEN, "s"},
    {K_TAN, "f"},           {K_TANH, "f"},         {K_VAL, "s"},
    {K_VDOT, "vv"},         {K_VLENGTH, "v"},      {K_VAXIS_ROTATE, "vvf"},
    {K_VCROSS, "vv"},       {K_VNORMALIZE, "v"},   {K_VROTATE, "vv"},
    {K_BITWISE_AND, "ff*"}, {K_BITWISE_OR, "ff*"}, {K_BITWISE_XOR, "ff*"},
    {K_FILE_EXISTS, "s"},   {K_SEED, "f"},         {K_RAND, "f"},
    {K_CONCAT, "s*"},       {K_STR, "fff"},        {K_CHR, "f"},
    {K_SUBSTR, "sff"},      {K_STRUPR, "s"},       {K_STRLWR, "s"},
    {K_VSTR, "fvsff"},      {K_DATETIME, "f?s"},   {K_VTURBULENCE, "fffv"},
};

_Static_assert(sizeof builtins / sizeof *builtins < 255,
               "builtin index fits a byte");

static const builtin *find_builtin(int token) {
  /* index + 1 of each token's entry, filled on the first call */
  static uint8_t by_token[1 << TOK_KIND_BITS];
  static bool filled;
  if (!filled) {
    for (size_t i = 0; i < sizeof builtins / sizeof *builtins; i++)
      by_token[builtins[i].token] = (uint8_t)(i + 1);
    filled = true;
  }
  if (token < 0 || token >= (int)sizeof by_token || !by_token[token])
    return NULL;
  return &builtins[by_token[token] - 1];
}

static const char *fn_name(int token) {
  return lex_keyword_name(token);
}

/* Checks the arguments against the signature; reports the first problem. */
static bool check_args(const builtin *b, srcloc at, ast **argv, int argc) {
  const char *sig = b->sig;
  int min = 0, max = 0;
  bool rest = false;
  for (const char *p = sig; *p; p++) {
    if (*p == '?')
      rest = true;
    else if (*p == '*')
      max = 1 << 20;
    else {
      if (!rest) min++;
      if (max < (1 << 20)) max++;
    }
  }
  if (argc < min || argc > max) {
    if (min == max)
      diag_error(at, "%s() takes %d argument%s, not %d", fn_name(b->token), min,
                 min == 1 ? "" : "s", argc);
    else if (max >= (1 << 20))
      diag_error(at, "%s() takes at least %d argument%s, not %d",
                 fn_name(b->token), min, min == 1 ? "" : "s", argc);
    else
      diag_error(at, "%s() takes %d to %d arguments, not %d", fn_name(b->token),
                 min, max, argc);
    return false;
  }
  char prev = 'f';
  const char *p = sig;
  for (int i = 0; i < argc; i++) {
    while (*p == '?') p++;
    char want = *p == '*' || !*p ? prev : *p;
    if (*p && *p != '*') p++;
    prev = want;
    const value *v = &argv[i]->v[0];
    bool ok = want == 's'   ? v->kind == VAL_STRING
              : want == 'f' ? v->kind == VAL_FLOAT
                            : value_is_numeric(v);
    if (!ok) {
      const char *w = want == 's'   ? "a string"
                      : want == 'f' ? "a float"
                                    : "a float or vector";
      diag_error(argv[i]->loc, "argument %d of %s() must be %s, not a %s",
                 i + 1, fn_name(b->token), w, kind_name(v));
      return false;
    }
  }
  return true;
}

/* str(A, L, P) and the components of vstr. */
static int format_float(char *buf, size_t size, double a, int len, int prec) {
  /* the result is cut to the buffer anyway: keep printf from building more */
  if (prec < 0) prec = 6;
  if (prec > 300) prec = 300;
  if (len > 300) len = 300;
  if (len < -300) len = -300;
  if (len < 0) return snprintf(buf, size, "%0*.*f", -len, prec, a);
  return snprintf(buf, size, "%*.*f", len, prec, a);
}

static value string_result(lang *L, const char *s) {
  return value_string(L, s, strlen(s));
}

static value call_string(lang *L, int fn, srcloc at, ast **argv, int argc) {
  const value *a = argc > 0 ? &argv[0]->v[0] : NULL;
  char buf[512];
  switch (fn) {
  case K_CONCAT: {
    size_t n = 0;
    for (int i = 0; i < argc; i++) n += argv[i]->v[0].u.str->len;
    char *s = xmalloc(n + 1);
    n = 0;
    for (int i = 0; i < argc; i++) {
      const vstring *p = argv[i]->v[0].u.str;
      memcpy(s + n, p->s, p->len);
      n += p->len;
    }
    value r = value_string(L, s, n);
    free(s);
    return r;
  }
  case K_STR:
    format_float(buf, sizeof buf, a->u.v[0], value_to_int(argv[1]->v[0].u.v[0]),
                 value_to_int(argv[2]->v[0].u.v[0]));
    return string_result(L, buf);
  case K_CHR: {
    int c = value_to_int(a->u.v[0]);
    if (c < 1 || c > 127) {
      diag_error(at, "chr(%g): the character must be in 1..127", a->u.v[0]);
      return string_result(L, "");
    }
    buf[0] = (char)c;
    buf[1] = '\0';
    return string_result(L, buf);
  }
  case K_SUBSTR: {
    const vstring *s = a->u.str;
    long p = value_to_long(argv[1]->v[0].u.v[0]),
         n = value_to_long(argv[2]->v[0].u.v[0]);
    if (p < 1 || n < 0 || p + n - 1 > (long)s->len) {
      diag_error(at, "substr(\"%s\", %ld, %ld) reaches outside the string",
                 s->s, p, n);
      return string_result(L, "");
    }
    return value_string(L, s->s + p - 1, (size_t)n);
  }
  case K_STRUPR:
  case K_STRLWR: {
    value r = value_string(L, a->u.str->s, a->u.str->len);
    char *s = (char *)r.u.str->s;
    for (size_t i = 0; i < r.u.str->len; i++)
      s[i] = (char)(fn == K_STRUPR ? toupper((unsigned char)s[i])
                                   : tolower((unsigned char)s[i]));
    return r;
  }
  case K_VSTR: {
    int n = value_to_int(a->u.v[0]);
    if (n < 2) n = 2;
    if (n > 5) n = 5;
    const value *v = &argv[1]->v[0];
    double c[5] = {0};
    if (v->kind == VAL_FLOAT && v->dim > 1) /* a vector's member first */
      for (int i = 0; i < v->dim; i++) c[i] = v->u.v[i];
    else if (v->kind == VAL_FLOAT)
      c[0] = v->u.v[0]; /* POV-Ray: a float fills the first component only */
    else                /* and a longer vector gives its first n */
      value_components(v, v->dim > n ? v->dim : n, c);
    const vstring *sep = argv[2]->v[0].u.str;
    int len = value_to_int(argv[3]->v[0].u.v[0]),
        prec = value_to_int(argv[4]->v[0].u.v[0]);
    size_t used = 0;
    for (int i = 0; i < n && used < sizeof buf - 64; i++) {
      if (i)
        used += (size_t)snprintf(buf + used, sizeof buf - used, "%s", sep->s);
      if (used >= sizeof buf) break;
      used +=
          (size_t)format_float(buf + used, sizeof buf - used, c[i], len, prec);
    }
    buf[sizeof buf - 1] = '\0';
    return string_result(L, buf);
  }
  case K_DATETIME: {
    const double epoch2000 = 946684800.0;
    time_t t = (time_t)(a->u.v[0] * 86400.0 + epoch2000);
    struct tm tm;
    gmtime_r(&t, &tm);
    const char *format =
        argc > 1 ? argv[1]->v[0].u.str->s : "%Y-%m-%d %H:%M:%SZ";
    if (strftime(buf, sizeof buf, format, &tm) == 0) buf[0] = '\0';
    return string_result(L, buf);
  }
  }
  return string_result(L, "");
}

static double need_domain(srcloc at, const char *fn, bool ok, double v) {
  if (!ok) diag_error(at, "%s(): argument out of range", fn);
  return ok ? v : 0;
}

static value call_vector(lang *L, int fn, srcloc at, ast **argv) {
  vec3 a = value_to_vec3(&argv[0]->v[0]);
  vec3 b = fn == K_VNORMALIZE ? a : value_to_vec3(&argv[1]->v[0]);
  switch (fn) {
  case K_VCROSS: return value_vec3(v3_cross(a, b));
  case K_VROTATE: return value_vec3(vec_rotate(a, b));
  case K_VAXIS_ROTATE:
    return value_vec3(vec_axis_rotate(a, b, argv[2]->v[0].u.v[0]));
  case K_VNORMALIZE:
    if (v3_len(a) == 0) {
      /* POV-Ray warns and goes on with <0, 0, 0> */
      diag_warning(at, "vnormalize() of the zero vector gives <0, 0, 0>");
      return value_vec3(a);
    }
    return value_vec3(v3_norm(a));
  }
  (void)L;
  return value_vec3(a);
}

static value call_number(lang *L, int fn, srcloc at, ast **argv, int argc) {
  double a =
      argc > 0 && argv[0]->v[0].kind == VAL_FLOAT ? argv[0]->v[0].u.v[0] : 0;
  double b =
      argc > 1 && argv[1]->v[0].kind == VAL_FLOAT ? argv[1]->v[0].u.v[0] : 0;
  const char *name = fn_name(fn);
  switch (fn) {
  case K_ABS: return value_float(fabs(a));
  case K_ACOS:
    return value_float(need_domain(at, name, a >= -1 && a <= 1, acos(a)));
  case K_ASIN:
    return value_float(need_domain(at, name, a >= -1 && a <= 1, asin(a)));
  case K_ACOSH: return value_float(need_domain(at, name, a >= 1, acosh(a)));
  case K_ASINH: return value_float(asinh(a));
  case K_ATANH:
    return value_float(need_domain(at, name, a > -1 && a < 1, atanh(a)));
  case K_ATAN: return value_float(atan(a));
  case K_ATAN2: return value_float(atan2(a, b));
  case K_CEIL: return value_float(ceil(a));
  case K_FLOOR: return value_float(floor(a));
  case K_INT: return value_float(trunc(a));
  case K_COS: return value_float(cos(a));
  case K_SIN: return value_float(sin(a));
  case K_TAN: return value_float(tan(a));
  case K_COSH: return value_float(cosh(a));
  case K_SINH: return value_float(sinh(a));
  case K_TANH: return value_float(tanh(a));
  case K_DEGREES: return value_float(a * 180.0 / PI);
  case K_RADIANS: return value_float(a * PI / 180.0);
  case K_EXP: return value_float(exp(a));
  case K_LN: return value_float(need_domain(at, name, a > 0, log(a)));
  case K_LOG: return value_float(need_domain(at, name, a > 0, log10(a)));
  case K_SQRT: return value_float(need_domain(at, name, a >= 0, sqrt(a)));
  case K_POW: return value_float(pow(a, b));
  case K_DIV:
  case K_MOD:
    /* POV-Ray goes on, as after 1/0 */
    if (b == 0) diag_warning(at, "%s(): division by zero", name);
    return value_float(fn == K_DIV ? trunc(a / b) : fmod(a, b));
  case K_MIN:
  case K_MAX: {
    double r = a;
    for (int i = 1; i < argc; i++) {
      double x = argv[i]->v[0].u.v[0];
      r = fn == K_MIN ? fmin(r, x) : fmax(r, x);
    }
    return value_float(r);
  }
  case K_BITWISE_AND:
  case K_BITWISE_OR:
  case K_BITWISE_XOR: {
    long r = value_to_long(a);
    for (int i = 1; i < argc; i++) {
      long x = value_to_long(argv[i]->v[0].u.v[0]);
      r = fn == K_BITWISE_AND  ? (r & x)
          : fn == K_BITWISE_OR ? (r | x)
                               : (r ^ x);
    }
    return value_float((double)r);
  }
  case K_SELECT:
    if (argc == 3) return a < 0 ? argv[1]->v[0] : argv[2]->v[0];
    return a < 0 ? argv[1]->v[0] : a == 0 ? argv[2]->v[0] : argv[3]->v[0];
  case K_ASC: {
    const vstring *s = argv[0]->v[0].u.str;
    return value_float(s->len ? (unsigned char)s->s[0] : 0);
  }
  case K_STRLEN: return value_float((double)argv[0]->v[0].u.str->len);
  case K_STRCMP: {
    int c = strcmp(argv[0]->v[0].u.str->s, argv[1]->v[0].u.str->s);
    return value_float(c < 0 ? -1 : c > 0 ? 1 : 0);
  }
  case K_VAL: return value_float(strtod(argv[0]->v[0].u.str->s, NULL));
  case K_VDOT:
    return value_float(
        v3_dot(value_to_vec3(&argv[0]->v[0]), value_to_vec3(&argv[1]->v[0])));
  case K_VLENGTH: return value_float(v3_len(value_to_vec3(&argv[0]->v[0])));
  case K_VCROSS:
  case K_VROTATE:
  case K_VAXIS_ROTATE:
  case K_VNORMALIZE: return call_vector(L, fn, at, argv);
  case K_VTURBULENCE: {
    /* vturbulence(Lambda, Omega, Octaves, A): the displacement turbulence
       gives point A (scry's noise: the same in character as POV-Ray's,
       not the same numbers); octaves clipped as in a pattern */
    turb_params t = {v3(1, 1, 1), (int)argv[2]->v[0].u.v[0],
                     argv[1]->v[0].u.v[0], argv[0]->v[0].u.v[0]};
    if (t.octaves < TURB_OCTAVES_MIN) t.octaves = TURB_OCTAVES_MIN;
    if (t.octaves > TURB_OCTAVES_MAX) t.octaves = TURB_OCTAVES_MAX;
    noise_init();
    return value_vec3(noise_dturbulence(value_to_vec3(&argv[3]->v[0]), &t));
  }
  case K_FILE_EXISTS: {
    FILE *f = fopen(argv[0]->v[0].u.str->s, "rb");
    if (f) fclose(f);
    return value_float(f != NULL);
  }
  case K_SEED: return value_float(fn_seed(a));
  case K_RAND: {
    double r;
    if (!expr_rand(trunc(a), &r)) {
      diag_error(at, "rand(%g): no random stream %g; make one with seed()", a,
                 a);
      return value_float(0);
    }
    return value_float(r);
  }
  }
  diag_error(at, "%s() is not implemented", name);
  return value_float(0);
}

value expr_call(lang *L, int fn, srcloc at, ast_list args) {
  ast *argv[64];
  int argc = 0;
  for (ast *a = args.head; a; a = a->next) {
    if (argc == 64) {
      diag_error(a->loc, "too many arguments (at most 64)");
      break;
    }
    argv[argc++] = a;
  }
  /* POV-Ray reads min and max's arguments only with commas between */
  if (fn == K_MIN || fn == K_MAX)
    for (int i = 1; i < argc; i++)
      if (argv[i]->flags & AST_NO_COMMA) {
        diag_error(argv[i]->loc, "%s needs a ',' between its arguments",
                   fn == K_MIN ? "min" : "max");
        return value_float(0);
      }
  const builtin *b = find_builtin(fn);
  bool is_string_fn = fn == K_CONCAT || fn == K_STR || fn == K_CHR ||
                      fn == K_SUBSTR || fn == K_STRUPR || fn == K_STRLWR ||
                      fn == K_VSTR || fn == K_DATETIME;
  if (!b || !check_args(b, at, argv, argc))
    return is_string_fn ? string_result(L, "") : value_float(0);
  if (is_string_fn) return call_string(L, fn, at, argv, argc);
  return call_number(L, fn, at, argv, argc);
}
