/* User-defined functions: `function(a, b) { a * b + sin(a) }`.
 *
 * The parser builds a tree for the body (fn_node, in the statement arena);
 * fn_compile folds constants and turns it into postfix code for a small
 * stack machine (fn_code, in the scene arena), which fn_eval runs.  The
 * code is immutable, so render threads may evaluate it at once. */
#ifndef SCRY_LANG_FN_H
#define SCRY_LANG_FN_H

#include <stdbool.h>
#include <stdint.h>

#include "lang/diag.h"
#include "util/arena.h"

/* POV-Ray's limits (reference 3.3.1.8.3). */
#define FN_MAX_PARAMS 56
#define FN_MAX_LOCALS 112  /* parameters plus sum/prod variables */
#define FN_MAX_DEPTH  1024 /* nested calls */
#define FN_STACK      256  /* evaluation stack entries */

typedef enum fn_op {
  FN_CONST, /* d */
  FN_LOCAL, /* a: parameter or sum/prod variable */
  FN_NEG,
  FN_ADD,
  FN_SUB,
  FN_MUL,
  FN_DIV,
  FN_LT,
  FN_LE,
  FN_EQ,
  FN_NE,
  FN_GE,
  FN_GT,
  FN_AND,
  FN_OR,
  FN_MATH1, /* a: which one-argument function */
  FN_MATH2, /* a: which two-argument function */
  FN_MIN,
  FN_MAX, /* a: number of arguments */
  FN_SELECT3,
  FN_SELECT4,
  FN_CALL,      /* fn: a user function; its arguments are on the stack */
  FN_CALL_PART, /* the same, then component a of the colour a pigment
                   function gives (a float function's value for any a);
                   a = FN_PART_GREY: the colour's grey */
  FN_SUM,
  FN_PROD,     /* a: the variable; the body follows, b instructions */
  FN_INTERNAL, /* a: POV-Ray's internal function number, on the locals */
  FN_EXTERNAL, /* ext(ext_data, locals): a pattern function */
} fn_op;

/* One-argument and two-argument math functions. */
typedef enum fn_math {
  FM_ABS,
  FM_ACOS,
  FM_ACOSH,
  FM_ASIN,
  FM_ASINH,
  FM_ATAN,
  FM_ATANH,
  FM_CEIL,
  FM_COS,
  FM_COSH,
  FM_DEGREES,
  FM_EXP,
  FM_FLOOR,
  FM_INT,
  FM_LN,
  FM_LOG,
  FM_RADIANS,
  FM_SIN,
  FM_SINH,
  FM_SQRT,
  FM_TAN,
  FM_TANH,
  FM_ATAN2,
  FM_MOD,
  FM_POW,
  FM_DIV,
} fn_math;

struct fn_code;

/* FN_CALL_PART's part for .gray */
#define FN_PART_GREY 5

/* Functions scry computes itself from x, y, z: pattern { } and
 * pigment { } functions (the data is the pattern or pigment). */
typedef double (*fn_scalar_fn)(const void *data, const double *xyz);
typedef void (*fn_vector_fn)(const void *data, const double *xyz, double *out5);

typedef struct fn_insn {
  uint8_t op;
  uint16_t a;
  uint32_t b;
  double d;
  const struct fn_code *fn;
  fn_scalar_fn ext;
  const void *ext_data;
} fn_insn;

typedef struct fn_code {
  int n_params;
  int n_locals;
  int max_stack;
  uint32_t n;
  fn_insn *code;
  srcloc loc;
  /* the name of an internal function this one needs that scry does not
   * have yet; such a function may be declared but not evaluated */
  const char *missing;
  /* pigment functions give a colour (five numbers) when called in an
   * expression; fn_eval gives its grey */
  fn_vector_fn vector;
  const void *vector_data;
  /* how many of those numbers a call gives: 0 for a colour (5); spline
     functions give their spline's */
  int vector_dim;
} fn_code;

/* The body's tree, built by the parser's actions. */
typedef struct fn_node fn_node;
struct fn_node {
  uint8_t op;
  uint16_t a;
  int n_kids;
  fn_node **kids;
  double d;
  const fn_code *fn;
  srcloc loc;
};

fn_node *fn_node_const(arena *a, double d, srcloc at);
fn_node *fn_node_local(arena *a, int index, srcloc at);
fn_node *fn_node_op(arena *a, fn_op op, int arg, srcloc at, int n_kids,
                    fn_node *const *kids);

/* Folds constants and emits the code; the tree may be discarded after.
 * NULL if the body needs a deeper stack than FN_STACK. */
const fn_code *fn_compile(arena *mem, const fn_node *body, int n_params,
                          int n_locals, srcloc at);

/* Runs f on args (f->n_params of them).  Calls nested deeper than
 * FN_MAX_DEPTH return 0 (they cannot happen: a function cannot call
 * itself, since it is declared only once its body is complete). */
double fn_eval(const fn_code *f, const double *args);

/* POV-Ray's internal function number n (functions.inc declares them as
 * `function { internal(n) }`), or NULL if there is no such number. */
const fn_code *fn_internal(arena *mem, int n, srcloc at);

/* A function of x, y, z computed by f (and, for a colour, by vector). */
const fn_code *fn_external(arena *mem, fn_scalar_fn f, const void *data,
                           fn_vector_fn vector, const void *vector_data,
                           srcloc at);

/* Applies a math function (shared with the parser's constant folding). */
double fn_math1(fn_math m, double x);
double fn_math2(fn_math m, double x, double y);

#endif
