/* Statement templates (see stcache.h). */
#include "lang/stcache.h"

#include <stdlib.h>
#include <string.h>

#include "lang/lang.h"
#include "lang/lex.h"
#include "lang/xcache.h"
#include "parser.h"
#include "util/arena.h"

/* Longest statement and largest AST kept; beyond them it is parsed. */
#define STC_MAX_TOKENS  1024
#define STC_MAX_NODES   128
#define STC_MAX_RELEARN 8

typedef struct stc_hole {
  uint32_t tok;  /* its first token: holes run in token order */
  uint32_t node; /* the node in the template, in pre-order */
  uint16_t slot;
  const xc_tree *expr;
  value val; /* for the instance being made */
} stc_hole;

/* An identifier whose value is not a number: the same thing each time. */
typedef struct stc_pin {
  sym_id sym;
  value val;
} stc_pin;

/* A numeric identifier of a hole: the same kind and size each time, so
 * that the grammar would build the same tree. */
typedef struct stc_ident {
  sym_id sym;
  uint8_t kind, dim;
} stc_ident;

struct stc_tmpl {
  uint32_t file, tok, end; /* tokens tok to end - 1 of the file */
  bool ok;                 /* false: this place is parsed, always */
  /* its identifiers changed kind, or a pinned one its value, since it
     was learnt: learnt again when next parsed, up to STC_MAX_RELEARN
     times (a statement whose identifiers keep changing is parsed) */
  bool stale;
  int relearnt;
  ast *root; /* the AST, in the cache's arena */
  uint32_t n_nodes;
  stc_hole *holes;
  int n_holes;
  stc_pin *pins;
  int n_pins;
  stc_ident *idents;
  int n_idents;
  int keyword; /* the first token */
  /* the last two tokens, as the parser would have seen them */
  int last_tok, prev_tok;
  sym_id last_sym, prev_sym, last_ident;
  uint32_t last_at, prev_at;
};

typedef struct stcache {
  stc_tmpl **slots;
  size_t cap, n;
  arena mem;
} stcache;

/* ---- Which statements ------------------------------------------------ */

bool stc_starts(int kind) {
  switch (kind) {
  case K_SPHERE:
  case K_BOX:
  case K_CYLINDER:
  case K_CONE:
  case K_PLANE:
  case K_DISC:
  case K_TORUS:
  case K_OBJECT: return true;
  default: return false;
  }
}

/* The tokens a template may hold: those whose reading has no effect
 * beyond the tree (no rand(), no strings, nothing that changes during a
 * parse), in the blocks the grammar builds as plain nodes of values. */
static bool token_ok(int kind) {
  if (stc_starts(kind) || xc_pure_token(kind)) return true;
  switch (kind) {
  case NUMBER:
  case VECTOR_LIT:
  case IDENT:
  case '{':
  case '}':
  case '<':
  case '>':
  case ',':
  case '(':
  case ')':
  case '+':
  case '-':
  case '*':
  case '/':
  case '.':
  /* transformations, textures, pigments that are colours, finishes */
  case K_TRANSLATE:
  case K_ROTATE:
  case K_SCALE:
  case K_MATRIX:
  case K_TEXTURE:
  case K_PIGMENT:
  case K_FINISH:
  case K_COLOR:
  case K_AMBIENT:
  case K_DIFFUSE:
  case K_EMISSION:
  case K_BRILLIANCE:
  case K_PHONG:
  case K_PHONG_SIZE:
  case K_SPECULAR:
  case K_ROUGHNESS:
  case K_METALLIC:
  case K_REFLECTION:
  /* object flags */
  case K_NO_SHADOW:
  case K_NO_IMAGE:
  case K_NO_REFLECTION:
  case K_DOUBLE_ILLUMINATE:
  case K_HOLLOW:
  case K_OPEN:
  case K_INVERSE: return true;
  default: return false;
  }
}

/* Tokens that would go on with an expression, or take it as an operand:
 * a hole must not have one just before or just after it. */
static bool joins_expression(int kind) {
  switch (kind) {
  case '+':
  case '-':
  case '*':
  case '/':
  case '.':
  case '(':
  case '?':
  case ':':
  case '&':
  case '|':
  case '=':
  case '!':
  case LE:
  case GE:
  case NE: return true;
  default: return false;
  }
}

static bool numeric(int kind) {
  return kind == VAL_FLOAT || kind == VAL_VECTOR || kind == VAL_COLOUR;
}

/* The same value, bit for bit (a thing: the same thing). */
static bool same_value(const value *a, const value *b) {
  if (a->kind != b->kind || a->dim != b->dim) return false;
  if (numeric(a->kind)) {
    /* (a float from a vector's member carries the vector: value_plain) */
    int n = a->dim > 1 ? a->dim : 1;
    return memcmp(a->u.v, b->u.v, (size_t)n * sizeof(double)) == 0;
  }
  if (a->kind == VAL_NONE) return true;
  return memcmp(&a->u, &b->u, sizeof(void *)) == 0;
}

/* ---- The table ------------------------------------------------------- */

static size_t slot_hash(uint32_t file, uint32_t tok) {
  uint64_t k = ((uint64_t)file << 32) ^ tok;
  k *= 0x9E3779B97F4A7C15ull;
  return (size_t)(k >> 24);
}

static stc_tmpl **find_slot(stcache *c, uint32_t file, uint32_t tok) {
  size_t mask = c->cap - 1;
  for (size_t i = slot_hash(file, tok) & mask;; i = (i + 1) & mask) {
    stc_tmpl **e = &c->slots[i];
    if (!*e || ((*e)->file == file && (*e)->tok == tok)) return e;
  }
}

static stc_tmpl *lookup(const lang *L, uint32_t file, uint32_t tok) {
  stcache *c = L->stc;
  return c ? *find_slot(c, file, tok) : NULL;
}

static void insert(lang *L, stc_tmpl *t) {
  stcache *c = L->stc;
  if (2 * (c->n + 1) > c->cap) {
    stc_tmpl **old = c->slots;
    size_t n = c->cap;
    c->cap = n ? n * 2 : 64;
    c->slots = xcalloc(c->cap, sizeof *c->slots);
    for (size_t i = 0; i < n; i++)
      if (old[i]) *find_slot(c, old[i]->file, old[i]->tok) = old[i];
    free(old);
  }
  *find_slot(c, t->file, t->tok) = t;
  c->n++;
}

void stc_reset(lang *L) {
  stcache *c = L->stc;
  if (!c) return;
  free(c->slots);
  arena_free(&c->mem);
  free(c);
  L->stc = NULL;
}

/* ---- Learning -------------------------------------------------------- */

typedef struct stc_build {
  lang *L;
  stcache *c;
  const srcfile *f;
  uint32_t t0, end;
  bool covered[STC_MAX_TOKENS]; /* identifiers a hole or a pin reads */
  stc_hole holes[STC_MAX_NODES];
  int n_holes;
  stc_pin pins[STC_MAX_NODES];
  int n_pins;
  stc_ident idents[STC_MAX_NODES];
  int n_idents;
  uint32_t n_nodes;
  bool bad;
} stc_build;

/* The token of f at byte offset off among tokens lo to hi - 1, or hi. */
static uint32_t token_at(const srcfile *f, uint32_t lo, uint32_t hi,
                         uint32_t off) {
  uint32_t a = lo, b = hi;
  while (a < b) {
    uint32_t m = a + (b - a) / 2;
    if (f->pos[m] < off)
      a = m + 1;
    else
      b = m;
  }
  return a < hi && f->pos[a] == off ? a : hi;
}

static sym_id ident_sym(const srcfile *f, uint32_t i) {
  uint32_t a = tok_aux(f->kind[i]);
  return a ? a - 1 : source_ident_at((srcloc){f->id, f->pos[i]});
}

static int kind_at(const stc_build *b, uint32_t i) {
  return tok_kind(b->f->kind[i]);
}

/* Argument j of node (number ni in pre-order): a constant, a hole or a
 * pinned identifier. */
static void classify(stc_build *b, uint32_t ni, const ast *node, int j) {
  const value *v = &node->v[j];
  srcloc at = node->vloc[j];
  if (at.file != b->f->id) {
    b->bad = true;
    return;
  }
  uint32_t ti = token_at(b->f, b->t0, b->end, at.off);
  if (ti == b->end) {
    b->bad = true;
    return;
  }
  if (!numeric(v->kind)) {
    if (v->kind == VAL_NONE) return;
    /* a thing: only as an identifier that still names it */
    binding *bd =
        kind_at(b, ti) == IDENT ? sym_lookup(ident_sym(b->f, ti)) : NULL;
    if (!bd || bd->deprecated || !same_value(&bd->val, v) ||
        b->covered[ti - b->t0] || b->n_pins == STC_MAX_NODES) {
      b->bad = true;
      return;
    }
    b->covered[ti - b->t0] = true;
    b->pins[b->n_pins++] = (stc_pin){ident_sym(b->f, ti), *v};
    return;
  }
  uint32_t after;
  const xc_tree *x = xc_compile_at(b->L, b->f, ti, b->end, &after);
  /* no expression begins there (a keyword's place, as phong albedo's
     mark): a constant, as long as no identifier is left unread below */
  if (!x) return;
  const sym_id *ids;
  int n_ids = xc_tree_idents(x, &ids);
  if (n_ids == 0) return; /* a constant of the tokens */
  if (after >= b->end || joins_expression(kind_at(b, after)) ||
      (ti > b->t0 && joins_expression(kind_at(b, ti - 1))) ||
      b->n_holes == STC_MAX_NODES || b->n_idents + n_ids > STC_MAX_NODES) {
    b->bad = true;
    return;
  }
  /* the tree must give the argument again: nothing in it has side
     effects (token_ok), and it gave no message the first time */
  value now;
  if (!xc_tree_run(b->L, x, &now) || !same_value(&now, v)) {
    b->bad = true;
    return;
  }
  for (uint32_t i = ti; i < after; i++) {
    if (kind_at(b, i) != IDENT) continue;
    if (b->covered[i - b->t0]) {
      b->bad = true;
      return;
    }
    b->covered[i - b->t0] = true;
  }
  for (int k = 0; k < n_ids; k++) {
    binding *bd = sym_lookup(ids[k]);
    b->idents[b->n_idents++] = (stc_ident){ids[k], bd->val.kind, bd->val.dim};
  }
  b->holes[b->n_holes++] =
      (stc_hole){.tok = ti, .node = ni, .slot = (uint16_t)j, .expr = x};
}

/* Copies node and what follows it in its list into the cache, classifying
 * the arguments. */
static ast *copy_learn(stc_build *b, const ast *node) {
  ast *head = NULL, **link = &head;
  for (; node && !b->bad; node = node->next) {
    if (b->n_nodes == STC_MAX_NODES) {
      b->bad = true;
      break;
    }
    uint32_t ni = b->n_nodes++;
    ast *a = ast_clone_node(&b->c->mem, node);
    for (int j = 0; j < node->n && !b->bad; j++) classify(b, ni, node, j);
    a->kids = copy_learn(b, node->kids);
    *link = a;
    link = &a->next;
  }
  return head;
}

static int cmp_hole(const void *pa, const void *pb) {
  const stc_hole *a = pa, *b = pb;
  return a->tok < b->tok ? -1 : a->tok > b->tok;
}

/* The parser's view of token i (an identifier as the token of its
 * value's kind). */
static int parser_token(const srcfile *f, uint32_t i, sym_id *sym) {
  int k = tok_kind(f->kind[i]);
  *sym = SYM_NONE;
  if (k != IDENT) return k;
  *sym = ident_sym(f, i);
  binding *bd = sym_lookup(*sym);
  return bd ? source_id_token(bd->val.kind) : IDENT;
}

static bool build(stc_build *b, const ast *node, stc_tmpl *t) {
  for (uint32_t i = b->t0; i < b->end; i++)
    if (!token_ok(kind_at(b, i))) return false;
  /* the copy is made without the node's own next: the statement only */
  ast one = *node;
  one.next = NULL;
  t->root = copy_learn(b, &one);
  if (b->bad) return false;
  for (uint32_t i = b->t0; i < b->end; i++)
    if (kind_at(b, i) == IDENT && !b->covered[i - b->t0]) return false;
  qsort(b->holes, (size_t)b->n_holes, sizeof *b->holes, cmp_hole);
  arena *m = &b->c->mem;
  t->n_nodes = b->n_nodes;
  t->n_holes = b->n_holes;
  t->holes =
      arena_dup(m, b->holes, sizeof *b->holes * (size_t)(b->n_holes + 1));
  t->n_pins = b->n_pins;
  t->pins = arena_dup(m, b->pins, sizeof *b->pins * (size_t)(b->n_pins + 1));
  t->n_idents = b->n_idents;
  t->idents =
      arena_dup(m, b->idents, sizeof *b->idents * (size_t)(b->n_idents + 1));
  t->keyword = kind_at(b, b->t0);
  t->last_tok = parser_token(b->f, b->end - 1, &t->last_sym);
  t->last_at = b->f->pos[b->end - 1];
  t->prev_tok = parser_token(b->f, b->end - 2, &t->prev_sym);
  t->prev_at = b->f->pos[b->end - 2];
  t->last_ident = SYM_NONE;
  for (uint32_t i = b->t0; i < b->end; i++)
    if (kind_at(b, i) == IDENT) t->last_ident = ident_sym(b->f, i);
  return true;
}

void stc_learn(lang *L, const ast *node, srcloc at, bool lookahead) {
  source *s = &L->src;
  if (lookahead || !node || L->opt->dump_ast || L->opt->no_templates ||
      L->n_fns || L->aborted || L->parses[L->nesting].array_state ||
      s->n_frames == 0)
    return;
  frame *f = &s->frames[s->n_frames - 1];
  /* the statement's tokens, delivered one after the other from this
     frame, the last one just now, with no message since their run
     began */
  if (s->run_file != f->file || s->run_frame != s->n_frames - 1 ||
      s->run_next != f->pos || s->run_diags != diag_count() ||
      at.file != f->file->id)
    return;
  uint32_t t0 = token_at(f->file, s->run_start, s->run_next, at.off);
  if (t0 == s->run_next || f->pos - t0 < 3 || f->pos - t0 > STC_MAX_TOKENS ||
      !stc_starts(tok_kind(f->file->kind[t0])) || !source_frame_repeats(L, f))
    return;
  stc_tmpl *t = lookup(L, f->file->id, t0);
  if (t && !(t->stale && t->relearnt < STC_MAX_RELEARN)) return;
  if (!L->stc) L->stc = xcalloc(1, sizeof *L->stc);
  bool fresh = !t;
  int relearnt = t ? t->relearnt + 1 : 0;
  if (fresh) t = arena_alloc(&L->stc->mem, sizeof *t);
  *t = (stc_tmpl){
      .file = f->file->id, .tok = t0, .end = f->pos, .relearnt = relearnt};
  /* zeroed: no identifier covered, nothing found yet */
  stc_build *b = xcalloc(1, sizeof *b);
  b->L = L;
  b->c = L->stc;
  b->f = f->file;
  b->t0 = t0;
  b->end = f->pos;
  unsigned long diags = diag_count();
  t->ok = build(b, node, t);
  /* running the holes said nothing: they said nothing the first time */
  if (diag_count() != diags) t->ok = false;
  free(b);
  if (fresh) insert(L, t);
}

/* ---- Using ----------------------------------------------------------- */

/* Whether the grammar takes an object where the parser is: at the top
 * of the scene or of a #declare's value, or first thing in a block of
 * objects. */
static bool object_expected(const lang *L) {
  const nested_parse *np = &L->parses[L->nesting];
  if (L->n_open_braces > np->brace_base) {
    switch (L->open_brace_kw[L->n_open_braces - 1]) {
    case K_UNION:
    case K_MERGE:
    case K_INTERSECTION:
    case K_DIFFERENCE:
    case K_LIGHT_GROUP:
    case K_OBJECT:
    case K_CLIPPED_BY:
    case K_BOUNDED_BY: return true;
    default: return false;
    }
  }
  return np->start == START_SCENE || np->start == START_DECL;
}

const stc_tmpl *stc_replay(lang *L, uint32_t i) {
  source *s = &L->src;
  frame *f = &s->frames[s->n_frames - 1];
  stc_tmpl *t = lookup(L, f->file->id, i);
  if (!t || !t->ok || t->end > f->end || L->n_fns ||
      L->parses[L->nesting].array_state || !object_expected(L))
    return NULL;
  for (int k = 0; k < t->n_pins; k++) {
    binding *bd = sym_lookup(t->pins[k].sym);
    if (!bd || bd->deprecated || !same_value(&bd->val, &t->pins[k].val)) {
      t->stale = true;
      return NULL;
    }
  }
  for (int k = 0; k < t->n_idents; k++) {
    binding *bd = sym_lookup(t->idents[k].sym);
    if (!bd || bd->deprecated || bd->val.kind != t->idents[k].kind ||
        bd->val.dim != t->idents[k].dim) {
      t->stale = true;
      return NULL;
    }
  }
  for (int k = 0; k < t->n_holes; k++)
    if (!xc_tree_run(L, t->holes[k].expr, &t->holes[k].val))
      return NULL; /* not reached: its identifiers were checked */
  f->pos = t->end;
  s->last = (srcloc){t->file, t->last_at};
  if (t->last_ident != SYM_NONE) L->last_ident = t->last_ident;
  return t;
}

static void after_replay(lang *L, const stc_tmpl *t) {
  L->prev_tok = t->prev_tok;
  L->prev_loc = (srcloc){t->file, t->prev_at};
  L->prev_tok_sym = t->prev_sym;
  L->last_tok = t->last_tok;
  L->last_loc = (srcloc){t->file, t->last_at};
  L->last_tok_sym = t->last_sym;
}

int stc_keyword(const stc_tmpl *t) {
  return t->keyword;
}

typedef struct stc_copy {
  lang *L;
  const stc_tmpl *t;
  uint32_t n;
  ast *nodes[STC_MAX_NODES];
} stc_copy;

static ast *copy_out(stc_copy *cp, const ast *node) {
  ast *head = NULL, **link = &head;
  for (; node; node = node->next) {
    ast *a = ast_clone_node(&cp->L->ast_mem, node);
    cp->nodes[cp->n++] = a;
    a->kids = copy_out(cp, node->kids);
    *link = a;
    link = &a->next;
  }
  return head;
}

ast *stc_instance(lang *L, const stc_tmpl *t) {
  stc_copy cp = {.L = L, .t = t};
  L->scene->n_templated++;
  after_replay(L, t);
  ast *root = copy_out(&cp, t->root);
  for (int k = 0; k < t->n_holes; k++) {
    const stc_hole *h = &t->holes[k];
    cp.nodes[h->node]->v[h->slot] = h->val;
  }
  return root;
}
