/* The token source: directives, macros, loops and includes on the cached
 * token stream (see source.h). */
#include "lang/source.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lang/evaltex.h"
#include "lang/expr.h"
#include "lang/fn.h"
#include "lang/fileio.h"
#include "lang/lang.h"
#include "lang/lex.h"
#include "lang/stcache.h"
#include "lang/xcache.h"
#include "parser.h"

/* ---- Frames ---------------------------------------------------------- */

static frame *top(lang *L) {
  return &L->src.frames[L->src.n_frames - 1];
}

static srcloc loc_of(const frame *f, uint32_t i) {
  srcloc at = {f->file->id, f->file->pos[i]};
  return at;
}

static const char *cond_name(cond_kind k) {
  switch (k) {
  case COND_IF: return "#if";
  case COND_WHILE: return "#while";
  case COND_FOR: return "#for";
  case COND_SWITCH: return "#switch";
  }
  return "#if";
}

/* The chain printed under a message shows this many of the innermost
 * frames and of the outermost ones; a runaway recursion would otherwise
 * print thousands of identical lines. */
#define CHAIN_INNER 6
#define CHAIN_OUTER 3

static void print_frame(FILE *out, const frame *f) {
  char where[512];
  diag_format_loc(f->from, where, sizeof where);
  if (f->kind == FRAME_MACRO)
    fprintf(out, " in macro %s called at %s\n", sym_name(f->macro->name),
            where);
  else
    fprintf(out, " in %s included at %s\n", f->file->name, where);
}

/* Prints the chain of macro calls and includes after a message. */
static void print_chain(void *ud, FILE *out) {
  lang *L = ud;
  int n = L->src.n_frames - 1; /* frames above the main file */
  for (int k = 0; k < n; k++) {
    if (k == CHAIN_INNER && n > CHAIN_INNER + CHAIN_OUTER) {
      fprintf(out, " ... %d more\n", n - CHAIN_INNER - CHAIN_OUTER);
      k = n - CHAIN_OUTER;
    }
    print_frame(out, &L->src.frames[n - k]);
  }
}

void source_init(lang *L) {
  memset(&L->src, 0, sizeof L->src);
  L->src.last = SRCLOC_NONE;
  diag_set_context(print_chain, L);
}

void source_free(lang *L) {
  free(L->src.frames);
  free(L->src.conds);
  memset(&L->src, 0, sizeof L->src);
  diag_set_context(NULL, NULL);
}

static void push_frame(lang *L, frame fr) {
  source *s = &L->src;
  if (s->n_frames == s->cap_frames) {
    s->cap_frames = s->cap_frames ? s->cap_frames * 2 : 16;
    s->frames = xrealloc(s->frames, (size_t)s->cap_frames * sizeof *s->frames);
  }
  fr.cond_base = s->n_conds;
  if (fr.scoped) scope_push();
  s->frames[s->n_frames++] = fr;
}

void source_push_file(lang *L, srcfile *f, srcloc from, bool scoped) {
  frame fr = {.kind = FRAME_FILE,
              .file = f,
              .pos = 0,
              .end = f->n_tok - 1,
              .from = from,
              .scoped = scoped};
  push_frame(L, fr);
}

static void pop_frame(lang *L) {
  source *s = &L->src;
  frame *f = top(L);
  while (s->n_conds > f->cond_base) {
    cond *c = &s->conds[--s->n_conds];
    diag_error(c->loc, "%s has no matching #end", cond_name(c->kind));
  }
  if (f->kind == FRAME_MACRO) s->macro_depth--;
  if (f->kind == FRAME_FILE && s->n_frames > 1) s->include_depth--;
  if (f->scoped) scope_pop();
  s->n_frames--;
}

srcloc source_here(lang *L) {
  if (L->src.n_frames == 0) return L->src.last;
  frame *f = top(L);
  uint32_t i = f->pos < f->end ? f->pos : f->end;
  return loc_of(f, i);
}

/* ---- Raw tokens (inside a directive, no expansion) -------------------- */

/* The kind of the token n places ahead in the current frame, 0 if the
 * frame ends first. */
static int raw_peek(lang *L, uint32_t n) {
  frame *f = top(L);
  return f->pos + n < f->end ? tok_kind(f->file->kind[f->pos + n]) : 0;
}

static int raw_next(lang *L, srcloc *at) {
  frame *f = top(L);
  if (f->pos >= f->end) {
    *at = loc_of(f, f->end);
    return 0;
  }
  *at = loc_of(f, f->pos);
  return tok_kind(f->file->kind[f->pos++]);
}

sym_id source_ident_at(srcloc at) {
  srcfile *f = srcfile_get(at.file);
  const char *p = f->text + at.off;
  return sym_intern(p, lex_ident_len(p));
}

double source_number(const srcfile *f, uint32_t i) {
  uint32_t a = tok_aux(f->kind[i]);
  return a & TOK_INT ? (double)(a & ~(uint32_t)TOK_INT)
         : a         ? f->nums[a - 1]
                     : lex_number(f->text + f->pos[i], NULL);
}

/* The value of a directive's expression: compiled (xcache.h) when it can
 * be, else by a nested parse. */
static bool nested_value(lang *L, int start, value *v, int *term) {
  switch (xc_eval(L, start, v, term)) {
  case XC_DONE: return true;
  case XC_FAIL: return false;
  case XC_NO: break;
  }
  return lang_parse_nested(L, start, v, term);
}

/* Reads the identifier a directive names; reports what it found
 * instead. */
static bool expect_ident(lang *L, const char *directive, sym_id *out,
                         srcloc *at) {
  int k = raw_next(L, at);
  if (k == IDENT) {
    frame *f = top(L);
    uint32_t a = tok_aux(f->file->kind[f->pos - 1]);
    *out = a ? a - 1 : source_ident_at(*at);
    return true;
  }
  if (k >= FIRST_KEYWORD_TOKEN && k <= LAST_KEYWORD_TOKEN)
    diag_error(*at, "%s needs an identifier, but %s is a keyword", directive,
               lex_token_name(k));
  else
    diag_error(*at, "%s needs an identifier here", directive);
  L->aborted = true;
  return false;
}

static bool expect_raw(lang *L, int kind, const char *what) {
  srcloc at;
  if (raw_next(L, &at) == kind) return true;
  diag_error(at, "expected %s", what);
  L->aborted = true;
  return false;
}

/* ---- Conditions ------------------------------------------------------ */

static cond *push_cond(lang *L, cond_kind kind, srcloc at) {
  source *s = &L->src;
  if (s->n_conds == s->cap_conds) {
    s->cap_conds = s->cap_conds ? s->cap_conds * 2 : 16;
    s->conds = xrealloc(s->conds, s->cap_conds * sizeof *s->conds);
  }
  cond *c = &s->conds[s->n_conds++];
  memset(c, 0, sizeof *c);
  c->kind = kind;
  c->loc = at;
  return c;
}

/* The innermost open block of the current frame, or NULL. */
static cond *open_cond(lang *L) {
  source *s = &L->src;
  return s->n_conds > top(L)->cond_base ? &s->conds[s->n_conds - 1] : NULL;
}

/* ( FULL_EXPRESSION ) after #if, #elseif, #while. */
static bool parse_condition(lang *L, srcloc at, bool *truth) {
  value v;
  if (raw_peek(L, 0) != '(') {
    diag_error(source_here(L), "expected '(' after the directive");
    L->aborted = true;
    return false;
  }
  if (!nested_value(L, START_COND, &v, NULL)) return false;
  if (v.kind != VAL_FLOAT) {
    diag_error(at, "a condition must be a float, not a %s",
               value_kind_name((value_kind)v.kind));
    *truth = false;
    return true;
  }
  *truth = expr_truth(v.u.v[0]);
  return true;
}

/* Where skip_block stops: at the block's #end only, also at an #else or
 * #elseif of an #if, or also at a #case, #range or #else of a #switch. */
typedef enum skip_mode { SKIP_TO_END, SKIP_TO_ELSE, SKIP_TO_CLAUSE } skip_mode;

/* Skips the tokens of the current frame up to the directive that ends or
 * divides the block opened at `opened`, counting nested block directives
 * but never braces.  Returns the directive that stopped it (consumed), or
 * 0 when the frame ended first (reported). */
static int scan_block(frame *f, skip_mode mode);

static int skip_block(lang *L, srcloc opened, const char *what,
                      skip_mode mode) {
  frame *f = top(L);
  uint32_t from = f->pos, after;
  int stop;
  if (xc_skip_known(L, f->file, from, (int)mode, &after, &stop) &&
      after <= f->end) {
    f->pos = after;
    return stop;
  }
  stop = scan_block(f, mode);
  if (stop) {
    xc_skip_learn(L, f->file, from, (int)mode, f->pos, stop);
    return stop;
  }
  diag_error(opened, "%s has no matching #end", what);
  L->aborted = true;
  return 0;
}

/* skip_block's scan: the directive that stopped it, or 0 at the end of
 * the frame. */
static int scan_block(frame *f, skip_mode mode) {
  int depth = 0;
  while (f->pos < f->end) {
    int k = tok_kind(f->file->kind[f->pos++]);
    switch (k) {
    case D_IF:
    case D_IFDEF:
    case D_IFNDEF:
    case D_WHILE:
    case D_FOR:
    case D_SWITCH:
    case D_MACRO: depth++; break;
    case D_END:
      if (depth == 0) return D_END;
      depth--;
      break;
    case D_ELSE:
      if (depth == 0 && mode != SKIP_TO_END) return k;
      break;
    case D_ELSEIF:
      if (depth == 0 && mode == SKIP_TO_ELSE) return k;
      break;
    case D_CASE:
    case D_RANGE:
      if (depth == 0 && mode == SKIP_TO_CLAUSE) return k;
      break;
    }
  }
  return 0;
}

/* After a false condition: find the branch to run, if any. */
static void skip_to_branch(lang *L, srcloc at) {
  for (;;) {
    int k = skip_block(L, at, "#if", SKIP_TO_ELSE);
    if (k == D_ELSE) {
      push_cond(L, COND_IF, at);
      return;
    }
    if (k != D_ELSEIF) return;
    bool truth;
    if (!parse_condition(L, at, &truth)) return;
    if (truth) {
      push_cond(L, COND_IF, at);
      return;
    }
  }
}

static void do_if(lang *L, srcloc at) {
  bool truth;
  if (!parse_condition(L, at, &truth)) return;
  if (truth)
    push_cond(L, COND_IF, at);
  else
    skip_to_branch(L, at);
}

static bool array_index(lang *L, const varray *a, sym_id name, srcloc at,
                        size_t *flat, char *desc, size_t desc_size);

/* #ifdef (IDENT) / #ifndef (IDENT), IDENT possibly an array element */
static void do_ifdef(lang *L, bool negate, srcloc at) {
  sym_id s;
  srcloc nat;
  const char *name = negate ? "#ifndef" : "#ifdef";
  if (!expect_raw(L, '(', "'(' after #ifdef")) return;
  if (!expect_ident(L, name, &s, &nat)) return;
  binding *b = sym_lookup(s);
  bool defined = b != NULL;
  if (b && b->val.kind == VAL_ARRAY && raw_peek(L, 0) == '[') {
    /* #ifdef (A[i]): whether that element has a value */
    size_t flat;
    if (!array_index(L, b->val.u.arr, s, nat, &flat, L->undefined_elem,
                     sizeof L->undefined_elem))
      return;
    defined = b->val.u.arr->elem[flat].kind != VAL_NONE;
  }
  if (!expect_raw(L, ')', "')' after the identifier")) return;
  if (defined != negate)
    push_cond(L, COND_IF, at);
  else
    skip_to_branch(L, at);
}

/* #else or #elseif reached while running a branch: the rest up to #end
 * is skipped. */
static void do_else(lang *L, int kind, srcloc at) {
  cond *c = open_cond(L);
  /* reached while running a #switch clause: it falls through, as POV-Ray
   * 3.7 does it (the reference says otherwise; the program wins) */
  if (c && c->kind == COND_SWITCH && kind == D_ELSE) return;
  if (!c || c->kind != COND_IF) {
    diag_error(at, "%s without #if", kind == D_ELSE ? "#else" : "#elseif");
    L->aborted = true;
    return;
  }
  srcloc opened = c->loc;
  L->src.n_conds--;
  skip_block(L, opened, "#if", SKIP_TO_END);
}

static long loop_limit(lang *L) {
  return L->opt->loop_limit > 0 ? L->opt->loop_limit : LANG_LOOP_LIMIT_DEFAULT;
}

static bool count_iteration(lang *L, cond *c) {
  if (++c->iterations <= loop_limit(L)) return true;
  diag_error(c->loc,
             "%s ran more than %ld times (raise the limit with "
             "--max-loop)",
             cond_name(c->kind), loop_limit(L));
  L->aborted = true;
  return false;
}

static void do_while(lang *L, srcloc at) {
  frame *f = top(L);
  uint32_t redo = f->pos;
  bool truth;
  if (!parse_condition(L, at, &truth)) return;
  if (!truth) {
    skip_block(L, at, "#while", SKIP_TO_END);
    return;
  }
  cond *c = push_cond(L, COND_WHILE, at);
  c->redo = redo;
}

/* (with POV-Ray's tolerance: #for (I, 0, 1, 1/100) runs 101 times, its
 * last I a rounding above 1) */
static bool for_continues(const cond *c, double v) {
  return c->step > 0 ? expr_at_most(v, c->end) : expr_at_most(c->end, v);
}

/* #for (IDENT, START, END [, STEP]) */
static void do_for(lang *L, srcloc at) {
  sym_id s;
  srcloc nat;
  if (!expect_raw(L, '(', "'(' after #for")) return;
  if (!expect_ident(L, "#for", &s, &nat)) return;
  if (raw_peek(L, 0) == ',') top(L)->pos++; /* optional, as in POV-Ray */
  value r;
  if (!nested_value(L, START_FOR, &r, NULL)) return;
  double start = r.u.v[0], end = r.u.v[1], step = r.dim > 2 ? r.u.v[2] : 1;
  if (step == 0) {
    diag_error(at, "#for with a step of 0 would never end");
    L->aborted = true;
    return;
  }
  sym_local(s, value_float(start), nat);
  cond probe = {.step = step, .end = end};
  if (!for_continues(&probe, start)) {
    skip_block(L, at, "#for", SKIP_TO_END);
    return;
  }
  cond *c = push_cond(L, COND_FOR, at);
  c->redo = top(L)->pos;
  c->var = s;
  c->end = end;
  c->step = step;
}

static void do_end(lang *L, srcloc at) {
  cond *c = open_cond(L);
  if (!c) {
    diag_error(at, "#end without an open #if, #while, #for or #macro");
    L->aborted = true;
    return;
  }
  frame *f = top(L);
  switch (c->kind) {
  case COND_IF:
  case COND_SWITCH: L->src.n_conds--; return;
  case COND_WHILE: {
    if (!count_iteration(L, c)) return;
    uint32_t after = f->pos;
    f->pos = c->redo;
    bool truth;
    srcloc opened = c->loc;
    if (!parse_condition(L, opened, &truth)) return;
    if (!truth) {
      f->pos = after;
      L->src.n_conds--;
    }
    return;
  }
  case COND_FOR: {
    if (!count_iteration(L, c)) return;
    binding *b = sym_lookup(c->var);
    if (!b || b->val.kind != VAL_FLOAT) {
      diag_error(at, "the #for loop variable %s is no longer a float",
                 sym_name(c->var));
      L->aborted = true;
      return;
    }
    double v = b->val.u.v[0] + c->step;
    b->val = value_float(v);
    if (for_continues(c, v))
      f->pos = c->redo;
    else
      L->src.n_conds--;
    return;
  }
  }
}

/* ---- #switch --------------------------------------------------------- */

/* Equal for #case, as POV-Ray compares them (reference 3.3.2.6.4). */
#define CASE_EPSILON 1e-10

static bool parse_float_in_parens(lang *L, srcloc at, double *v) {
  if (raw_peek(L, 0) != '(') {
    diag_error(source_here(L), "expected '(' after the directive");
    L->aborted = true;
    return false;
  }
  value r;
  if (!nested_value(L, START_COND, &r, NULL)) return false;
  *v = expr_get_float(L, &r, at, "the value");
  return true;
}

/* #case (V) or #range (LO, HI) just read: does its clause run? */
static bool clause_matches(lang *L, int kind, srcloc at, double tested,
                           bool *ok) {
  *ok = false;
  if (kind == D_CASE) {
    double v;
    if (!parse_float_in_parens(L, at, &v)) return false;
    *ok = true;
    return fabs(v - tested) < CASE_EPSILON;
  }
  value r;
  if (raw_peek(L, 0) != '(') {
    diag_error(source_here(L), "expected '(' after #range");
    L->aborted = true;
    return false;
  }
  if (!nested_value(L, START_RANGE, &r, NULL)) return false;
  *ok = true;
  return r.u.v[0] <= tested && tested <= r.u.v[1];
}

/* Skips a parenthesised condition without evaluating it. */
static void skip_parens(lang *L, srcloc at) {
  frame *f = top(L);
  if (f->pos >= f->end || tok_kind(f->file->kind[f->pos]) != '(') {
    diag_error(at, "expected '(' after the directive");
    L->aborted = true;
    return;
  }
  int depth = 0;
  while (f->pos < f->end) {
    int k = tok_kind(f->file->kind[f->pos++]);
    if (k == '(') depth++;
    if (k == ')' && --depth == 0) return;
  }
}

/* Skips to the next clause of the open #switch that matches, or past its
 * #end when none does. */
static void next_clause(lang *L) {
  cond *c = open_cond(L);
  srcloc opened = c->loc;
  double tested = c->value;
  for (;;) {
    srcloc at = source_here(L);
    int k = skip_block(L, opened, "#switch", SKIP_TO_CLAUSE);
    if (k == 0) return;
    if (k == D_END) {
      L->src.n_conds--;
      return;
    }
    if (k == D_ELSE) return;
    bool ok;
    bool match = clause_matches(L, k, at, tested, &ok);
    if (!ok || match) return;
  }
}

static void do_switch(lang *L, srcloc at) {
  double v;
  if (!parse_float_in_parens(L, at, &v)) return;
  cond *c = push_cond(L, COND_SWITCH, at);
  c->value = v;
  next_clause(L);
}

/* #case or #range reached while running a clause: without a #break the
 * clause falls through into the next one whatever its condition, as
 * POV-Ray 3.7 does it; the condition is skipped unread. */
static void do_case(lang *L, int kind, srcloc at) {
  cond *c = open_cond(L);
  if (!c || c->kind != COND_SWITCH) {
    diag_error(at, "%s outside #switch", kind == D_CASE ? "#case" : "#range");
    L->aborted = true;
    return;
  }
  skip_parens(L, at);
}

/* #break leaves the innermost #switch, #while or #for (skipping to its
 * #end), or else ends the macro it is in. */
static void do_break(lang *L, srcloc at) {
  source *s = &L->src;
  frame *f = top(L);
  uint32_t i = s->n_conds;
  while (i > f->cond_base && s->conds[i - 1].kind == COND_IF) i--;
  if (i > f->cond_base) {
    cond target = s->conds[i - 1];
    int levels = (int)(s->n_conds - (i - 1));
    s->n_conds = i - 1;
    for (int k = 0; k < levels; k++)
      if (skip_block(L, target.loc, cond_name(target.kind), SKIP_TO_END) == 0)
        return;
    return;
  }
  if (f->kind == FRAME_MACRO) {
    s->n_conds = f->cond_base;
    f->pos = f->end;
    return;
  }
  diag_error(at, "#break outside #switch, #while, #for or #macro");
  L->aborted = true;
}

/* ---- Declarations ---------------------------------------------------- */

/* NAME[i][j]...: reads one index per dimension (each a nested parse up
 * to its ']') and gives the element's place in the flat array. */
static bool array_index(lang *L, const varray *a, sym_id name, srcloc at,
                        size_t *flat, char *desc, size_t desc_size) {
  size_t idx = 0;
  int len = snprintf(desc, desc_size, "%s", sym_name(name));
  for (int d = 0; d < a->ndims; d++) {
    if (raw_peek(L, 0) != '[') {
      diag_error(source_here(L),
                 "%s has %d dimensions: give an index for "
                 "each",
                 sym_name(name), a->ndims);
      L->aborted = true;
      return false;
    }
    top(L)->pos++;
    srcloc iat = source_here(L);
    value v;
    if (!nested_value(L, START_INDEX, &v, NULL)) return false;
    double i = expr_get_float(L, &v, iat, "an array index");
    if (!(i >= 0 && i < a->dims[d])) {
      diag_error(iat,
                 "index %g is out of range for %s: dimension %d has "
                 "%u elements (0 to %u)",
                 i, sym_name(name), d + 1, a->dims[d], a->dims[d] - 1);
      L->aborted = true;
      return false;
    }
    if (len < (int)desc_size)
      len += snprintf(desc + len, desc_size - (size_t)len, "[%u]", (unsigned)i);
    idx = idx * a->dims[d] + (size_t)i;
  }
  if (raw_peek(L, 0) == '[') {
    diag_error(source_here(L), "%s has only %d dimension%s", sym_name(name),
               a->ndims, a->ndims == 1 ? "" : "s");
    L->aborted = true;
    return false;
  }
  (void)at;
  *flat = idx;
  return true;
}

/* After a declared string or block, an optional ';'; after a number, a
 * vector or a colour, whose ';' the grammar took, one more (POV-Ray reads
 * #declare A = 1;; and so #local P = M(); for a macro whose body is
 * "expression;").  It may follow the call of a macro that gave the value:
 * the frames that the value used up (the macro's body) are left first.
 * frames: how many frames there were when the declaration began. */
static void skip_optional_semicolon(lang *L, int frames) {
  while (L->src.n_frames > frames && top(L)->pos >= top(L)->end) pop_frame(L);
  /* a declaration that ends a macro's body: its ';' may follow the call
     (POV-Lab writes M(Name); for a macro that declares Name), as the
     token stream goes on there; the macro's frame is left as it ends */
  int i = L->src.n_frames - 1;
  while (i > 0 && L->src.frames[i].kind == FRAME_MACRO &&
         L->src.frames[i].pos >= L->src.frames[i].end)
    i--;
  frame *f = &L->src.frames[i];
  if (f->pos < f->end && tok_kind(f->file->kind[f->pos]) == ';') f->pos++;
}

/* #declare T = texture {...} texture {...}: each further texture is a
 * layer on top of the ones before (POV-Ray reads them in its #declare
 * and links them); the frames the value used up are left first, as for
 * the ';' after it. */
static bool declare_layers(lang *L, value *v, int frames) {
  for (;;) {
    if (v->kind != VAL_TEXTURE) return true;
    while (L->src.n_frames > frames && top(L)->pos >= top(L)->end) pop_frame(L);
    if (raw_peek(L, 0) != K_TEXTURE) return true;
    srcloc at = source_here(L);
    value layer;
    if (!lang_parse_nested(L, START_DECL, &layer, NULL)) return false;
    *v = evtex_layer_value(L, *v, layer, at);
  }
}

/* #declare NAME[i]... = VALUE: assigns one element of an array. */
static void declare_element(lang *L, sym_id s, srcloc nat) {
  binding *b = sym_lookup(s);
  if (!b || b->val.kind != VAL_ARRAY) {
    diag_error(nat, "%s is not an array", sym_name(s));
    L->aborted = true;
    return;
  }
  varray *a = b->val.u.arr;
  size_t flat;
  char desc[128];
  if (!array_index(L, a, s, nat, &flat, desc, sizeof desc)) return;
  if (!expect_raw(L, '=', "'=' after the array element")) return;
  value v;
  int frame = L->src.n_frames;
  if (!nested_value(L, START_DECL, &v, NULL)) return;
  if (!declare_layers(L, &v, frame)) return;
  skip_optional_semicolon(L, frame);
  if (v.kind == VAL_NONE) return;
  /* POV-Ray's arrays hold one kind of value: the first one stored */
  for (size_t i = 0; i < a->n; i++) {
    const value *e = &a->elem[i];
    if (e->kind == VAL_NONE) continue;
    if (!value_same_kind(e, &v)) {
      diag_error(nat, "cannot store a %s in %s: its elements are %ss",
                 value_kind_name((value_kind)v.kind), desc,
                 value_kind_name((value_kind)e->kind));
      L->aborted = true;
      return;
    }
    break;
  }
  a->elem[flat] = value_plain(v);
}

static void do_declare(lang *L, bool local, srcloc at) {
  (void)at;
  sym_id s;
  srcloc nat;
  const char *name = local ? "#local" : "#declare";
  const char *deprecated = NULL;
  bool once = false;
  if (raw_peek(L, 0) == K_DEPRECATED) {
    top(L)->pos++;
    if (raw_peek(L, 0) == K_ONCE) {
      top(L)->pos++;
      once = true;
    }
    value msg;
    if (!lang_parse_nested(L, START_STRING, &msg, NULL)) return;
    deprecated = msg.u.str->s;
  }
  if (!expect_ident(L, name, &s, &nat)) return;
  binding *old = sym_lookup(s);
  if (old && old->deprecated &&
      !(old->deprecated_once && old->deprecated_shown)) {
    /* POV-Ray: declaring it again is a use, and it stays deprecated */
    diag_warning(nat, "%s", old->deprecated);
    old->deprecated_shown = true;
  }
  if (raw_peek(L, 0) == '[') {
    declare_element(L, s, nat);
    return;
  }
  if (!expect_raw(L, '=', "'=' after the identifier")) return;
  value v;
  int frame = L->src.n_frames;
  /* the scope the #local is read in: a value that a macro gives ends
     inside the macro's own scope */
  uint32_t level = scope_level();
  sym_id outer = L->declaring;
  srcloc outer_at = L->declaring_at;
  int outer_nesting = L->declaring_nesting;
  L->declaring = s, L->declaring_at = nat;
  L->declaring_nesting = L->nesting + 1;
  bool got = nested_value(L, START_DECL, &v, NULL);
  L->declaring = outer, L->declaring_at = outer_at;
  L->declaring_nesting = outer_nesting;
  if (!got) return;
  if (!declare_layers(L, &v, frame)) return;
  skip_optional_semicolon(L, frame);
  if (v.kind == VAL_NONE) return;
  if (local)
    sym_local_at(s, v, nat, level);
  else
    sym_declare(s, v, nat);
  if (deprecated) {
    binding *b = sym_lookup(s);
    b->deprecated = deprecated;
    b->deprecated_once = once;
    b->deprecated_shown = false;
  }
}

/* #default { texture | pigment | finish } */
static void do_default(lang *L, srcloc at) {
  (void)at;
  value v;
  lang_parse_nested(L, START_DEFAULT, &v, NULL);
}

static void do_undef(lang *L, srcloc at) {
  (void)at;
  sym_id s;
  srcloc nat;
  if (!expect_ident(L, "#undef", &s, &nat)) return;
  if (!sym_undef(s))
    diag_warning(nat, "#undef %s: it was not declared", sym_name(s));
}

static void do_version(lang *L, srcloc at) {
  value v;
  if (!lang_parse_nested(L, START_FLOAT, &v, NULL)) return;
  if (v.kind != VAL_FLOAT) {
    diag_error(at, "#version needs a float");
    return;
  }
  L->version = v.u.v[0];
  L->version_set = true;
}

static void do_message(lang *L, int kind, srcloc at) {
  value v;
  if (!lang_parse_nested(L, START_STRING, &v, NULL)) return;
  const char *text = v.u.str->s;
  switch (kind) {
  case D_DEBUG:
  case D_RENDER:     /* POV-Ray's render and statistics streams: on the */
  case D_STATISTICS: /* console like the debug stream, and so here */
    /* after an error, values may be stand-ins: printing them would mislead */
    if (diag_error_count() == 0)
      fputs(text, L->opt->debug_out ? L->opt->debug_out : stderr);
    break;
  case D_WARNING: diag_warning(at, "%s", text); break;
  default:
    diag_error(at, "%s", text);
    L->aborted = true;
    break;
  }
}

/* ---- File input and output ------------------------------------------- */

static vfile *file_of(lang *L, const char *directive, srcloc *at) {
  sym_id s;
  if (!expect_ident(L, directive, &s, at)) return NULL;
  binding *b = sym_lookup(s);
  if (!b || b->val.kind != VAL_FILE || !b->val.u.file->fp) {
    diag_error(*at, "%s: %s is not an open file", directive, sym_name(s));
    L->aborted = true;
    return NULL;
  }
  return b->val.u.file;
}

static void close_file(lang *L, vfile *f, sym_id handle) {
  if (f->fp) fclose(f->fp);
  f->fp = NULL;
  sym_undef(handle);
  (void)L;
}

/* #fopen HANDLE "name" read | write | append */
static void do_fopen(lang *L, srcloc at) {
  sym_id s;
  srcloc nat;
  if (!expect_ident(L, "#fopen", &s, &nat)) return;
  value name;
  if (!lang_parse_nested(L, START_STRING, &name, NULL)) return;
  srcloc mat;
  int mode = raw_next(L, &mat);
  if (mode != K_READ && mode != K_WRITE && mode != K_APPEND) {
    diag_error(mat, "#fopen needs read, write or append after the file name");
    L->aborted = true;
    return;
  }
  if (L->opt->no_file_access) {
    diag_error(at, "#fopen is turned off");
    L->aborted = true;
    return;
  }
  const char *path = name.u.str->s;
  const char *dirs[66];
  int n = 0;
  dirs[n++] = L->src.scene_dir ? L->src.scene_dir : ".";
  dirs[n++] = ".";
  for (int i = 0; i < L->opt->n_io_paths && n < 66; i++)
    dirs[n++] = L->opt->io_paths[i];
  if (!fileio_allowed(path, dirs, n)) {
    diag_error(at,
               "#fopen \"%s\": scenes may use files only in their own "
               "folder and the current one (allow more with --io-path)",
               path);
    L->aborted = true;
    return;
  }
  FILE *fp = fopen(path, mode == K_READ ? "r" : mode == K_WRITE ? "w" : "a");
  if (!fp) {
    diag_error(at, "#fopen: cannot open \"%s\": %s", path, strerror(errno));
    L->aborted = true;
    return;
  }
  vfile *f = ARENA_NEW(L->mem, vfile);
  f->fp = fp;
  f->path = arena_strndup(L->mem, path, strlen(path));
  f->mode = mode == K_READ    ? VFILE_READ
            : mode == K_WRITE ? VFILE_WRITE
                              : VFILE_APPEND;
  f->line = 1;
  L->files = xrealloc(L->files, (size_t)(L->n_files + 1) * sizeof *L->files);
  L->files[L->n_files++] = f;
  value v = {.kind = VAL_FILE};
  v.u.file = f;
  sym_declare(s, v, nat);
}

/* #fclose HANDLE: POV-Ray says nothing when HANDLE is not an open file
 * (#read closes a file at its end, and scenes close it again). */
static void do_fclose(lang *L, srcloc at) {
  (void)at;
  sym_id s;
  srcloc nat;
  if (!expect_ident(L, "#fclose", &s, &nat)) return;
  binding *b = sym_lookup(s);
  if (b && b->val.kind == VAL_FILE && b->val.u.file->fp)
    close_file(L, b->val.u.file, s);
}

/* Stores a value read into NAME: a new name becomes global; an existing
 * one keeps its place but not a different kind. */
static bool store_read(lang *L, sym_id s, value v, srcloc at) {
  binding *b = sym_lookup(s);
  if (!b) {
    sym_declare(s, v, at);
    return true;
  }
  if (b->val.kind != v.kind) {
    diag_error(at, "#read: %s is a %s, but the file holds a %s", sym_name(s),
               value_kind_name((value_kind)b->val.kind),
               value_kind_name((value_kind)v.kind));
    L->aborted = true;
    return false;
  }
  b->val = v;
  return true;
}

/* #read (HANDLE, NAME [, NAME]...) */
static void do_read(lang *L, srcloc at) {
  if (!expect_raw(L, '(', "'(' after #read")) return;
  srcloc hat;
  vfile *f = file_of(L, "#read", &hat);
  if (!f) return;
  sym_id handle = source_ident_at(hat);
  if (f->mode != VFILE_READ) {
    diag_error(hat, "#read: %s was opened for writing", sym_name(handle));
    L->aborted = true;
    return;
  }
  for (;;) {
    srcloc sat;
    int sep = raw_next(L, &sat);
    if (sep == ')') break;
    if (sep != ',') {
      diag_error(sat, "expected ',' or ')' in #read");
      L->aborted = true;
      return;
    }
    sym_id var;
    srcloc vat;
    if (!expect_ident(L, "#read", &var, &vat)) return;
    if (!f->fp) continue; /* the end came: the rest stay as they are */
    value v;
    char err[128];
    read_result r = fileio_read(L, f, &v, err, sizeof err);
    if (r == READ_BAD) {
      diag_error(at, "#read: %s:%d: %s", f->path, f->line, err);
      L->aborted = true;
      return;
    }
    if (r == READ_END) {
      close_file(L, f, handle);
      continue;
    }
    if (!store_read(L, var, v, vat)) return;
  }
  /* POV-Ray closes the file as soon as nothing is left, so that
   * #while (defined(F)) loops stop after the last item */
  if (f->fp && fileio_at_end(f)) close_file(L, f, handle);
}

/* Binary word types of #write (reference 3.3.2.3.4). */
static bool binary_kind(int k) {
  return k == K_UINT8 || k == K_SINT8 || k == K_UINT16BE || k == K_UINT16LE ||
         k == K_SINT16BE || k == K_SINT16LE || k == K_SINT32BE ||
         k == K_SINT32LE;
}

static void write_binary(FILE *fp, int kind, double v) {
  double lo, hi;
  int bytes;
  bool big = kind == K_UINT16BE || kind == K_SINT16BE || kind == K_SINT32BE;
  switch (kind) {
  case K_UINT8: lo = 0, hi = 255, bytes = 1; break;
  case K_SINT8: lo = -128, hi = 127, bytes = 1; break;
  case K_UINT16BE:
  case K_UINT16LE: lo = 0, hi = 65535, bytes = 2; break;
  case K_SINT16BE:
  case K_SINT16LE: lo = -32768, hi = 32767, bytes = 2; break;
  default: lo = -2147483648.0, hi = 2147483647.0, bytes = 4; break;
  }
  double r = floor(v + 0.5);
  if (r < lo) r = lo;
  if (r > hi) r = hi;
  uint32_t u = (uint32_t)value_to_long(r);
  for (int i = 0; i < bytes; i++) {
    int shift = big ? 8 * (bytes - 1 - i) : 8 * i;
    fputc((int)((u >> shift) & 0xff), fp);
  }
}

/* #write (HANDLE, [WORD_TYPE] ITEM [, ITEM]...) */
static void do_write(lang *L, srcloc at) {
  (void)at;
  if (!expect_raw(L, '(', "'(' after #write")) return;
  srcloc hat;
  vfile *f = file_of(L, "#write", &hat);
  if (!f) return;
  if (f->mode == VFILE_READ) {
    diag_error(hat, "#write: %s was opened for reading",
               sym_name(source_ident_at(hat)));
    L->aborted = true;
    return;
  }
  /* the comma after the file is optional, as in POV-Ray */
  if (raw_peek(L, 0) == ',') top(L)->pos++;
  for (;;) {
    /* a word type applies up to the next comma */
    int binary = 0;
    if (binary_kind(raw_peek(L, 0))) {
      srcloc bat;
      binary = raw_next(L, &bat);
    }
    value v;
    int term;
    if (!lang_parse_nested(L, START_ARG, &v, &term)) return;
    if (diag_error_count() > 0) {
      /* after an error, values may be stand-ins: the file is left alone */
    } else if (binary && v.kind == VAL_FLOAT)
      write_binary(f->fp, binary, v.u.v[0]);
    else if (binary && value_is_numeric(&v))
      for (int i = 0; i < v.dim; i++) write_binary(f->fp, binary, v.u.v[i]);
    else
      fileio_write(f, &v);
    if (term == ')') break;
  }
}

/* ---- Include --------------------------------------------------------- */

static bool readable(const char *path) {
  return access(path, R_OK) == 0;
}

/* Looks for name in the scene's folder, each +L path and the installed
 * include folder, in that order; a name without an extension is also
 * tried with ".inc", as POV-Ray does. */
static char *find_include(lang *L, const char *name) {
  if (name[0] == '/') return readable(name) ? xstrdup(name) : NULL;
  const char *dirs[64];
  int n = 0;
  dirs[n++] = L->src.scene_dir ? L->src.scene_dir : ".";
  for (int i = 0; i < L->opt->n_include_paths && n < 63; i++)
    dirs[n++] = L->opt->include_paths[i];
  if (L->opt->install_include_dir && n < 64)
    dirs[n++] = L->opt->install_include_dir;
  const char *base = strrchr(name, '/');
  bool has_ext = strchr(base ? base : name, '.') != NULL;
  size_t cap = strlen(name) + 8;
  for (int i = 0; i < n; i++)
    cap = strlen(dirs[i]) + strlen(name) + 8 > cap
              ? strlen(dirs[i]) + strlen(name) + 8
              : cap;
  char *path = xmalloc(cap);
  for (int ext = 0; ext < (has_ext ? 1 : 2); ext++) {
    for (int i = 0; i < n; i++) {
      snprintf(path, cap, "%s/%s%s", dirs[i], name, ext ? ".inc" : "");
      if (readable(path)) return path;
    }
  }
  free(path);
  return NULL;
}

static void do_include(lang *L, srcloc at) {
  value v;
  if (!lang_parse_nested(L, START_STRING, &v, NULL)) return;
  if (L->opt->no_file_access) {
    diag_error(at, "#include is turned off");
    L->aborted = true;
    return;
  }
  const char *name = v.u.str->s;
  if (L->src.include_depth >= LANG_MAX_INCLUDE_DEPTH) {
    diag_error(at,
               "includes nested more than %d deep (does \"%s\" include "
               "itself?)",
               LANG_MAX_INCLUDE_DEPTH, name);
    L->aborted = true;
    return;
  }
  char *path = find_include(L, name);
  if (!path) {
    diag_error(at,
               "cannot find include file \"%s\" (looked in the scene's "
               "folder, the +L folders and scry's include folder)",
               name);
    L->aborted = true;
    return;
  }
  srcfile *f = srcfile_load(path, path);
  if (!f) {
    diag_error(at, "cannot read include file \"%s\": %s", path,
               strerror(errno));
    free(path);
    L->aborted = true;
    return;
  }
  free(path);
  if (!f->lexed_ok) {
    L->aborted = true;
    return;
  }
  L->src.include_depth++;
  source_push_file(L, f, at, true);
}

/* ---- Macros ---------------------------------------------------------- */

/* #macro NAME ( [PARAM [, PARAM]...] ) BODY #end */
static void do_macro(lang *L, srcloc at) {
  sym_id name;
  srcloc nat;
  if (!expect_ident(L, "#macro", &name, &nat)) return;
  if (!expect_raw(L, '(', "'(' after the macro's name")) return;
  sym_id params[256];
  int n = 0;
  if (raw_peek(L, 0) == ')') {
    top(L)->pos++;
  } else {
    for (;;) {
      sym_id p;
      srcloc pat;
      if (!expect_ident(L, "a macro parameter", &p, &pat)) return;
      if (n == 256) {
        diag_error(pat, "a macro takes at most 256 parameters");
        L->aborted = true;
        return;
      }
      params[n++] = p;
      srcloc sep_at;
      int sep = raw_next(L, &sep_at);
      if (sep == ')') break;
      if (sep == IDENT) { /* POV-Ray takes the comma as optional */
        top(L)->pos--;
        continue;
      }
      if (sep != ',') {
        diag_error(sep_at, "expected ',' or ')' in the macro's parameters");
        L->aborted = true;
        return;
      }
      if (raw_peek(L, 0) == ')') { /* a trailing comma, as POV-Ray allows */
        top(L)->pos++;
        break;
      }
    }
  }
  frame *f = top(L);
  uint32_t body = f->pos;
  if (skip_block(L, at, "#macro", SKIP_TO_END) != D_END) return;
  macro_def *m = ARENA_NEW(L->mem, macro_def);
  m->name = name;
  m->n_params = n;
  m->params = arena_dup(L->mem, params, sizeof *params * (size_t)(n ? n : 1));
  m->file = f->file;
  m->body = body;
  m->end = f->pos - 1; /* the #end token */
  m->loc = nat;
  value v = {.kind = VAL_MACRO};
  v.u.macro = m;
  sym_declare(name, v, nat);
}

typedef struct macro_arg {
  value val;
  binding *ref; /* by reference: the caller's binding */
} macro_arg;

/* One argument: a lone declared identifier is passed by reference, as in
 * POV-Ray; anything else is parsed as a value.  *term is ',' or ')'. */
static bool parse_macro_arg(lang *L, macro_arg *a, int *term) {
  int next = raw_peek(L, 1);
  if (raw_peek(L, 0) == IDENT && (next == ',' || next == ')')) {
    srcloc at;
    raw_next(L, &at);
    binding *b = sym_lookup(source_ident_at(at));
    if (b && b->val.kind != VAL_MACRO) {
      a->ref = b;
      a->val = b->val;
      raw_next(L, &at);
      *term = next;
      return true;
    }
    top(L)->pos--;
  }
  a->ref = NULL;
  return nested_value(L, START_ARG, &a->val, term);
}

/* After argument n of a call of m with no comma after it: is the next
 * token one that may begin another argument?  Reported when not. */
static bool more_args(lang *L, const macro_def *m, int n) {
  /* the argument may have read to the end of the input (a directive in
     it, then nothing): no frame is left */
  bool ended = !L->pending_token && L->src.n_frames == 0;
  int k = L->pending_token ? L->pending_token : ended ? 0 : raw_peek(L, 0);
  if (!ended && k != ';' && k != '}' && k != ']') return true;
  srcloc at = L->pending_token ? L->pending_loc
              : ended          ? L->src.last
                               : loc_of(top(L), top(L)->pos);
  diag_error(at, "expected ',' or ')' after argument %d of macro %s", n,
             sym_name(m->name));
  L->aborted = true;
  return false;
}

static void call_macro(lang *L, const macro_def *m, srcloc at) {
  if (raw_peek(L, 0) != '(') {
    diag_error(at, "macro %s needs its arguments: %s(...)", sym_name(m->name),
               sym_name(m->name));
    L->aborted = true;
    return;
  }
  top(L)->pos++;
  /* most macros take a few arguments: those need no allocation */
  macro_arg few[8];
  macro_arg *args =
      m->n_params < 8 ? few : xcalloc((size_t)(m->n_params + 1), sizeof *args);
  int n = 0;
  if (raw_peek(L, 0) == ')') {
    top(L)->pos++;
  } else {
    for (;;) {
      macro_arg a;
      int term;
      if (!parse_macro_arg(L, &a, &term)) {
        if (args != few) free(args);
        return;
      }
      if (n < m->n_params) args[n] = a;
      n++;
      if (term == ')') break;
      /* term 0: no comma before the next argument, which POV-Ray allows;
         but what follows must be one */
      if (term == 0 && !more_args(L, m, n)) {
        if (args != few) free(args);
        return;
      }
      if (term == ',' && raw_peek(L, 0) == ')') { /* a trailing comma */
        top(L)->pos++;
        break;
      }
    }
  }
  if (n != m->n_params) {
    diag_error(at, "macro %s takes %d argument%s, not %d", sym_name(m->name),
               m->n_params, m->n_params == 1 ? "" : "s", n);
    diag_note(m->loc, "%s is defined here", sym_name(m->name));
    if (args != few) free(args);
    L->aborted = true;
    return;
  }
  if (L->src.macro_depth >= LANG_MAX_MACRO_DEPTH) {
    diag_error(at,
               "macros nested more than %d deep (runaway recursion in "
               "%s?)",
               LANG_MAX_MACRO_DEPTH, sym_name(m->name));
    if (args != few) free(args);
    L->aborted = true;
    return;
  }
  long call_limit =
      L->opt->call_limit > 0 ? L->opt->call_limit : LANG_CALL_LIMIT_DEFAULT;
  if (++L->src.macro_calls > call_limit) {
    diag_error(at,
               "more than %ld macro calls (a recursion that branches, in "
               "%s?); raise the limit with --max-calls",
               call_limit, sym_name(m->name));
    if (args != few) free(args);
    L->aborted = true;
    return;
  }
  frame fr = {.kind = FRAME_MACRO,
              .file = m->file,
              .pos = m->body,
              .end = m->end,
              .from = at,
              .scoped = true,
              .macro = m};
  push_frame(L, fr);
  L->src.macro_depth++;
  for (int i = 0; i < n; i++) {
    if (args[i].ref)
      sym_bind_ref(m->params[i], args[i].ref, at);
    else
      sym_local(m->params[i], args[i].val, at);
  }
  if (args != few) free(args);
}

/* ---- Function bodies ------------------------------------------------- */

static int keyword_param_slot(int kind) {
  switch (kind) {
  case K_X: return 0;
  case K_Y: return 1;
  case K_Z: return 2;
  case K_U: return 3;
  case K_V: return 4;
  case K_T: return 5;
  default: return -1;
  }
}

/* Binds parameter number index by the raw token at `at`: a name, or one
 * of x y z u v t (x is u and y is v). */
static bool bind_param(lang *L, fn_ctx *c, int kind, srcloc at, int index) {
  int slot = keyword_param_slot(kind);
  if (slot >= 0) {
    c->kw_param[slot] = index;
    if (slot == 0 || slot == 3) c->kw_param[slot == 0 ? 3 : 0] = index;
    if (slot == 1 || slot == 4) c->kw_param[slot == 1 ? 4 : 1] = index;
    return true;
  }
  if (kind != IDENT) {
    diag_error(at, "a function parameter must be a name or x, y, z, u, v, t");
    L->aborted = true;
    return false;
  }
  value v = value_float(index);
  v.kind = VAL_FNPARAM;
  sym_local(source_ident_at(at), v, at);
  return true;
}

/* `function` was just delivered: read its parameter list, if any, and
 * open the scope in which the body's identifiers are its parameters. */
static void begin_function(lang *L, srcloc at) {
  if (L->n_fns == LANG_MAX_FN_NESTING) {
    diag_error(at, "functions nested more than %d deep", LANG_MAX_FN_NESTING);
    L->aborted = true;
    return;
  }
  fn_ctx *c = &L->fns[L->n_fns++];
  memset(c, 0, sizeof *c);
  for (int i = 0; i < 6; i++) c->kw_param[i] = -1;
  scope_push();
  if (raw_peek(L, 0) != '(') {
    c->kw_param[0] = c->kw_param[3] = 0;
    c->kw_param[1] = c->kw_param[4] = 1;
    c->kw_param[2] = 2;
    c->n_params = c->n_locals = 3;
    return;
  }
  top(L)->pos++;
  for (;;) {
    srcloc pat;
    int k = raw_next(L, &pat);
    if (c->n_params == FN_MAX_PARAMS) {
      diag_error(pat, "a function takes at most %d parameters", FN_MAX_PARAMS);
      L->aborted = true;
      return;
    }
    if (!bind_param(L, c, k, pat, c->n_params)) return;
    c->n_params++;
    int sep = raw_peek(L, 0);
    if (sep == ')' || sep == ',') top(L)->pos++;
    if (sep == ')') break;
    /* the comma is optional, as in POV-Ray: function(x y) { } */
    if (sep != ',' && sep != IDENT && keyword_param_slot(sep) < 0) {
      raw_next(L, &pat);
      diag_error(pat, "expected ',' or ')' in the function's parameters");
      L->aborted = true;
      return;
    }
  }
  c->n_locals = c->n_params;
}

/* sum(VAR, ...) and prod(VAR, ...): VAR is one more local of the body. */
static void bind_loop_variable(lang *L) {
  fn_ctx *c = &L->fns[L->n_fns - 1];
  if (raw_peek(L, 0) != '(' || raw_peek(L, 1) != IDENT) return;
  if (c->n_locals == FN_MAX_LOCALS) return;
  frame *f = top(L);
  srcloc at = loc_of(f, f->pos + 1);
  value v = value_float(c->n_locals++);
  v.kind = VAL_FNPARAM;
  sym_local(source_ident_at(at), v, at);
}

static void track_function_braces(lang *L, int kind) {
  if (L->n_fns == 0) return;
  fn_ctx *c = &L->fns[L->n_fns - 1];
  if (c->closed) return;
  if (kind == '{') c->brace_depth++;
  if (kind == '}' && --c->brace_depth == 0) c->closed = true;
}

void source_settle(lang *L) {
  while (L->n_fns && L->fns[L->n_fns - 1].closed) {
    L->n_fns--;
    scope_pop();
  }
}

/* ---- Delivery -------------------------------------------------------- */

/* A declaration-like directive in the frame where a #declare value is
 * still being read means that value never got its ';' (a macro's body
 * may declare things inside a value, but runs in a frame of its own). */
static void note_missing_semicolon(lang *L, int kind, srcloc at) {
  nested_parse *np = &L->parses[L->nesting];
  bool stmt = kind == D_DECLARE || kind == D_LOCAL || kind == D_MACRO ||
              kind == D_INCLUDE || kind == D_VERSION || kind == D_UNDEF;
  if (stmt && L->nesting > 0 && np->start == START_DECL &&
      np->frame == L->src.n_frames - 1 && !np->suspect) {
    np->suspect = true;
    np->suspect_at = at;
  }
}

static void directive(lang *L, int kind, srcloc at) {
  note_missing_semicolon(L, kind, at);
  switch (kind) {
  case D_DECLARE: do_declare(L, false, at); return;
  case D_LOCAL: do_declare(L, true, at); return;
  case D_UNDEF: do_undef(L, at); return;
  case D_INCLUDE: do_include(L, at); return;
  case D_VERSION: do_version(L, at); return;
  case D_IF: do_if(L, at); return;
  case D_IFDEF: do_ifdef(L, false, at); return;
  case D_IFNDEF: do_ifdef(L, true, at); return;
  case D_ELSE:
  case D_ELSEIF: do_else(L, kind, at); return;
  case D_END: do_end(L, at); return;
  case D_WHILE: do_while(L, at); return;
  case D_FOR: do_for(L, at); return;
  case D_MACRO: do_macro(L, at); return;
  case D_SWITCH: do_switch(L, at); return;
  case D_CASE:
  case D_RANGE: do_case(L, kind, at); return;
  case D_BREAK: do_break(L, at); return;
  case D_DEFAULT: do_default(L, at); return;
  case D_FOPEN: do_fopen(L, at); return;
  case D_FCLOSE: do_fclose(L, at); return;
  case D_READ: do_read(L, at); return;
  case D_WRITE: do_write(L, at); return;
  case D_DEBUG:
  case D_RENDER:
  case D_STATISTICS:
  case D_WARNING:
  case D_ERROR: do_message(L, kind, at); return;
  }
  diag_error(at, "%s is not supported by scry yet", lex_token_name(kind));
  L->aborted = true;
}

/* The identifier token the parser sees for a value of each kind. */
static int id_token(value_kind k) {
  switch (k) {
  case VAL_FLOAT:
  case VAL_VECTOR:
  case VAL_COLOUR: return NUM_ID;
  case VAL_STRING: return STRING_ID;
  case VAL_OBJECT: return OBJECT_ID;
  case VAL_TEXTURE: return TEXTURE_ID;
  case VAL_PIGMENT: return PIGMENT_ID;
  case VAL_FINISH: return FINISH_ID;
  case VAL_INTERIOR: return INTERIOR_ID;
  case VAL_TRANSFORM: return TRANSFORM_ID;
  case VAL_CAMERA: return CAMERA_ID;
  case VAL_ARRAY: return ARRAY_ID;
  case VAL_FUNCTION: return FUNCTION_ID;
  case VAL_FNPARAM: return FNPARAM_ID;
  case VAL_NORMAL: return NORMAL_ID;
  case VAL_COLOUR_MAP: return COLOUR_MAP_ID;
  case VAL_PIGMENT_MAP: return PIGMENT_MAP_ID;
  case VAL_NORMAL_MAP: return NORMAL_MAP_ID;
  case VAL_TEXTURE_MAP: return TEXTURE_MAP_ID;
  case VAL_SLOPE_MAP: return SLOPE_MAP_ID;
  case VAL_MATERIAL: return MATERIAL_ID;
  case VAL_SKY_SPHERE: return SKY_SPHERE_ID;
  case VAL_FOG: return FOG_ID;
  case VAL_SPLINE: return SPLINE_ID;
  default: return MACRO_ID;
  }
}

int source_id_token(int k) {
  return id_token((value_kind)k);
}

bool source_frame_repeats(const lang *L, const frame *f) {
  if (f->kind == FRAME_MACRO) return true;
  for (uint32_t i = f->cond_base; i < L->src.n_conds; i++)
    if (L->src.conds[i].kind == COND_WHILE || L->src.conds[i].kind == COND_FOR)
      return true;
  return false;
}

static int deliver_string(lang *L, srcfile *file, srcloc at, YYSTYPE *lval) {
  const char *p = file->text + at.off;
  size_t n = 0;
  while (p[n + 1] && p[n + 1] != '"') n += p[n + 1] == '\\' && p[n + 2] ? 2 : 1;
  char *buf = xmalloc(n + 2);
  size_t literal, bad;
  long len = lex_string(p, buf, &literal, &bad);
  if (len < 0) {
    srcloc bat = {at.file, at.off + (uint32_t)bad};
    diag_error(bat,
               "unknown escape sequence '\\%c' in a string (write \\\\ for a "
               "backslash)",
               p[bad + 1]);
    len = (long)strlen(buf);
  }
  lval->val = value_string(L, buf, (size_t)len);
  free(buf);
  return STRING;
}

/* After 'array', the source watches the brackets of the sizes: after the
 * last ']' with no '{' following, ARRAY_END lets the declaration end
 * without reading the next token (which might be a directive). */
static void track_array_sizes(lang *L, int kind) {
  nested_parse *np = &L->parses[L->nesting];
  if (kind == K_ARRAY) {
    np->array_state = 1;
    np->array_depth = 0;
    return;
  }
  if (!np->array_state) return;
  if (kind == '[') {
    np->array_depth++;
  } else if (kind == ']') {
    if (--np->array_depth == 0 && raw_peek(L, 0) != '[') {
      np->array_state = 0;
      if (raw_peek(L, 0) != '{') L->pending_token = ARRAY_END;
    }
  } else if (np->array_depth == 0) {
    np->array_state = 0;
  }
}

/* NAME[i]... in the stream: the element's value as an identifier token of
 * its kind, or UNDEFINED_ELEM when it has none yet. */
static int deliver_element(lang *L, sym_id name, const varray *a, srcloc at,
                           YYSTYPE *lval) {
  size_t flat;
  if (!array_index(L, a, name, at, &flat, L->undefined_elem,
                   sizeof L->undefined_elem))
    return 0;
  const value *v = &a->elem[flat];
  if (v->kind == VAL_NONE) return UNDEFINED_ELEM;
  lval->val = *v;
  return id_token((value_kind)v->kind);
}

static bool is_directive(int kind) {
  return kind >= D_BREAK && kind <= D_WRITE;
}

_Static_assert(sizeof(YYSTYPE) <= sizeof((lang *)0)->pending_lval,
               "a pushed-back token's value fits");

void source_push_back(lang *L, int token, const void *lvalp, srcloc loc) {
  L->pending_token = token;
  L->pending_has_value = true;
  memcpy(L->pending_lval, lvalp, sizeof(YYSTYPE));
  L->pending_loc = loc;
}

void source_unget(lang *L, int token, const void *lvalp, srcloc loc) {
  if (!L->pending_token && L->src.n_frames > 0) {
    frame *f = top(L);
    if (f->pos > 0 && f->file->id == loc.file &&
        f->file->pos[f->pos - 1] == loc.off) {
      f->pos--;
      return;
    }
  }
  source_push_back(L, token, lvalp, loc);
}

static const char *skip_space(const char *p) {
  while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == '\f' ||
         *p == '\v')
    p++;
  return p;
}

/* The value of a VECTOR_LIT token at off: <N, N, ...> with 2 to 5 signed
 * literal numbers (the lexer checked the form), decoded as the grammar
 * would evaluate it. */
static int vector_components(const srcfile *f, uint32_t off, double c[5]) {
  const char *p = f->text + off + 1;
  int n = 0;
  for (;;) {
    p = skip_space(p);
    double sign = 1;
    if (*p == '-' || *p == '+') {
      sign = *p == '-' ? -1 : 1;
      p = skip_space(p + 1);
    }
    size_t len;
    c[n++] = sign * lex_number(p, &len);
    p = skip_space(p + len);
    if (*p != ',' || n == 5) break;
    p++;
  }
  return n;
}

value source_vector_literal(const srcfile *f, uint32_t off) {
  double c[5];
  int n = vector_components(f, off, c);
  return value_vector(n, c);
}

/* The frame the fast path of mesh2's lists may take literal vectors
 * from, or NULL: only when the parser holds no token and is in no state
 * that reads them otherwise. */
static frame *vector_frame(lang *L) {
  source *s = &L->src;
  if (L->pending_token || L->aborted || L->n_fns || s->n_frames == 0 ||
      diag_too_many())
    return NULL;
  const nested_parse *np = &L->parses[L->nesting];
  if (np->array_state || np->start == START_FLOAT) return NULL;
  return top(L);
}

/* Takes the vector at token i, and the ',' after it when next is ',',
 * recording what source_next would have for the tokens taken. */
static void take_vector(lang *L, frame *f, uint32_t i, int next) {
  srcloc at = loc_of(f, i);
  L->cur_tok_sym = L->last_tok_sym = L->prev_tok_sym = SYM_NONE;
  if (next == ',') {
    L->prev_tok = VECTOR_LIT;
    L->prev_loc = at;
    L->last_tok = ',';
    L->last_loc = loc_of(f, i + 1);
    f->pos = i + 2;
  } else {
    L->prev_tok = L->last_tok;
    L->prev_loc = L->last_loc;
    L->last_tok = VECTOR_LIT;
    L->last_loc = at;
    f->pos = i + 1;
  }
  L->src.last = L->last_loc;
}

int source_take_vector(lang *L, double c[5], srcloc *at) {
  frame *f = vector_frame(L);
  if (!f) return 0;
  uint32_t i = f->pos;
  if (i + 1 >= f->end || tok_kind(f->file->kind[i]) != VECTOR_LIT) return 0;
  int next = tok_kind(f->file->kind[i + 1]);
  if (next != ',' && next != '}') return 0;
  *at = loc_of(f, i);
  take_vector(L, f, i, next);
  return vector_components(f->file, at->off, c);
}

uint32_t source_vector_run(lang *L, uint32_t max, const srcfile **file,
                           uint32_t *first) {
  frame *f = vector_frame(L);
  if (!f) return 0;
  const uint32_t *kind = f->file->kind;
  uint32_t i = f->pos, n = 0;
  while (n < max && i + 1 < f->end && tok_kind(kind[i]) == VECTOR_LIT &&
         tok_kind(kind[i + 1]) == ',')
    i += 2, n++;
  *file = f->file;
  *first = f->pos;
  return n;
}

void source_skip_vectors(lang *L, uint32_t n) {
  if (n == 0) return;
  frame *f = top(L);
  take_vector(L, f, f->pos + 2 * (n - 1), ',');
}

int source_vector_at(const srcfile *f, uint32_t i, double c[5]) {
  return vector_components(f, f->pos[i], c);
}

/* Tokens after which '<' compares instead of opening a vector. */
bool source_ends_operand(int k) {
  if (expr_is_constant(k)) return true;
  switch (k) {
  case VECTOR_LIT:
  case NUMBER:
  case STRING:
  case IDENT:
  case ')':
  case ']':
  case '>':
  case NUM_ID:
  case STRING_ID:
  case ARRAY_ID:
  case FUNCTION_ID:
  case FNPARAM_ID:
  case UNDEFINED_ELEM:
  /* the members after '.' */
  case K_RED:
  case K_GREEN:
  case K_BLUE:
  case K_FILTER:
  case K_TRANSMIT:
  case K_GRAY: return true;
  default: return false;
  }
}

int source_unclosed(lang *L, srcloc *at) {
  if (L->src.n_frames == 0) return 0;
  frame *f = top(L);
  uint32_t end = f->pos;
  /* the token the parser rejected, when it came from this frame */
  if (end > 0 && f->file->id == L->last_loc.file &&
      f->file->pos[end - 1] == L->last_loc.off)
    end--;
  uint32_t start = end;
  while (start > 0) {
    int k = tok_kind(f->file->kind[start - 1]);
    if (k == ';' || k == '{' || k == '}' || is_directive(k)) break;
    start--;
  }
  enum { DEPTH = 64 };
  uint32_t open[DEPTH];
  int n = 0;
  bool operand = false;
  for (uint32_t i = start; i < end; i++) {
    int k = tok_kind(f->file->kind[i]);
    bool was_operand = operand;
    operand = source_ends_operand(k);
    if (k == '(' || (k == '<' && !was_operand)) {
      if (n == DEPTH) return 0;
      open[n++] = i;
    } else if (k == ')') {
      while (n > 0 && tok_kind(f->file->kind[open[n - 1]]) != '(') n--;
      if (n > 0) n--;
    } else if (k == '>') {
      /* the end of a vector, or else a comparison */
      bool closes = n > 0 && tok_kind(f->file->kind[open[n - 1]]) == '<';
      if (closes) n--;
      operand = closes;
    }
  }
  if (n == 0) return 0;
  *at = loc_of(f, open[n - 1]);
  return tok_kind(f->file->kind[open[n - 1]]);
}

static int next_token(lang *L, YYSTYPE *lval, srcloc *loc);

int source_next(lang *L, void *lvalp, srcloc *loc) {
  L->cur_tok_sym = SYM_NONE;
  int t = next_token(L, lvalp, loc);
  L->prev_tok = L->last_tok;
  L->prev_loc = L->last_loc;
  L->prev_tok_sym = L->last_tok_sym;
  L->last_tok = t;
  L->last_loc = *loc;
  L->last_tok_sym = L->cur_tok_sym;
  /* a statement from a template is, until the parser takes it, its
     first keyword (for a syntax error there) */
  if (t == OBJECT_AST) L->last_tok = stc_keyword(((YYSTYPE *)lvalp)->tmpl);
  return t;
}

/* Token i of frame f is delivered to the parser as it is: the run of
 * plain tokens goes on, or a new one begins. */
static void note_plain(source *s, const frame *f, uint32_t i) {
  if (s->run_file == f->file && s->run_frame == s->n_frames - 1 &&
      s->run_next == i) {
    s->run_next = i + 1;
    return;
  }
  s->run_file = f->file;
  s->run_frame = s->n_frames - 1;
  s->run_start = i;
  s->run_next = i + 1;
  s->run_diags = diag_count();
}

static int next_token(lang *L, YYSTYPE *lval, srcloc *loc) {
  source *s = &L->src;
  source_settle(L);
  for (;;) {
    /* a directive run just now may have given a token back */
    if (L->pending_token) {
      s->run_file = NULL; /* anything but a plain token ends the run */
      int t = L->pending_token;
      L->pending_token = 0;
      *loc = s->last;
      if (L->pending_has_value) {
        memcpy(lval, L->pending_lval, sizeof(YYSTYPE));
        *loc = L->pending_loc;
        L->pending_has_value = false;
      }
      return t;
    }
    if (L->aborted || diag_too_many() || s->n_frames == 0) return 0;
    frame *f = top(L);
    const nested_parse *np = &L->parses[L->nesting];
    if (np->start == START_FLOAT && np->frame == s->n_frames - 1 &&
        (f->pos >= f->end || is_directive(tok_kind(f->file->kind[f->pos])))) {
      /* #version's value ends before a directive or the end of its file
         even without ';' */
      s->run_file = NULL;
      *loc = loc_of(f, f->pos < f->end ? f->pos : f->end);
      return END;
    }
    if (f->pos >= f->end) {
      s->last = loc_of(f, f->end);
      s->run_file = NULL;
      pop_frame(L);
      continue;
    }
    uint32_t i = f->pos++;
    uint32_t word = f->file->kind[i];
    int kind = tok_kind(word);
    *loc = loc_of(f, i);
    if (L->undefined_kw_file == f->file && L->undefined_kw_pos == i) {
      s->run_file = NULL;
      L->undefined_kw_file = NULL;
      s->last = *loc;
      return UNDEFINED_ELEM;
    }
    s->last = *loc;
    if (is_directive(kind)) {
      s->run_file = NULL;
      directive(L, kind, *loc);
      continue;
    }
    if (L->stc && stc_starts(kind)) {
      const stc_tmpl *t = stc_replay(L, i);
      if (t) {
        s->run_file = NULL;
        lval->tmpl = t;
        return OBJECT_AST;
      }
    }
    note_plain(s, f, i);
    track_array_sizes(L, kind);
    track_function_braces(L, kind);
    switch (kind) {
    case K_FUNCTION: begin_function(L, *loc); return kind;
    case K_DEFINED: {
      int k = raw_peek(L, 1);
      if (raw_peek(L, 0) == '(' && k >= FIRST_KEYWORD_TOKEN &&
          k <= LAST_KEYWORD_TOKEN && raw_peek(L, 2) == ')') {
        L->undefined_kw_file = f->file;
        L->undefined_kw_pos = f->pos + 1;
      }
      return kind;
    }
    case K_SUM:
    case K_PROD:
      if (L->n_fns) bind_loop_variable(L);
      return kind;
    case '{':
      if (L->n_open_braces == L->cap_open_braces) {
        L->cap_open_braces = L->cap_open_braces ? L->cap_open_braces * 2 : 64;
        L->open_braces = xrealloc(L->open_braces, (size_t)L->cap_open_braces *
                                                      sizeof *L->open_braces);
        L->open_brace_kw =
            xrealloc(L->open_brace_kw,
                     (size_t)L->cap_open_braces * sizeof *L->open_brace_kw);
      }
      /* the keyword the block belongs to (sphere {, pigment {), for
         messages */
      L->open_brace_kw[L->n_open_braces] = L->last_tok;
      L->open_braces[L->n_open_braces++] = *loc;
      return kind;
    case '}':
      if (L->n_open_braces) L->n_open_braces--;
      return kind;
    case NUMBER: lval->num = source_number(f->file, i); return NUMBER;
    case VECTOR_LIT:
      lval->val = source_vector_literal(f->file, loc->off);
      return kind;
    case STRING: return deliver_string(L, f->file, *loc, lval);
    case IDENT: {
      uint32_t a = tok_aux(word);
      sym_id sym = a ? a - 1 : source_ident_at(*loc);
      L->last_ident = sym;
      L->cur_tok_sym = sym;
      binding *b = sym_lookup(sym);
      if (!b) {
        lval->sym = sym;
        return IDENT;
      }
      if (b->deprecated && !(b->deprecated_once && b->deprecated_shown)) {
        diag_warning(*loc, "%s", b->deprecated);
        b->deprecated_shown = true;
      }
      if (b->val.kind == VAL_MACRO && raw_peek(L, 0) == '(') {
        s->run_file = NULL;
        call_macro(L, b->val.u.macro, *loc);
        continue;
      }
      if (b->val.kind == VAL_ARRAY && raw_peek(L, 0) == '[') {
        s->run_file = NULL;
        return deliver_element(L, sym, b->val.u.arr, *loc, lval);
      }
      lval->val = b->val;
      return id_token((value_kind)b->val.kind);
    }
    }
    return kind;
  }
}
