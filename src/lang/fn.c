#include "lang/fn.h"

#include <math.h>

#include "texture/noise.h"
#include "texture/pigment.h"
#include <stdlib.h>
#include <string.h>

static const double DEG = 3.14159265358979323846 / 180.0;

fn_node *fn_node_const(arena *a, double d, srcloc at) {
  fn_node *n = ARENA_NEW(a, fn_node);
  n->op = FN_CONST;
  n->d = d;
  n->loc = at;
  return n;
}

fn_node *fn_node_local(arena *a, int index, srcloc at) {
  fn_node *n = ARENA_NEW(a, fn_node);
  n->op = FN_LOCAL;
  n->a = (uint16_t)index;
  n->loc = at;
  return n;
}

fn_node *fn_node_op(arena *a, fn_op op, int arg, srcloc at, int n_kids,
                    fn_node *const *kids) {
  fn_node *n = ARENA_NEW(a, fn_node);
  n->op = (uint8_t)op;
  n->a = (uint16_t)arg;
  n->loc = at;
  n->n_kids = n_kids;
  n->kids = arena_dup(a, kids, sizeof *kids * (size_t)(n_kids ? n_kids : 1));
  return n;
}

double fn_math1(fn_math m, double x) {
  switch (m) {
  case FM_ABS: return fabs(x);
  case FM_ACOS: return acos(x);
  case FM_ACOSH: return acosh(x);
  case FM_ASIN: return asin(x);
  case FM_ASINH: return asinh(x);
  case FM_ATAN: return atan(x);
  case FM_ATANH: return atanh(x);
  case FM_CEIL: return ceil(x);
  case FM_COS: return cos(x);
  case FM_COSH: return cosh(x);
  case FM_DEGREES: return x / DEG;
  case FM_EXP: return exp(x);
  case FM_FLOOR: return floor(x);
  case FM_INT: return trunc(x);
  case FM_LN: return log(x);
  case FM_LOG: return log10(x);
  case FM_RADIANS: return x * DEG;
  case FM_SIN: return sin(x);
  case FM_SINH: return sinh(x);
  case FM_SQRT: return sqrt(x);
  case FM_TAN: return tan(x);
  case FM_TANH: return tanh(x);
  default: return 0;
  }
}

double fn_math2(fn_math m, double x, double y) {
  switch (m) {
  case FM_ATAN2: return atan2(x, y);
  case FM_MOD: return fmod(x, y);
  case FM_POW: return pow(x, y);
  case FM_DIV: return trunc(x / y);
  default: return 0;
  }
}

/* ---- POV-Ray's internal functions -------------------------------------- */

/* x, y, z and the first extra parameters, as functions.inc lists them. */
typedef double (*internal_impl)(const double *p);

static double f_sphere(const double *p) {
  return sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - p[3];
}

static double f_r(const double *p) {
  return sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
}

/* POV-Ray's noise (scry's own, src/texture/noise.h), with the default
 * generator or a given one (1 to 3). */
static double f_noise3d(const double *p) {
  return noise_value(v3(p[0], p[1], p[2]), NOISE_DEFAULT_GENERATOR);
}

static double f_noise_generator(const double *p) {
  int g = (int)p[3];
  if (g < NOISE_ORIGINAL || g > NOISE_PERLIN) g = NOISE_DEFAULT_GENERATOR;
  return noise_value(v3(p[0], p[1], p[2]), g);
}

/* Number, name and number of extra parameters (beyond x, y, z) of every
 * internal function of POV-Ray 3.7; NULL where scry does not implement
 * it yet. */
static const struct internal_fn {
  int number;
  const char *name;
  int extra;
  internal_impl impl;
} internal_fns[] = {
    {0, "f_algbr_cyl1", 5, NULL},
    {1, "f_algbr_cyl2", 5, NULL},
    {2, "f_algbr_cyl3", 5, NULL},
    {3, "f_algbr_cyl4", 5, NULL},
    {4, "f_bicorn", 2, NULL},
    {5, "f_bifolia", 2, NULL},
    {6, "f_blob", 5, NULL},
    {7, "f_blob2", 4, NULL},
    {8, "f_boy_surface", 2, NULL},
    {9, "f_comma", 1, NULL},
    {10, "f_cross_ellipsoids", 4, NULL},
    {11, "f_crossed_trough", 1, NULL},
    {12, "f_cubic_saddle", 1, NULL},
    {13, "f_cushion", 1, NULL},
    {14, "f_devils_curve", 1, NULL},
    {15, "f_devils_curve_2d", 6, NULL},
    {16, "f_dupin_cyclid", 6, NULL},
    {17, "f_ellipsoid", 3, NULL},
    {18, "f_enneper", 1, NULL},
    {19, "f_flange_cover", 4, NULL},
    {20, "f_folium_surface", 3, NULL},
    {21, "f_folium_surface_2d", 6, NULL},
    {22, "f_glob", 1, NULL},
    {23, "f_heart", 1, NULL},
    {24, "f_helical_torus", 10, NULL},
    {25, "f_helix1", 7, NULL},
    {26, "f_helix2", 7, NULL},
    {27, "f_hex_x", 1, NULL},
    {28, "f_hex_y", 1, NULL},
    {29, "f_hetero_mf", 6, NULL},
    {30, "f_hunt_surface", 1, NULL},
    {31, "f_hyperbolic_torus", 3, NULL},
    {32, "f_isect_ellipsoids", 4, NULL},
    {33, "f_kampyle_of_eudoxus", 3, NULL},
    {34, "f_kampyle_of_eudoxus_2d", 6, NULL},
    {35, "f_klein_bottle", 1, NULL},
    {36, "f_kummer_surface_v1", 1, NULL},
    {37, "f_kummer_surface_v2", 4, NULL},
    {38, "f_lemniscate_of_gerono", 1, NULL},
    {39, "f_lemniscate_of_gerono_2d", 6, NULL},
    {40, "f_mesh1", 5, NULL},
    {41, "f_mitre", 1, NULL},
    {42, "f_nodal_cubic", 1, NULL},
    {43, "f_odd", 1, NULL},
    {44, "f_ovals_of_cassini", 4, NULL},
    {45, "f_paraboloid", 1, NULL},
    {46, "f_parabolic_torus", 3, NULL},
    {47, "f_ph", 0, NULL},
    {48, "f_pillow", 1, NULL},
    {49, "f_piriform", 1, NULL},
    {50, "f_piriform_2d", 7, NULL},
    {51, "f_poly4", 5, NULL},
    {52, "f_polytubes", 6, NULL},
    {53, "f_quantum", 1, NULL},
    {54, "f_quartic_paraboloid", 1, NULL},
    {55, "f_quartic_saddle", 1, NULL},
    {56, "f_quartic_cylinder", 3, NULL},
    {57, "f_r", 0, f_r},
    {58, "f_ridge", 6, NULL},
    {59, "f_ridged_mf", 6, NULL},
    {60, "f_rounded_box", 4, NULL},
    {61, "f_sphere", 1, f_sphere},
    {62, "f_spikes", 5, NULL},
    {63, "f_spikes_2d", 4, NULL},
    {64, "f_spiral", 6, NULL},
    {65, "f_steiners_roman", 1, NULL},
    {66, "f_strophoid", 4, NULL},
    {67, "f_strophoid_2d", 7, NULL},
    {68, "f_superellipsoid", 2, NULL},
    {69, "f_th", 0, NULL},
    {70, "f_torus", 2, NULL},
    {71, "f_torus2", 3, NULL},
    {72, "f_torus_gumdrop", 1, NULL},
    {73, "f_umbrella", 1, NULL},
    {74, "f_witch_of_agnesi", 2, NULL},
    {75, "f_witch_of_agnesi_2d", 6, NULL},
    {76, "f_noise3d", 0, f_noise3d},
    {78, "f_noise_generator", 1, f_noise_generator},
};

static const struct internal_fn *find_internal(int n) {
  for (size_t i = 0; i < sizeof internal_fns / sizeof *internal_fns; i++)
    if (internal_fns[i].number == n) return &internal_fns[i];
  return NULL;
}

const fn_code *fn_internal(arena *mem, int n, srcloc at) {
  const struct internal_fn *in = find_internal(n);
  if (!in) return NULL;
  fn_code *f = ARENA_NEW(mem, fn_code);
  f->n_params = f->n_locals = 3 + in->extra;
  f->max_stack = 1;
  f->n = 1;
  f->code = ARENA_NEW(mem, fn_insn);
  f->code->op = FN_INTERNAL;
  f->code->a = (uint16_t)n;
  f->loc = at;
  f->missing = in->impl ? NULL : in->name;
  return f;
}

const fn_code *fn_external(arena *mem, fn_scalar_fn f, const void *data,
                           fn_vector_fn vector, const void *vector_data,
                           srcloc at) {
  fn_code *c = ARENA_NEW(mem, fn_code);
  c->n_params = c->n_locals = 3;
  c->max_stack = 1;
  c->n = 1;
  c->code = ARENA_NEW(mem, fn_insn);
  c->code->op = FN_EXTERNAL;
  c->code->ext = f;
  c->code->ext_data = data;
  c->loc = at;
  c->vector = vector;
  c->vector_data = vector_data;
  return c;
}

/* ---- Compilation ----------------------------------------------------- */

typedef struct emitter {
  arena *mem;
  fn_insn *code;
  uint32_t n, cap;
  int depth, max_depth;
  const char *missing;
} emitter;

static uint32_t emit(emitter *e, fn_op op, int a, double d, const fn_code *fn,
                     int pops, int pushes) {
  if (e->n == e->cap) {
    e->cap = e->cap ? e->cap * 2 : 32;
    e->code = xrealloc(e->code, e->cap * sizeof *e->code);
  }
  fn_insn *i = &e->code[e->n];
  memset(i, 0, sizeof *i);
  i->op = (uint8_t)op;
  i->a = (uint16_t)a;
  i->d = d;
  i->fn = fn;
  e->depth += pushes - pops;
  if (e->depth > e->max_depth) e->max_depth = e->depth;
  return e->n++;
}

static bool is_const(const fn_node *n) {
  return n->op == FN_CONST;
}

static double eval_op(fn_op op, int a, const double *v, int n) {
  switch (op) {
  case FN_NEG: return -v[0];
  case FN_ADD: return v[0] + v[1];
  case FN_SUB: return v[0] - v[1];
  case FN_MUL: return v[0] * v[1];
  case FN_DIV: return v[0] / v[1];
  case FN_LT: return v[0] < v[1];
  case FN_LE: return v[0] <= v[1];
  /* unlike float expressions (EXPR_EPSILON), POV-Ray's functions compare
     exactly, and any value but zero is true */
  case FN_EQ: return v[0] == v[1];
  case FN_NE: return v[0] != v[1];
  case FN_GE: return v[0] >= v[1];
  case FN_GT: return v[0] > v[1];
  case FN_AND: return v[0] != 0 && v[1] != 0;
  case FN_OR: return v[0] != 0 || v[1] != 0;
  case FN_MATH1: return fn_math1((fn_math)a, v[0]);
  case FN_MATH2: return fn_math2((fn_math)a, v[0], v[1]);
  case FN_MIN:
  case FN_MAX: {
    double r = v[0];
    for (int i = 1; i < n; i++)
      r = op == FN_MIN ? fmin(r, v[i]) : fmax(r, v[i]);
    return r;
  }
  case FN_SELECT3: return v[0] < 0 ? v[1] : v[2];
  case FN_SELECT4: return v[0] < 0 ? v[1] : v[0] == 0 ? v[2] : v[3];
  default: return 0;
  }
}

static void compile(emitter *e, const fn_node *n);

/* Operators whose operands are all constants are evaluated now. */
static bool fold(emitter *e, const fn_node *n) {
  if (n->op == FN_CALL || n->op == FN_CALL_PART || n->op == FN_SUM ||
      n->op == FN_PROD || n->op == FN_LOCAL || n->n_kids == 0 || n->n_kids > 16)
    return false;
  double v[16];
  for (int i = 0; i < n->n_kids; i++) {
    if (!is_const(n->kids[i])) return false;
    v[i] = n->kids[i]->d;
  }
  emit(e, FN_CONST, 0, eval_op((fn_op)n->op, n->a, v, n->n_kids), NULL, 0, 1);
  return true;
}

static void compile(emitter *e, const fn_node *n) {
  if ((n->op == FN_CALL || n->op == FN_CALL_PART) && n->fn->missing &&
      !e->missing)
    e->missing = n->fn->missing;
  switch ((fn_op)n->op) {
  case FN_CONST: emit(e, FN_CONST, 0, n->d, NULL, 0, 1); return;
  case FN_LOCAL: emit(e, FN_LOCAL, n->a, 0, NULL, 0, 1); return;
  case FN_SUM:
  case FN_PROD: {
    /* kids: first, last, body; the body runs once per value of the
     * variable, its code inline after the loop instruction */
    compile(e, n->kids[0]);
    compile(e, n->kids[1]);
    uint32_t loop = emit(e, (fn_op)n->op, n->a, 0, NULL, 2, 1);
    int saved = e->depth;
    compile(e, n->kids[2]);
    e->depth = saved;
    e->code[loop].b = e->n - loop - 1;
    return;
  }
  default: break;
  }
  /* constant folding first: fold() emits the result if it can */
  if (fold(e, n)) return;
  for (int i = 0; i < n->n_kids; i++) compile(e, n->kids[i]);
  emit(e, (fn_op)n->op, n->a, 0, n->fn, n->n_kids, 1);
}

const fn_code *fn_compile(arena *mem, const fn_node *body, int n_params,
                          int n_locals, srcloc at) {
  emitter e = {mem, NULL, 0, 0, 0, 0, NULL};
  compile(&e, body);
  if (e.max_depth >= FN_STACK) {
    free(e.code);
    return NULL;
  }
  fn_code *f = ARENA_NEW(mem, fn_code);
  f->n_params = n_params;
  f->n_locals = n_locals;
  f->max_stack = e.max_depth + 1;
  f->n = e.n;
  f->code = arena_dup(mem, e.code, e.n * sizeof *e.code);
  f->loc = at;
  f->missing = e.missing;
  free(e.code);
  return f;
}

/* ---- Evaluation ------------------------------------------------------ */

static double run(const fn_insn *code, uint32_t n, double *locals, int depth);
static double fn_eval_depth(const fn_code *f, const double *args, int depth);

/* The evaluation stack lives on the C stack; fn_compile refuses bodies
 * that would need more than FN_STACK entries. */
static double run(const fn_insn *code, uint32_t n, double *locals, int depth) {
  double st[FN_STACK];
  int sp = 0;
  for (uint32_t pc = 0; pc < n; pc++) {
    const fn_insn *i = &code[pc];
    switch ((fn_op)i->op) {
    case FN_CONST: st[sp++] = i->d; break;
    case FN_LOCAL: st[sp++] = locals[i->a]; break;
    case FN_NEG: st[sp - 1] = -st[sp - 1]; break;
    case FN_ADD: sp--, st[sp - 1] += st[sp]; break;
    case FN_SUB: sp--, st[sp - 1] -= st[sp]; break;
    case FN_MUL: sp--, st[sp - 1] *= st[sp]; break;
    case FN_DIV: sp--, st[sp - 1] /= st[sp]; break;
    case FN_MATH1: st[sp - 1] = fn_math1((fn_math)i->a, st[sp - 1]); break;
    case FN_CALL: {
      const fn_code *f = i->fn;
      sp -= f->n_params;
      st[sp] = fn_eval_depth(f, st + sp, depth + 1);
      sp++;
      break;
    }
    case FN_CALL_PART: {
      const fn_code *f = i->fn;
      sp -= f->n_params;
      if (f->vector) {
        double out[5];
        f->vector(f->vector_data, st + sp, out);
        st[sp] = i->a == FN_PART_GREY
                     ? rgbft_grey((rgbft){out[0], out[1], out[2], 0, 0})
                     : out[i->a];
      } else {
        st[sp] = fn_eval_depth(f, st + sp, depth + 1);
      }
      sp++;
      break;
    }
    case FN_INTERNAL: {
      const struct internal_fn *in = find_internal(i->a);
      st[sp++] = in && in->impl ? in->impl(locals) : 0;
      break;
    }
    case FN_EXTERNAL: st[sp++] = i->ext(i->ext_data, locals); break;
    case FN_SUM:
    case FN_PROD: {
      sp -= 2;
      double first = st[sp], last = st[sp + 1];
      double acc = i->op == FN_SUM ? 0 : 1;
      for (double v = first; v <= last; v += 1) {
        locals[i->a] = v;
        double x = run(code + pc + 1, i->b, locals, depth);
        acc = i->op == FN_SUM ? acc + x : acc * x;
      }
      st[sp++] = acc;
      pc += i->b;
      break;
    }
    default: {
      int k = i->op == FN_MIN || i->op == FN_MAX ? i->a
              : i->op == FN_SELECT3              ? 3
              : i->op == FN_SELECT4              ? 4
              : i->op == FN_MATH2                ? 2
                                                 : 2;
      sp -= k;
      st[sp] = eval_op((fn_op)i->op, i->a, st + sp, k);
      sp++;
      break;
    }
    }
  }
  return sp ? st[sp - 1] : 0;
}

static double fn_eval_depth(const fn_code *f, const double *args, int depth) {
  if (depth > FN_MAX_DEPTH) return 0;
  double locals[FN_MAX_LOCALS];
  memcpy(locals, args, sizeof *args * (size_t)f->n_params);
  for (int i = f->n_params; i < f->n_locals; i++) locals[i] = 0;
  return run(f->code, f->n, locals, depth);
}

double fn_eval(const fn_code *f, const double *args) {
  return fn_eval_depth(f, args, 0);
}
