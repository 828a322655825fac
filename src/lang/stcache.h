/* Statement templates: an object statement that is read again (in a
 * #while or #for, or in a macro's body) is handed to the parser as one
 * token, OBJECT_AST, carrying its AST, instead of token by token.
 *
 * The first time the parser reduces a shape or an object { } whose
 * tokens came one after the other from one frame, with no directive,
 * macro call or message among them, its AST is kept as a template, with
 * holes: each argument whose expression holds an identifier is compiled
 * (xcache.h) and must give the argument's value again, bit for bit, when
 * run on the spot; any other argument is a constant of the tokens.  An
 * identifier that is not a number (a texture, an object) is pinned: it
 * must still name the same thing.  Only statements made of the keywords
 * listed in stcache.c, numbers, vectors, identifiers and punctuation are
 * kept: no strings, no rand(), nothing whose reading has side effects.
 *
 * Later, when the same token is about to be delivered where the grammar
 * takes an object, the template is used if its identifiers are still of
 * the kinds they were and its pinned names unchanged: the holes are
 * evaluated in token order with the functions the grammar's actions call
 * (so values and messages are the same), the frame moves past the
 * statement, and the parser gets OBJECT_AST, whose action makes a copy
 * of the AST with the holes filled in.  Otherwise the tokens are
 * delivered as usual. */
#ifndef SCRY_LANG_STCACHE_H
#define SCRY_LANG_STCACHE_H

#include <stdbool.h>
#include <stdint.h>

#include "lang/ast.h"
#include "lang/diag.h"

struct lang;
typedef struct stc_tmpl stc_tmpl;

/* Whether a token can begin a template (a shape keyword, object). */
bool stc_starts(int kind);

/* The parser has reduced an object whose first token is at `at`;
 * lookahead: it holds a token read ahead. */
void stc_learn(struct lang *L, const ast *node, srcloc at, bool lookahead);

/* Token i of the top frame, a keyword that stc_starts, is next: the
 * template that starts there when it can be used here and now (the
 * frame has then moved past the statement), else NULL (nothing done). */
const stc_tmpl *stc_replay(struct lang *L, uint32_t i);

/* The template's first keyword, for a syntax error at OBJECT_AST. */
int stc_keyword(const stc_tmpl *t);

/* The AST of the template just delivered, holes filled, in the statement
 * arena; the parser's last two tokens are then those the statement ended
 * with. */
ast *stc_instance(struct lang *L, const stc_tmpl *t);

/* Forgets every template (the end of a parse). */
void stc_reset(struct lang *L);

#endif
