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

#include "lang/symtab.h"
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

/* One expression compiled on its own, for the statement templates
 * (stcache.h): the grammar's colour_head with no colour items after it
 * (an expr, an rgb form, color with either) at token pos of f, ending
 * before end.  NULL when the compiler does not know it; else *after is
 * the token after it.  It lives until xc_reset. */
typedef struct xc_tree xc_tree;
const xc_tree *xc_compile_at(struct lang *L, const struct srcfile *f,
                             uint32_t pos, uint32_t end, uint32_t *after);
/* Whether a keyword is one such a tree may hold whose value is the same
 * each time it is read with the same identifiers: a constant that does
 * not change during a parse (not version, not now), a built-in function
 * other than rand, seed and select (whose result's kind depends on its
 * condition), an rgb form or a member. */
bool xc_pure_token(int kind);
/* Its identifiers, in token order. */
int xc_tree_idents(const xc_tree *t, const sym_id **idents);
/* Evaluates it as the grammar's actions would.  False, with nothing
 * evaluated, when one of its identifiers is not a number, a vector or a
 * colour (or is deprecated). */
bool xc_tree_run(struct lang *L, const xc_tree *t, value *result);

/* Forgets every compiled expression (the end of a parse). */
void xc_reset(struct lang *L);

#endif
