/* Compiled directive expressions.  The value of a #declare, the condition
 * of an #if or #while, a macro's argument, a #for's range: each is read
 * by a nested parse every time the directive runs, and in a loop or a
 * macro that is most of the parse's work.  The first time a directive
 * runs, its tokens are compiled into a small tree when they are a plain
 * numeric expression (numbers, vectors, identifiers, operators, built-in
 * functions, rgb forms); later runs evaluate the tree with the same
 * functions the grammar's actions call (expr.c), in the same order, so
 * the values, the rand() sequence and the messages are the same.
 *
 * What the compiler does not know (strings, macro calls, array elements,
 * user functions, directives inside the expression, colour component
 * keywords...) is left to the nested parse, always, at that place.  An
 * identifier is looked up when the tree runs: when one is not a number,
 * vector or colour (or is deprecated), that run is left to the nested
 * parse, before anything has been evaluated. */
#ifndef SCRY_LANG_XCACHE_H
#define SCRY_LANG_XCACHE_H

#include <stdbool.h>
#include <stdint.h>

#include "lang/value.h"

struct lang;
struct srcfile;

typedef enum xc_result {
  XC_NO,   /* not compiled here: do the nested parse */
  XC_DONE, /* evaluated; the frame is past the expression and its end */
  XC_FAIL, /* evaluated, and the parse was aborted */
} xc_result;

/* For the nested parse that would start with pseudo-token start
 * (START_COND, START_DECL, START_ARG, START_FOR, START_INDEX,
 * START_RANGE) at the current frame's position: the value, and for
 * START_ARG the token that ended it (',' or ')') in *term. */
xc_result xc_eval(struct lang *L, int start, value *result, int *term);

/* Where a skip over the directives of a block (source.c's skip_block),
 * from token pos of f in the given mode, ended when it last ran: the
 * token after the directive that stopped it, and that directive.  The
 * tokens never change, so neither does the answer. */
bool xc_skip_known(struct lang *L, const struct srcfile *f, uint32_t pos,
                   int mode, uint32_t *after, int *stop);
void xc_skip_learn(struct lang *L, const struct srcfile *f, uint32_t pos,
                   int mode, uint32_t after, int stop);

/* Forgets every compiled expression (the end of a parse). */
void xc_reset(struct lang *L);

#endif
