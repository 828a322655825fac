/* The scene language front end: reads a scene file and fills a scene.
 *
 *   text -> tokens (lexer, once per file) -> token source (directives,
 *   macros, loops, includes) -> parser (grammar/parser.y) -> AST per
 *   statement -> evaluator -> scene
 *
 * struct lang is the state shared by the token source, the parser's
 * actions and the evaluator during one parse. */
#ifndef SCRY_LANG_LANG_H
#define SCRY_LANG_LANG_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "lang/ast.h"
#include "lang/source.h"
#include "lang/symtab.h"
#include "lang/value.h"
#include "scene/scene.h"
#include "util/arena.h"

typedef struct lang_options {
  const char **include_paths; /* +L, in order */
  int n_include_paths;
  const char *install_include_dir; /* the installed include-scenes/ */
  /* Declare=Name=Value from the command line */
  const char **declare_names;
  double *declare_values;
  int n_declares;
  long loop_limit; /* iterations of one #while or #for */
  long call_limit; /* macro calls in the whole parse; 0 for the default */
  int image_width, image_height;
  /* the animation values the scene reads (clock, clock_on, frame_number,
     initial_clock...); all 0 for one frame with no clock given */
  bool clock_on;
  double clock, clock_delta, initial_clock, final_clock;
  int frame_number, initial_frame, final_frame;
  bool dump_ast;
  FILE *dump_out;
  /* every object statement read token by token, never from a template
     (stcache.h): for checking that templates change nothing */
  bool no_templates;
  /* no #include and no #fopen at all (fuzzing) */
  bool no_file_access;
  /* the largest array allowed; 0 for the default */
  size_t max_array_elements;
  /* folders #fopen may use besides the scene's and the current one */
  const char **io_paths;
  int n_io_paths;
  FILE *debug_out; /* #debug; stderr unless a test redirects it */
} lang_options;

#define LANG_LOOP_LIMIT_DEFAULT 10000000L
/* Macro calls allowed in one parse: a recursion that branches (a naive
 * Fibonacci) would otherwise run for hours; a real scene makes a few
 * million at most. */
#define LANG_CALL_LIMIT_DEFAULT 20000000L

/* Limits that end with an error instead of exhausting the stack. */
#define LANG_MAX_NESTED_PARSES 2000
#define LANG_MAX_INCLUDE_DEPTH 200
#define LANG_MAX_MACRO_DEPTH   10000
#define LANG_MAX_NOT_RENDERED  32

/* A parse in progress: the whole scene (index 0) or a nested one. */
typedef struct nested_parse {
  int start;    /* its START_ token */
  int frame;    /* the source frame it started in */
  bool suspect; /* a declaration ran in that frame while this #declare
                   value was still being read: its ';' is missing */
  srcloc suspect_at;
  /* after 'array': 1 while its [sizes] are being read, with the bracket
   * depth, so that ARRAY_END can be sent after the last ']' */
  int array_state, array_depth;
  int brace_base; /* the '{' open when it started (n_open_braces) */
} nested_parse;

/* A function body being read: its parameters and sum/prod variables. */
typedef struct fn_ctx {
  int n_params, n_locals;
  int kw_param[6]; /* index of x, y, z, u, v, t among the parameters, or -1 */
  int brace_depth;
  bool closed; /* its last '}' was read; popped before the next token */
} fn_ctx;

#define LANG_MAX_FN_NESTING 8

typedef struct lang {
  scene *scene;
  arena *mem;    /* the scene arena: values that outlive a statement */
  arena ast_mem; /* the statement arena */
  arena_mark ast_base;
  source src;
  const lang_options *opt;
  /* nested parses (directive conditions, #declare values, macro
   * arguments): the pseudo-token that selects the entry point, and the
   * result the entry rule leaves */
  int start_token;
  int pending_token; /* a token the source sends before reading on */
  /* its semantic value (a YYSTYPE) and place, when pushed back by the
     parser: source_push_back() */
  bool pending_has_value;
  _Alignas(16) unsigned char pending_lval[64];
  srcloc pending_loc;
  /* defined(KEYWORD) is 0: the keyword's token, delivered as an undefined
     name */
  const struct srcfile *undefined_kw_file;
  uint32_t undefined_kw_pos;
  value result;
  int result_term;
  int nesting; /* nested parses in progress */
  nested_parse parses[LANG_MAX_NESTED_PARSES + 1];
  /* the '{' delivered and not yet closed, for "has no matching '}'" */
  srcloc *open_braces;
  int *open_brace_kw; /* the token before each open brace */
  int n_open_braces, cap_open_braces;
  bool aborted; /* a syntax error ended the parse */
  /* #version in effect */
  double version;
  bool version_set;
  /* #default */
  finish *default_finish;
  const pigment *default_pigment;
  texture *default_texture; /* made from the two above when first needed */
  /* textures, pigments and finishes with the same contents are stored
   * once (a scene of a million spheres of one colour has one texture) */
  struct intern_table *interned;
  /* the texture evaluator's state: images read, default normal */
  struct evtex_state *tex;
  /* the meshes being read, innermost first (eval_mesh.c) */
  struct mesh_parse *mesh;
  /* files opened by #fopen, closed when the parse ends */
  struct vfile **files;
  int n_files;
  /* function bodies being read, innermost last */
  fn_ctx fns[LANG_MAX_FN_NESTING];
  int n_fns;
  /* the symbol of the last identifier delivered (for trace()'s normal) */
  /* features read but not simulated, each reported once (eval.c) */
  const char *not_rendered[LANG_MAX_NOT_RENDERED];
  int n_not_rendered;
  sym_id last_ident;
  /* the last two tokens delivered to the parser, for its messages; an
     identifier's name is kept with it */
  int last_tok, prev_tok;
  srcloc last_loc, prev_loc;
  sym_id last_tok_sym, prev_tok_sym, cur_tok_sym;
  /* directive expressions compiled so far (xcache.h) */
  struct xcache *xc;
  /* object statements kept as templates (stcache.h) */
  struct stcache *stc;
  /* the array element last delivered as UNDEFINED_ELEM, for messages */
  char undefined_elem[128];
  /* the identifier a #declare or #local is reading the value of (and
     where), for a message when a directive inside the value uses it */
  sym_id declaring;
  srcloc declaring_at;
  int declaring_nesting; /* the nesting of the parse of that value */
} lang;

/* Parses path into s.  Returns false if any error was reported. */
bool lang_parse_file(scene *s, const char *path, const lang_options *opt);
/* Parses a scene given as text (tests); name is used in messages. */
bool lang_parse_string(scene *s, const char *name, const char *text,
                       const lang_options *opt);

/* Runs a nested parse selected by start (a START_ token) in the current
 * token source.  Returns false after a syntax error (reported). */
bool lang_parse_nested(lang *L, int start, value *result, int *term);

/* Parser entry points used by the evaluator and the token source. */
int lang_lex(void *lval, srcloc *loc, lang *L);

#endif
