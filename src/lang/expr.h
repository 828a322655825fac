/* Expressions, evaluated as the parser reduces them.  Each function takes
 * the operands' values and returns the result; a type error is reported
 * at the operator's location and yields a harmless value so that parsing
 * can go on and report more. */
#ifndef SCRY_LANG_EXPR_H
#define SCRY_LANG_EXPR_H

#include <math.h>
#include <stdbool.h>

#include "lang/ast.h"
#include "lang/diag.h"
#include "lang/value.h"

struct lang;

/* Two floats are equal for POV-Ray when they differ by less than this
 * (reference 3.3.1.5.3); the same value decides "false" for logic. */
#define EXPR_EPSILON 1e-10

/* a <= b as POV-Ray decides it: a < b or a = b (within EXPR_EPSILON), so
 * that a loop stepping by a rounded 1/n reaches its last value. */
static inline bool expr_at_most(double a, double b) {
  return a < b || fabs(a - b) < EXPR_EPSILON;
}

value expr_binary(struct lang *L, int op, value a, value b, srcloc at);
value expr_unary(struct lang *L, int op, value a, srcloc at);
value expr_member(struct lang *L, value a, int member, srcloc at);
/* Whether keyword is one of the constants expr_constant gives (pi, x,
 * true, clock, image_width...). */
bool expr_is_constant(int keyword);
value expr_constant(struct lang *L, int keyword, srcloc at);
value expr_call(struct lang *L, int fn, srcloc at, ast_list args);
/* rand(stream) of a stream that exists: the next number, as expr_call
 * gives it; false (nothing drawn) when there is no such stream. */
bool expr_rand(double stream, double *out);
/* <a, b, ...>: n floats into a vector of n components. */
value expr_pack(struct lang *L, srcloc at, int n, const value *comps);
value expr_select(struct lang *L, value cond, value a, value b, srcloc at);

/* Colours. */
value expr_to_colour(struct lang *L, value v, srcloc at);
value expr_rgb(struct lang *L, int keyword, value v, srcloc at);
/* Applies `red F`, `green F`... items to head.  force marks the result
 * as a colour even when there are no items. */
value expr_colour_items(struct lang *L, value head, ast_list items, bool force);
/* spline { ITEMS }: the kinds, spline identifiers and values read. */
value expr_spline(struct lang *L, srcloc at, ast_list items);
/* S(t) (kind_kw 0) or S(t, KIND): t's place is tat. */
value expr_spline_at(struct lang *L, value s, value t, int kind_kw, srcloc tat);
/* function { SPLINE }: a function of one parameter giving the points. */
value expr_spline_function(struct lang *L, value s, srcloc at);

/* Checked conversions for the evaluator: report "expected a float, found
 * a vector" at `at` and return a default when the kind is wrong. */
double expr_get_float(struct lang *L, const value *v, srcloc at,
                      const char *what);
vec3 expr_get_vec3(struct lang *L, const value *v, srcloc at, const char *what);
rgbft expr_get_colour(struct lang *L, const value *v, srcloc at,
                      const char *what);
const vstring *expr_get_string(struct lang *L, const value *v, srcloc at,
                               const char *what);
bool expr_truth(double f);

value value_string(struct lang *L, const char *s, size_t n);

/* POV-Ray's random streams (POVRAY-PARITY.md): kept by the parse. */
void expr_random_reset(void);

#endif
