#include "lang/fnparse.h"

#include <string.h>

#include "lang/expr.h"
#include "lang/lang.h"
#include "lang/lex.h"
#include "parser.h"

static fn_ctx *ctx(lang *L) {
  return L->n_fns ? &L->fns[L->n_fns - 1] : NULL;
}

fn_node *fnp_binary(lang *L, fn_op op, fn_node *a, fn_node *b, srcloc at) {
  fn_node *k[2] = {a, b};
  return fn_node_op(&L->ast_mem, op, 0, at, 2, k);
}

fn_node *fnp_unary(lang *L, fn_op op, fn_node *a, srcloc at) {
  return fn_node_op(&L->ast_mem, op, 0, at, 1, &a);
}

fn_node *fnp_constant(lang *L, value v, srcloc at) {
  if (v.kind != VAL_FLOAT) {
    diag_error(at, "a function can use float identifiers only, not a %s",
               value_kind_name((value_kind)v.kind));
    return fn_node_const(&L->ast_mem, 0, at);
  }
  return fn_node_const(&L->ast_mem, v.u.v[0], at);
}

/* kw_param[] slots: x, y, z, u, v, t */
static int keyword_slot(int keyword) {
  switch (keyword) {
  case K_X: return 0;
  case K_Y: return 1;
  case K_Z: return 2;
  case K_U: return 3;
  case K_V: return 4;
  default: return 5;
  }
}

fn_node *fnp_keyword(lang *L, int keyword, srcloc at) {
  fn_ctx *c = ctx(L);
  int slot = keyword_slot(keyword);
  int index = c ? c->kw_param[slot] : -1;
  if (index < 0) {
    /* POV-Ray reads an x, y, z, u or v the function does not take as 0 */
    if (c && slot < 5)
      diag_warning(at, "%s is not a parameter of this function: it is 0 here",
                   lex_keyword_name(keyword));
    else
      diag_error(at, "%s is not a parameter of this function",
                 lex_keyword_name(keyword));
    return fn_node_const(&L->ast_mem, 0, at);
  }
  return fn_node_local(&L->ast_mem, index, at);
}

fn_node *fnp_list(lang *L, fn_node *list, fn_node *item) {
  if (!list) {
    list = ARENA_NEW(&L->ast_mem, fn_node);
    list->op = FN_CONST; /* a holder only; never compiled */
  }
  if (!item) return list;
  fn_node **kids =
      arena_alloc(&L->ast_mem, sizeof *kids * (size_t)(list->n_kids + 1));
  if (list->n_kids)
    memcpy(kids, list->kids, sizeof *kids * (size_t)list->n_kids);
  kids[list->n_kids++] = item;
  list->kids = kids;
  return list;
}

/* The built-in functions a function body may call, with their arity. */
typedef struct fn_builtin_entry {
  int token;
  fn_op op;
  int math;     /* FN_MATH1/2: which */
  int min_args; /* max is the same, or 64 for min() and max() */
  int max_args;
} fn_builtin_entry;

static const fn_builtin_entry fn_builtins[] = {
    {K_ABS, FN_MATH1, FM_ABS, 1, 1},
    {K_ACOS, FN_MATH1, FM_ACOS, 1, 1},
    {K_ACOSH, FN_MATH1, FM_ACOSH, 1, 1},
    {K_ASIN, FN_MATH1, FM_ASIN, 1, 1},
    {K_ASINH, FN_MATH1, FM_ASINH, 1, 1},
    {K_ATAN, FN_MATH1, FM_ATAN, 1, 1},
    {K_ATANH, FN_MATH1, FM_ATANH, 1, 1},
    {K_CEIL, FN_MATH1, FM_CEIL, 1, 1},
    {K_COS, FN_MATH1, FM_COS, 1, 1},
    {K_COSH, FN_MATH1, FM_COSH, 1, 1},
    {K_DEGREES, FN_MATH1, FM_DEGREES, 1, 1},
    {K_EXP, FN_MATH1, FM_EXP, 1, 1},
    {K_FLOOR, FN_MATH1, FM_FLOOR, 1, 1},
    {K_INT, FN_MATH1, FM_INT, 1, 1},
    {K_LN, FN_MATH1, FM_LN, 1, 1},
    {K_LOG, FN_MATH1, FM_LOG, 1, 1},
    {K_RADIANS, FN_MATH1, FM_RADIANS, 1, 1},
    {K_SIN, FN_MATH1, FM_SIN, 1, 1},
    {K_SINH, FN_MATH1, FM_SINH, 1, 1},
    {K_SQRT, FN_MATH1, FM_SQRT, 1, 1},
    {K_TAN, FN_MATH1, FM_TAN, 1, 1},
    {K_TANH, FN_MATH1, FM_TANH, 1, 1},
    {K_ATAN2, FN_MATH2, FM_ATAN2, 2, 2},
    {K_MOD, FN_MATH2, FM_MOD, 2, 2},
    {K_POW, FN_MATH2, FM_POW, 2, 2},
    {K_DIV, FN_MATH2, FM_DIV, 2, 2},
    {K_MIN, FN_MIN, 0, 2, 64},
    {K_MAX, FN_MAX, 0, 2, 64},
    {K_SELECT, FN_SELECT3, 0, 3, 4},
};

fn_node *fnp_builtin(lang *L, int fn, fn_node *args, srcloc at) {
  const fn_builtin_entry *b = NULL;
  for (size_t i = 0; i < sizeof fn_builtins / sizeof *fn_builtins; i++)
    if (fn_builtins[i].token == fn) b = &fn_builtins[i];
  if (!b) {
    diag_error(at, "%s() cannot be used in a function", lex_keyword_name(fn));
    return fn_node_const(&L->ast_mem, 0, at);
  }
  int n = args->n_kids;
  if (n < b->min_args || n > b->max_args) {
    diag_error(at, "%s() takes %d%s argument%s, not %d", lex_keyword_name(fn),
               b->min_args, b->max_args > b->min_args ? " or more" : "",
               b->min_args == 1 ? "" : "s", n);
    return fn_node_const(&L->ast_mem, 0, at);
  }
  fn_op op = b->op;
  int arg = b->math;
  if (op == FN_SELECT3 && n == 4) op = FN_SELECT4;
  if (op == FN_MIN || op == FN_MAX) arg = n;
  return fn_node_op(&L->ast_mem, op, arg, at, n, args->kids);
}

fn_node *fnp_user_call(lang *L, value f, fn_node *args, srcloc at) {
  const fn_code *code = f.u.fn;
  if (args->n_kids != code->n_params) {
    diag_error(at, "this function takes %d argument%s, not %d", code->n_params,
               code->n_params == 1 ? "" : "s", args->n_kids);
    return fn_node_const(&L->ast_mem, 0, at);
  }
  fn_node *n =
      fn_node_op(&L->ast_mem, FN_CALL, 0, at, args->n_kids, args->kids);
  n->fn = code;
  return n;
}

/* F(args).member: member is the token of .x .y .z .t .red .green .blue
 * .filter .transmit (.u and .v as .x and .y). */
fn_node *fnp_user_call_part(lang *L, value f, fn_node *args, int member,
                            srcloc at) {
  fn_node *n = fnp_user_call(L, f, args, at);
  if (n->op != FN_CALL) return n;
  int part;
  switch (member) {
  case K_X:
  case K_U:
  case K_RED: part = 0; break;
  case K_Y:
  case K_V:
  case K_GREEN: part = 1; break;
  case K_Z:
  case K_BLUE: part = 2; break;
  case K_T:
  case K_FILTER: part = 3; break;
  case K_TRANSMIT: part = 4; break;
  case K_GRAY: part = FN_PART_GREY; break;
  default:
    diag_error(at, "a function's value has no .%s here",
               lex_token_name(member));
    return n;
  }
  n->op = FN_CALL_PART;
  n->a = (uint16_t)part;
  return n;
}

fn_node *fnp_loop(lang *L, fn_op op, int var, fn_node *first, fn_node *last,
                  fn_node *body, srcloc at) {
  fn_node *k[3] = {first, last, body};
  return fn_node_op(&L->ast_mem, op, var, at, 3, k);
}

value fnp_define(lang *L, fn_node *body, srcloc at) {
  value v = {.kind = VAL_NONE};
  fn_ctx *c = ctx(L);
  int n_params = c ? c->n_params : 3, n_locals = c ? c->n_locals : 3;
  const fn_code *code = fn_compile(L->mem, body, n_params, n_locals, at);
  if (!code) {
    diag_error(at,
               "this function is nested too deeply to evaluate (more than "
               "%d pending values)",
               FN_STACK);
    return v;
  }
  v.kind = VAL_FUNCTION;
  v.u.fn = code;
  return v;
}

value fnp_internal(lang *L, value number, srcloc at) {
  double n = expr_get_float(L, &number, at, "internal()");
  value v = {.kind = VAL_NONE};
  const fn_code *code = fn_internal(L->mem, value_to_int(n), at);
  if (!code) {
    diag_error(at, "there is no internal function %g", n);
    return v;
  }
  v.kind = VAL_FUNCTION;
  v.u.fn = code;
  return v;
}

value fnp_call(lang *L, value f, ast_list args, srcloc at) {
  const fn_code *code = f.u.fn;
  if (code->missing) {
    diag_error(at, "this function needs %s, which scry does not implement yet",
               code->missing);
    return value_float(0);
  }
  double a[FN_MAX_PARAMS];
  int n = 0;
  for (ast *it = args.head; it; it = it->next) {
    if (n == FN_MAX_PARAMS) break;
    a[n++] = expr_get_float(L, &it->v[0], it->loc, "a function argument");
  }
  if (n != code->n_params) {
    diag_error(at, "this function takes %d argument%s, not %d", code->n_params,
               code->n_params == 1 ? "" : "s", n);
    return value_float(0);
  }
  if (code->vector) { /* a pigment function: its colour */
    double c[5];
    code->vector(code->vector_data, a, c);
    if (code->vector_dim) return value_vector(code->vector_dim, c);
    return value_colour(c[0], c[1], c[2], c[3], c[4]);
  }
  return value_float(fn_eval(code, a));
}
