/* The token source: sits between the cached token arrays and the parser
 * and resolves POV-Ray's directives on the token stream.
 *
 *   - #if / #ifdef / #ifndef / #else / #elseif evaluate their condition
 *     and skip token ranges, counting nested directives only (never
 *     braces, which is what lets `#if (M) merge { #else union { #end`
 *     work);
 *   - #while / #for replay a token range;
 *   - a macro call parses and binds its arguments in a new scope and
 *     replays the body's tokens;
 *   - #include pushes the file's cached tokens in a new scope;
 *   - #declare / #local parse their value with a nested parse and bind it;
 *   - identifiers are looked up when delivered, and delivered as a token
 *     of their value's kind carrying a copy of the value.
 *
 * A stack of frames (file, macro call) records where each token came
 * from, so that every message can show the chain that led to it. */
#ifndef SCRY_LANG_SOURCE_H
#define SCRY_LANG_SOURCE_H

#include <stdbool.h>
#include <stdint.h>

#include "lang/diag.h"
#include "lang/srcfile.h"
#include "lang/symtab.h"

struct lang;

typedef enum frame_kind { FRAME_FILE, FRAME_MACRO } frame_kind;

typedef struct frame {
  frame_kind kind;
  srcfile *file;
  uint32_t pos, end;  /* next token, end of range (exclusive) */
  uint32_t cond_base; /* first entry of the cond stack owned by the frame */
  srcloc from;        /* the #include or the macro call */
  bool scoped;        /* pushed a scope, popped with the frame */
  const struct macro_def *macro;
} frame;

typedef enum cond_kind { COND_IF, COND_WHILE, COND_FOR, COND_SWITCH } cond_kind;

/* An open #if, #while or #for. */
typedef struct cond {
  cond_kind kind;
  srcloc loc;    /* the directive, for "no #end" messages */
  uint32_t redo; /* loops: token index of the condition */
  long iterations;
  sym_id var; /* #for: the loop variable */
  double end, step;
  double value; /* #switch: the value the clauses test */
} cond;

typedef struct macro_def {
  sym_id name;
  sym_id *params;
  int n_params;
  srcfile *file;
  uint32_t body, end; /* token range of the body */
  srcloc loc;
} macro_def;

typedef struct source {
  frame *frames;
  int n_frames, cap_frames;
  cond *conds;
  uint32_t n_conds, cap_conds;
  int macro_depth, include_depth;
  long macro_calls; /* in the whole parse, against lang_options.call_limit */
  srcloc last;      /* the last token delivered, for messages at the end */
  const char *scene_dir;
  /* The plain tokens delivered last: tokens run_start to run_next - 1 of
   * run_file, from the frame at depth run_frame, one after the other
   * with nothing else delivered or done between them (run_diags:
   * diag_count() at the first).  The statement templates (stcache.h)
   * learn only statements read that way, with no message since the
   * run began. */
  const srcfile *run_file;
  int run_frame;
  uint32_t run_start, run_next;
  unsigned long run_diags;
} source;

void source_init(struct lang *L);
void source_free(struct lang *L);
/* Starts reading file f in a file frame (the main scene or a string). */
void source_push_file(struct lang *L, srcfile *f, srcloc from, bool scoped);
/* Next token for the parser; 0 at the end of the input. */
int source_next(struct lang *L, void *lval, srcloc *loc);
/* Gives back the token the parser read ahead: the current frame steps
 * back over it when it was that frame's last token (so that it is read
 * again as it first was: an identifier by reference in a macro call),
 * else it is pushed back (source_push_back). */
void source_unget(struct lang *L, int token, const void *lval, srcloc loc);
/* Gives a token back: the next source_next() returns it, with its value
 * (a YYSTYPE) and place.  For a parse that ends on a token it read ahead
 * but does not own (#version 3.7 with no ';'). */
void source_push_back(struct lang *L, int token, const void *lval, srcloc loc);
/* For syntax errors: the innermost '(' or vector '<' that the statement
 * being read (in the current frame, up to the token just rejected)
 * leaves open, with its place; 0 when there is none. */
int source_unclosed(struct lang *L, srcloc *at);
/* Whether a token can end an operand (a number, an identifier, ')'...). */
bool source_ends_operand(int token);
/* Whether what frame f reads can be read again: a macro's body, or
 * inside a #while or #for.  Elsewhere (the straight lines of a file,
 * which may hold millions of declarations) the caches of xcache.h and
 * stcache.h would only cost memory. */
bool source_frame_repeats(const struct lang *L, const frame *f);
/* The token an identifier whose value is of kind k is delivered as. */
int source_id_token(int k);
/* Where the token source is now (for messages about the next token). */
srcloc source_here(struct lang *L);
/* Ends the function bodies whose last '}' has been read (their parameter
 * scopes close); done before any token after them is read or bound. */
void source_settle(struct lang *L);
/* The fast path of mesh2's long lists: when the parser holds no lookahead
 * and the next tokens of the current frame are a literal vector and a
 * comma (or the list's closing '}', left to the parser), takes them as
 * the parser would have and returns the vector's components in c (2 to
 * 5 of them), its place in *at; 0 (nothing taken) otherwise. */
int source_take_vector(struct lang *L, double c[5], srcloc *at);
/* The same for many at once: the number of vectors, at most max, that
 * source_take_vector would take next, each followed by a comma (the
 * vector before a '}' is left out); they are tokens *first, *first + 2,
 * ... of *file, decoded with source_vector_at.  Nothing is taken. */
uint32_t source_vector_run(struct lang *L, uint32_t max, const srcfile **file,
                           uint32_t *first);
/* Takes the first n vectors of that run, with their commas, as n calls
 * of source_take_vector would. */
void source_skip_vectors(struct lang *L, uint32_t n);
/* The components (2 to 5) of literal-vector token i of f.  Reads only the
 * file: safe on any thread. */
int source_vector_at(const srcfile *f, uint32_t i, double c[5]);
/* Decoding of cached tokens, as they are delivered: the symbol of the
 * identifier at `at`, the value of the number token i of f, the vector
 * of the literal-vector token at byte offset off of f. */
sym_id source_ident_at(srcloc at);
double source_number(const srcfile *f, uint32_t i);
struct value source_vector_literal(const srcfile *f, uint32_t off);

#endif
