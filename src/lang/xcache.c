/* Compiled directive expressions (see xcache.h).
 *
 * The compiler reads the cached tokens of the current frame with the
 * grammar's precedences (parser.y): the conditional ?: lowest and right
 * to left, then & and |, then the comparisons, then + -, then * /, then
 * the unary + - !, then the '.' of members.  Comparisons, & | and ?:
 * exist only where the grammar reads a `full` expression (conditions,
 * parentheses, function arguments); a #declare value, a macro argument
 * and a vector's components are `expr`, as in the grammar.  Each node
 * keeps the place the grammar's action would pass for its messages. */
#include "lang/xcache.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/expr.h"
#include "lang/lang.h"
#include "lang/lex.h"
#include "parser.h"
#include "util/arena.h"

typedef enum xop {
  XN_VALUE,  /* a number or a literal vector */
  XN_IDENT,  /* a numeric identifier, looked up when run */
  XN_CONST,  /* pi, x, clock, version...: expr_constant */
  XN_BINARY, /* expr_binary */
  XN_UNARY,  /* expr_unary */
  XN_MEMBER, /* expr_member */
  XN_SELECT, /* ?: expr_select */
  XN_PACK,   /* <a, b, ...>: expr_pack */
  XN_CALL,   /* a built-in function: expr_call */
  XN_RGB,    /* rgb EXPR and friends: expr_rgb */
  XN_COLOUR, /* color EXPR: expr_to_colour */
  XN_PLAIN,  /* ( EXPR ): value_plain */
} xop;

typedef struct xnode xnode;
struct xnode {
  uint8_t op;
  uint8_t n;    /* kids */
  int16_t tok;  /* operator, keyword or member token */
  int ident;    /* XN_IDENT: index among the expression's identifiers */
  srcloc loc;   /* what the grammar's action is given */
  srcloc first; /* the place of the node's first token (for @1) */
  value val;    /* XN_VALUE */
  xnode **kid;
};

/* One compiled place: a directive's expression at a token of a file. */
typedef struct xentry {
  uint32_t file, tok;
  int start;
  bool compiled; /* false: this place is left to the nested parse */
  xnode *root;
  sym_id *idents;
  int n_idents;
  uint32_t end;           /* token after the expression and its terminator */
  int term;               /* START_ARG: the terminator */
  int last_tok, prev_tok; /* the last two tokens, as the parser saw them */
  uint32_t last_at, prev_at;
  sym_id last_sym, prev_sym;
} xentry;

typedef struct xcache {
  xentry *slots;
  size_t cap, n;
  arena mem;
} xcache;

/* Identifiers and calls in one expression, at most: beyond them it is
 * left to the nested parse. */
#define XC_MAX_IDENTS 64
#define XC_MAX_ARGS   16
/* Nesting of the compiler's recursion (parentheses, operands). */
#define XC_MAX_DEPTH 64

/* ---- The table ------------------------------------------------------- */

static size_t slot_hash(uint32_t file, uint32_t tok, int start) {
  uint64_t k = ((uint64_t)file << 40) ^ ((uint64_t)(unsigned)start << 32) ^ tok;
  k *= 0x9E3779B97F4A7C15ull;
  return (size_t)(k >> 20);
}

static xentry *find_slot(xcache *c, uint32_t file, uint32_t tok, int start) {
  size_t mask = c->cap - 1;
  for (size_t i = slot_hash(file, tok, start) & mask;; i = (i + 1) & mask) {
    xentry *e = &c->slots[i];
    if (e->start == 0 ||
        (e->file == file && e->tok == tok && e->start == start))
      return e;
  }
}

static void grow(xcache *c) {
  xentry *old = c->slots;
  size_t n = c->cap;
  c->cap = n ? n * 2 : 256;
  c->slots = xcalloc(c->cap, sizeof *c->slots);
  for (size_t i = 0; i < n; i++)
    if (old[i].start)
      *find_slot(c, old[i].file, old[i].tok, old[i].start) = old[i];
  free(old);
}

void xc_reset(lang *L) {
  xcache *c = L->xc;
  if (!c) return;
  free(c->slots);
  arena_free(&c->mem);
  free(c);
  L->xc = NULL;
}

static xentry *entry(lang *L, uint32_t file, uint32_t tok, int start) {
  xcache *c = L->xc;
  if (!c) c = L->xc = xcalloc(1, sizeof *c);
  if (2 * (c->n + 1) > c->cap) grow(c);
  return find_slot(c, file, tok, start);
}

/* Skips are kept under start values below every START_ token. */
static int skip_key(int mode) {
  return -1 - mode;
}

bool xc_skip_known(lang *L, const srcfile *f, uint32_t pos, int mode,
                   uint32_t *after, int *stop) {
  xentry *e = entry(L, f->id, pos, skip_key(mode));
  if (!e->start) return false;
  *after = e->end;
  *stop = e->term;
  return true;
}

void xc_skip_learn(lang *L, const srcfile *f, uint32_t pos, int mode,
                   uint32_t after, int stop) {
  xentry *e = entry(L, f->id, pos, skip_key(mode));
  if (!e->start) L->xc->n++;
  *e = (xentry){.file = f->id,
                .tok = pos,
                .start = skip_key(mode),
                .end = after,
                .term = stop};
}

/* ---- The compiler ---------------------------------------------------- */

typedef struct xcomp {
  lang *L;
  xcache *c;
  const srcfile *f;
  uint32_t pos, end;
  sym_id idents[XC_MAX_IDENTS];
  int n_idents;
  int depth;
  bool bad;
} xcomp;

static int peek(const xcomp *x, uint32_t ahead) {
  uint32_t i = x->pos + ahead;
  return i < x->end ? tok_kind(x->f->kind[i]) : 0;
}

static srcloc here(const xcomp *x) {
  srcloc at = {x->f->id, x->f->pos[x->pos < x->end ? x->pos : x->end]};
  return at;
}

static xnode *node(xcomp *x, xop op, int tok, srcloc loc, srcloc first, int n) {
  xnode *nd = arena_zalloc(&x->c->mem, sizeof *nd);
  nd->op = (uint8_t)op;
  nd->tok = (int16_t)tok;
  nd->loc = loc;
  nd->first = first;
  nd->n = (uint8_t)n;
  if (n) nd->kid = arena_zalloc(&x->c->mem, (size_t)n * sizeof *nd->kid);
  return nd;
}

static xnode *reject(xcomp *x) {
  x->bad = true;
  return NULL;
}

/* The built-in functions of numbers and vectors (the grammar's num_fn);
 * those of strings never see a compiled argument, since strings are not
 * compiled. */
static bool is_num_fn(int k) {
  switch (k) {
  case K_ABS:
  case K_ACOS:
  case K_ACOSH:
  case K_ASIN:
  case K_ASINH:
  case K_ATAN:
  case K_ATAN2:
  case K_ATANH:
  case K_CEIL:
  case K_COS:
  case K_COSH:
  case K_DEGREES:
  case K_DIV:
  case K_EXP:
  case K_FLOOR:
  case K_INT:
  case K_LN:
  case K_LOG:
  case K_MAX:
  case K_MIN:
  case K_MOD:
  case K_POW:
  case K_RADIANS:
  case K_SELECT:
  case K_SIN:
  case K_SINH:
  case K_SQRT:
  case K_TAN:
  case K_TANH:
  case K_VDOT:
  case K_VLENGTH:
  case K_VAXIS_ROTATE:
  case K_VCROSS:
  case K_VNORMALIZE:
  case K_VROTATE:
  case K_BITWISE_AND:
  case K_BITWISE_OR:
  case K_BITWISE_XOR:
  case K_SEED:
  case K_RAND:
  case K_VTURBULENCE: return true;
  default: return false;
  }
}

static bool is_member(int k) {
  switch (k) {
  case K_X:
  case K_Y:
  case K_Z:
  case K_T:
  case K_U:
  case K_V:
  case K_RED:
  case K_GREEN:
  case K_BLUE:
  case K_FILTER:
  case K_TRANSMIT:
  case K_GRAY: return true;
  default: return false;
  }
}

static bool is_rgb_kw(int k) {
  switch (k) {
  case K_RGB:
  case K_RGBF:
  case K_RGBT:
  case K_RGBFT:
  case K_SRGB:
  case K_SRGBF:
  case K_SRGBT:
  case K_SRGBFT: return true;
  default: return false;
  }
}

static bool is_colour_item(int k) {
  return k == K_RED || k == K_GREEN || k == K_BLUE || k == K_FILTER ||
         k == K_TRANSMIT;
}

/* Binding strength of a binary operator; 0 when k is none.  Levels 1 to
 * 3 exist only in a full expression. */
static int binary_level(int k, bool full) {
  switch (k) {
  case '*':
  case '/': return 5;
  case '+':
  case '-': return 4;
  case '<':
  case LE:
  case '=':
  case NE:
  case GE:
  case '>': return full ? 3 : 0;
  case '&':
  case '|': return full ? 2 : 0;
  default: return 0;
  }
}

static xnode *full_expr(xcomp *x);
static xnode *binary_expr(xcomp *x, int min_level, bool full);

/* <expr [,] expr ...[,]>: 2 to 5 components; the '<' is next. */
static xnode *vector(xcomp *x) {
  srcloc at = here(x);
  x->pos++;
  xnode *comp[5];
  int n = 0;
  for (;;) {
    if (n == 5) return reject(x);
    comp[n++] = binary_expr(x, 4, false);
    if (x->bad) return NULL;
    if (peek(x, 0) == ',') {
      x->pos++;
      if (peek(x, 0) == '>') { /* a comma after the last component */
        if (n < 2) return reject(x);
        break;
      }
      continue;
    }
    if (peek(x, 0) == '>') break;
  }
  if (n < 2) return reject(x);
  x->pos++; /* '>' */
  xnode *nd = node(x, XN_PACK, 0, at, at, n);
  memcpy(nd->kid, comp, (size_t)n * sizeof *comp);
  return nd;
}

/* FN ( [FULL [, FULL]...] ): the keyword is next. */
static xnode *call(xcomp *x) {
  srcloc at = here(x);
  int fn = peek(x, 0);
  x->pos++;
  if (peek(x, 0) != '(') return reject(x);
  x->pos++;
  xnode *arg[XC_MAX_ARGS];
  int n = 0;
  if (peek(x, 0) == ')') {
    x->pos++;
  } else {
    for (;;) {
      if (n == XC_MAX_ARGS) return reject(x);
      arg[n++] = full_expr(x);
      if (x->bad) return NULL;
      int k = peek(x, 0);
      x->pos++;
      if (k == ')') break;
      if (k != ',') return reject(x);
    }
  }
  xnode *nd = node(x, XN_CALL, fn, at, at, n);
  memcpy(nd->kid, arg, (size_t)n * sizeof *arg);
  return nd;
}

static xnode *primary(xcomp *x) {
  srcloc at = here(x);
  int k = peek(x, 0);
  switch (k) {
  case NUMBER: {
    xnode *nd = node(x, XN_VALUE, 0, at, at, 0);
    nd->val = value_float(source_number(x->f, x->pos));
    x->pos++;
    return nd;
  }
  case VECTOR_LIT: {
    xnode *nd = node(x, XN_VALUE, 0, at, at, 0);
    nd->val = source_vector_literal(x->f, at.off);
    x->pos++;
    return nd;
  }
  case IDENT: {
    int next = peek(x, 1);
    /* a call of a macro or a function, an array's element */
    if (next == '(' || next == '[') return reject(x);
    if (x->n_idents == XC_MAX_IDENTS) return reject(x);
    uint32_t a = tok_aux(x->f->kind[x->pos]);
    sym_id s = a ? a - 1 : source_ident_at(at);
    xnode *nd = node(x, XN_IDENT, 0, at, at, 0);
    nd->ident = x->n_idents;
    x->idents[x->n_idents++] = s;
    x->pos++;
    return nd;
  }
  case '(': {
    x->pos++;
    xnode *in = full_expr(x);
    if (x->bad || peek(x, 0) != ')') return reject(x);
    x->pos++;
    /* what encloses it sees the '(' */
    xnode *nd = node(x, XN_PLAIN, 0, in->loc, at, 1);
    nd->kid[0] = in;
    return nd;
  }
  case '<': return vector(x);
  default:
    if (expr_is_constant(k)) {
      x->pos++;
      return node(x, XN_CONST, k, at, at, 0);
    }
    if (is_num_fn(k)) return call(x);
    return reject(x);
  }
}

/* A primary and its members: '.' binds tighter than the unary operators. */
static xnode *postfix(xcomp *x) {
  xnode *nd = primary(x);
  while (!x->bad && peek(x, 0) == '.') {
    if (!is_member(peek(x, 1))) return reject(x);
    x->pos++;
    srcloc at = here(x);
    xnode *m = node(x, XN_MEMBER, peek(x, 0), at, nd->first, 1);
    m->kid[0] = nd;
    x->pos++;
    nd = m;
  }
  return nd;
}

static xnode *unary(xcomp *x) {
  int k = peek(x, 0);
  if (k != '-' && k != '+' && k != '!') return postfix(x);
  if (++x->depth > XC_MAX_DEPTH) return reject(x);
  srcloc at = here(x);
  x->pos++;
  xnode *operand = unary(x);
  x->depth--;
  if (x->bad) return NULL;
  xnode *nd = node(x, XN_UNARY, k, at, at, 1);
  nd->kid[0] = operand;
  return nd;
}

/* Operators binding at least min_level, left to right. */
static xnode *binary_expr(xcomp *x, int min_level, bool full) {
  if (++x->depth > XC_MAX_DEPTH) return reject(x);
  xnode *lhs = unary(x);
  while (!x->bad) {
    int k = peek(x, 0);
    int level = binary_level(k, full);
    if (level == 0 || level < min_level) break;
    srcloc at = here(x);
    x->pos++;
    xnode *rhs = binary_expr(x, level + 1, full);
    if (x->bad) break;
    xnode *nd = node(x, XN_BINARY, k, at, lhs->first, 2);
    nd->kid[0] = lhs;
    nd->kid[1] = rhs;
    lhs = nd;
  }
  x->depth--;
  return x->bad ? NULL : lhs;
}

/* FULL: the operators of level 2 and up, then ?: (right to left). */
static xnode *full_expr(xcomp *x) {
  if (++x->depth > XC_MAX_DEPTH) return reject(x);
  xnode *c = binary_expr(x, 2, true);
  if (!x->bad && peek(x, 0) == '?') {
    x->pos++;
    xnode *a = full_expr(x);
    if (!x->bad && peek(x, 0) != ':') reject(x);
    if (!x->bad) {
      x->pos++;
      xnode *b = full_expr(x);
      if (!x->bad) {
        xnode *nd = node(x, XN_SELECT, 0, c->first, c->first, 3);
        nd->kid[0] = c;
        nd->kid[1] = a;
        nd->kid[2] = b;
        c = nd;
      }
    }
  }
  x->depth--;
  return x->bad ? NULL : c;
}

/* The grammar's colour_head with no colour items after it: an expr, an
 * rgb form, or color with either. */
static xnode *colour_expr(xcomp *x) {
  int k = peek(x, 0);
  bool kw_colour = k == K_COLOR;
  if (kw_colour) {
    x->pos++;
    k = peek(x, 0);
  }
  xnode *nd;
  if (is_rgb_kw(k)) {
    x->pos++;
    srcloc at = here(x);
    xnode *v = binary_expr(x, 4, false);
    if (x->bad) return NULL;
    nd = node(x, XN_RGB, k, at, at, 1);
    nd->kid[0] = v;
  } else if (kw_colour) {
    srcloc at = here(x);
    xnode *v = binary_expr(x, 4, false);
    if (x->bad) return NULL;
    nd = node(x, XN_COLOUR, 0, at, at, 1);
    nd->kid[0] = v;
  } else {
    nd = binary_expr(x, 4, false);
  }
  if (!x->bad && is_colour_item(peek(x, 0))) return reject(x);
  return x->bad ? NULL : nd;
}

/* Compiles the expression of a nested parse entered with start, from the
 * frame's position; the entry's end is the token after its terminator. */
static void compile(xcomp *x, int start, xentry *e) {
  xnode *root = NULL;
  switch (start) {
  case START_COND:
    if (peek(x, 0) != '(') {
      x->bad = true;
      break;
    }
    x->pos++;
    root = full_expr(x);
    if (!x->bad && peek(x, 0) != ')') x->bad = true;
    x->pos++;
    break;
  case START_DECL:
    root = colour_expr(x);
    if (!x->bad && peek(x, 0) != ';') x->bad = true;
    x->pos++;
    break;
  case START_ARG:
    root = colour_expr(x);
    e->term = peek(x, 0);
    if (!x->bad && e->term != ',' && e->term != ')') x->bad = true;
    x->pos++;
    break;
  case START_INDEX:
    root = binary_expr(x, 4, false);
    if (!x->bad && peek(x, 0) != ']') x->bad = true;
    x->pos++;
    break;
  case START_FOR:
  case START_RANGE: {
    if (start == START_RANGE) {
      if (peek(x, 0) != '(') {
        x->bad = true;
        break;
      }
      x->pos++;
    }
    xnode *part[3];
    int n = 0;
    srcloc at = here(x);
    for (;;) {
      part[n++] = binary_expr(x, 4, false);
      if (x->bad) break;
      int k = peek(x, 0);
      x->pos++;
      if (k == ')' && n >= 2) break;
      if (k != ',' || n == (start == START_FOR ? 3 : 2)) {
        x->bad = true;
        break;
      }
    }
    if (x->bad) break;
    root = node(x, XN_PACK, 0, at, at, n);
    memcpy(root->kid, part, (size_t)n * sizeof *part);
    break;
  }
  default: x->bad = true;
  }
  /* the expression must end inside the frame, as the nested parse would
     otherwise read on into the frame below */
  if (x->pos > x->end) x->bad = true;
  e->compiled = !x->bad;
  if (!e->compiled) return;
  e->root = root;
  e->end = x->pos;
  e->n_idents = x->n_idents;
  e->idents =
      arena_dup(&x->c->mem, x->idents,
                (size_t)(x->n_idents ? x->n_idents : 1) * sizeof(sym_id));
  /* the last two tokens, which the parser's later messages may name */
  for (int back = 1; back <= 2; back++) {
    uint32_t i = x->pos - (uint32_t)back;
    int k = tok_kind(x->f->kind[i]);
    sym_id s = SYM_NONE;
    if (k == IDENT) {
      uint32_t a = tok_aux(x->f->kind[i]);
      srcloc at = {x->f->id, x->f->pos[i]};
      s = a ? a - 1 : source_ident_at(at);
      k = NUM_ID;
    }
    if (back == 1) {
      e->last_tok = k, e->last_at = x->f->pos[i], e->last_sym = s;
    } else {
      e->prev_tok = k, e->prev_at = x->f->pos[i], e->prev_sym = s;
    }
  }
}

/* ---- Running ---------------------------------------------------------- */

typedef struct xrun {
  lang *L;
  const value *vals[XC_MAX_IDENTS];
} xrun;

static value run(xrun *r, const xnode *nd) {
  lang *L = r->L;
  switch ((xop)nd->op) {
  case XN_VALUE: return nd->val;
  case XN_IDENT: return *r->vals[nd->ident];
  case XN_CONST: return expr_constant(L, nd->tok, nd->loc);
  case XN_BINARY: {
    value a = run(r, nd->kid[0]);
    value b = run(r, nd->kid[1]);
    return expr_binary(L, nd->tok, a, b, nd->loc);
  }
  case XN_UNARY: return expr_unary(L, nd->tok, run(r, nd->kid[0]), nd->loc);
  case XN_MEMBER: return expr_member(L, run(r, nd->kid[0]), nd->tok, nd->loc);
  case XN_PLAIN: return value_plain(run(r, nd->kid[0]));
  case XN_SELECT: {
    value c = run(r, nd->kid[0]);
    value a = run(r, nd->kid[1]);
    value b = run(r, nd->kid[2]);
    return expr_select(L, c, a, b, nd->loc);
  }
  case XN_PACK: {
    value comp[5];
    for (int i = 0; i < nd->n; i++) comp[i] = run(r, nd->kid[i]);
    return expr_pack(L, nd->loc, nd->n, comp);
  }
  case XN_CALL: {
    /* the argument list the grammar's arg rule builds */
    ast arg[XC_MAX_ARGS];
    value val[XC_MAX_ARGS];
    srcloc loc[XC_MAX_ARGS];
    ast_list args = ast_list_empty();
    for (int i = 0; i < nd->n; i++) {
      val[i] = run(r, nd->kid[i]);
      loc[i] = nd->kid[i]->first;
      arg[i] = (ast){.kind = AST_VALUE,
                     .n = 1,
                     .loc = loc[i],
                     .v = &val[i],
                     .vloc = &loc[i]};
      args = ast_list_add(args, &arg[i]);
    }
    /* rand(R) of a stream that exists: what expr_call gives, without
       its checks of the arguments */
    double x;
    if (nd->tok == K_RAND && nd->n == 1 && val[0].kind == VAL_FLOAT &&
        expr_rand(trunc(val[0].u.v[0]), &x))
      return value_float(x);
    return expr_call(L, nd->tok, nd->loc, args);
  }
  case XN_RGB: return expr_rgb(L, nd->tok, run(r, nd->kid[0]), nd->loc);
  case XN_COLOUR: return expr_to_colour(L, run(r, nd->kid[0]), nd->loc);
  }
  return value_float(0);
}

static bool numeric_kind(int k) {
  return k == VAL_FLOAT || k == VAL_VECTOR || k == VAL_COLOUR;
}

/* The values of the identifiers for a run, when each is a number, a
 * vector or a colour. */
static bool bind_idents(lang *L, const sym_id *idents, int n, xrun *r) {
  r->L = L;
  for (int i = 0; i < n; i++) {
    binding *b = sym_lookup(idents[i]);
    if (!b || b->deprecated || !numeric_kind(b->val.kind)) return false;
    r->vals[i] = &b->val;
  }
  return true;
}

xc_result xc_eval(lang *L, int start, value *result, int *term) {
  if (L->pending_token || L->aborted || L->n_fns || L->src.n_frames == 0 ||
      diag_too_many())
    return XC_NO;
  frame *f = &L->src.frames[L->src.n_frames - 1];
  if (f->pos >= f->end || !source_frame_repeats(L, f)) return XC_NO;
  xentry *e = entry(L, f->file->id, f->pos, start);
  xcache *c = L->xc;
  if (!e->start) {
    e->file = f->file->id;
    e->tok = f->pos;
    e->start = start;
    c->n++;
    xcomp x = {.L = L, .c = c, .f = f->file, .pos = f->pos, .end = f->end};
    compile(&x, start, e);
  }
  if (!e->compiled) return XC_NO;
  /* every identifier a number, a vector or a colour, before anything
     runs; otherwise the nested parse reads it as the grammar says */
  xrun r;
  if (!bind_idents(L, e->idents, e->n_idents, &r)) return XC_NO;
  /* the entry, copied: the table may grow if anything the tree runs ever
     compiles another expression */
  const xentry done = *e;
  e = NULL;
  value v = run(&r, done.root);
  f = &L->src.frames[L->src.n_frames - 1];
  f->pos = done.end;
  /* what the parser would have seen last */
  L->cur_tok_sym = SYM_NONE;
  L->prev_tok = done.prev_tok;
  L->prev_loc = (srcloc){done.file, done.prev_at};
  L->prev_tok_sym = done.prev_sym;
  L->last_tok = done.last_tok;
  L->last_loc = (srcloc){done.file, done.last_at};
  L->last_tok_sym = done.last_sym;
  if (done.n_idents) L->last_ident = done.idents[done.n_idents - 1];
  L->src.last = L->last_loc;
  if (L->aborted) return XC_FAIL;
  *result = v;
  if (term) *term = done.term;
  return XC_DONE;
}

/* ---- Expressions on their own (stcache.c) ---------------------------- */

struct xc_tree {
  xnode *root;
  sym_id *idents;
  int n_idents;
};

const xc_tree *xc_compile_at(lang *L, const srcfile *f, uint32_t pos,
                             uint32_t end, uint32_t *after) {
  xcache *c = L->xc;
  if (!c) c = L->xc = xcalloc(1, sizeof *c);
  xcomp x = {.L = L, .c = c, .f = f, .pos = pos, .end = end};
  xnode *root = colour_expr(&x);
  if (x.bad || x.pos > end) return NULL;
  xc_tree *t = arena_zalloc(&c->mem, sizeof *t);
  t->root = root;
  t->n_idents = x.n_idents;
  t->idents = arena_dup(&c->mem, x.idents,
                        (size_t)(x.n_idents ? x.n_idents : 1) * sizeof(sym_id));
  *after = x.pos;
  return t;
}

bool xc_pure_token(int k) {
  if (k == K_RAND || k == K_SEED || k == K_SELECT || k == K_VERSION ||
      k == K_NOW)
    return false;
  return is_rgb_kw(k) || is_member(k) || is_num_fn(k) || expr_is_constant(k);
}

int xc_tree_idents(const xc_tree *t, const sym_id **idents) {
  *idents = t->idents;
  return t->n_idents;
}

bool xc_tree_run(lang *L, const xc_tree *t, value *result) {
  xrun r;
  if (!bind_idents(L, t->idents, t->n_idents, &r)) return false;
  *result = run(&r, t->root);
  return true;
}
