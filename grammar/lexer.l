/* The scene-language lexer: turns one file's text into its token arrays
 * (srcfile.kind, srcfile.pos).  It runs once per file.  Keywords are
 * recognised here through the parser's own token table, so the list of
 * keywords exists only once, in parser.y.  A string may run over several
 * lines, as in POV-Ray. */
%option reentrant noyywrap nounput noinput never-interactive 8bit
%option prefix="lexer_" extra-type="struct lex_state *"
%option nodefault warn fast

%top{
#include <config.h>
/* flex's buffer, which the text passes through a piece at a time, and
   the most it asks YY_INPUT for at once */
#define YY_READ_BUF_SIZE (64 * 1024)
#define YY_BUF_SIZE      (128 * 1024)
}

%{
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "lang/lex.h"
#include "lang/source.h"
#include "lang/diag.h"
#include "lang/srcfile.h"
#include "lang/symtab.h"
#include "parser.h"
#include "util/arena.h"
#include "util/pair.h"

/* Lexing stops reporting after this many errors in one file: a binary
 * file given as a scene would otherwise print one message per byte. */
#define LEX_MAX_ERRORS 10

struct lex_state {
  srcfile *file;
  /* flex reads the text through YY_INPUT, from `in` up to `stop`, into a
     buffer of its own: the text is never written (a big file is a
     read-only mapping of it, srcfile.c).  `at` is the offset of the next
     match's start, `tok` that of the current one. */
  uint32_t in, stop, at, tok;
  /* a NUL byte was fed (at offset nul): the file is binary and the scan
     ends there */
  bool binary;
  uint32_t nul;
  uint32_t cap;
  int comment_depth;
  uint32_t comment_start;
  bool ok;
  /* Messages are printed after the scan: a file lexed in two halves keeps
   * only some of each half's (lex_split). */
  int n_errors;
  uint32_t error_off[LEX_MAX_ERRORS];
  char error_msg[LEX_MAX_ERRORS][96];
  bool error_is_warning[LEX_MAX_ERRORS];
  /* The second half of a split file (lex_file) is lexed on its own
     thread, which must not touch the symbol table: its identifiers are
     interned when its tokens are taken. */
  bool no_symbols;
  /* The part lexed after the split point by the main thread: from the
     first token the second half also has, at the same place and of the
     same kind, the rest is the second half's (other_at: its index). */
  const srcfile *other;
  uint32_t other_from, other_at;
  int tries;
  bool synced;
};

/* After the token where the two halves meet the scan stops. */
#define YY_BREAK                                                               \
  if (yyextra->synced) return 0;                                               \
  break;

#define OFF() (yyextra->tok)

#define YY_INPUT(buf, result, max_size)                                        \
  (result) = feed(yyextra, (buf), (size_t)(max_size))
#define YY_USER_ACTION                                                         \
  yyextra->tok = yyextra->at;                                                  \
  yyextra->at += (uint32_t)yyleng;
/* Puts back all of the current match but its first byte. */
#define LESS_ALL_BUT_FIRST()                                                   \
  do {                                                                         \
    yyless(1);                                                                 \
    yyextra->at = yyextra->tok + 1;                                            \
  } while (0)

static size_t feed(struct lex_state *s, char *buf, size_t max);

static void emit(struct lex_state *s, int kind, uint32_t off);
static void number(struct lex_state *s, uint32_t off);
static bool vector_literal(struct lex_state *s, uint32_t off);
static void list_comma(struct lex_state *s, const char *text, size_t len);
static void lex_error(struct lex_state *s, uint32_t off, const char *msg);
static void lex_message(struct lex_state *s, uint32_t off, const char *msg,
                        bool warning);
static void word(struct lex_state *s, const char *text, size_t len,
                 uint32_t off);
static void directive(struct lex_state *s, const char *text, size_t len,
                      uint32_t off);
%}

DIGIT   [0-9]
EXP     [eE][+-]?{DIGIT}+
ID      [A-Za-z_][A-Za-z0-9_]*
NUM     ({DIGIT}+("."{DIGIT}*)?{EXP}?|"."{DIGIT}+{EXP}?)
SP      [ \t\r\n\f\v]*
SNUM    [+-]?{SP}{NUM}
/* a vector of 2 to 5 literal numbers: one token after a comma (see
   vector_literal) */
VECLIT  "<"{SP}{SNUM}{SP}(","{SP}{SNUM}{SP}){1,4}">"

%x COMMENT

%%

"/*"                 { yyextra->comment_depth = 1;
                       yyextra->comment_start = OFF(); BEGIN(COMMENT); }
<COMMENT>"/*"        { yyextra->comment_depth++; }
<COMMENT>"*/"        { if (--yyextra->comment_depth == 0) BEGIN(INITIAL); }
<COMMENT>[^/*]+      { }
<COMMENT>[/*]        { }
<COMMENT><<EOF>>     { lex_error(yyextra, yyextra->comment_start,
                                 "unterminated /* comment");
                       yyterminate(); }

"//"[^\n]*           { }
[ \t\r\n\f\v]+       { }

{NUM}                { number(yyextra, OFF()); }

{VECLIT}             { if (!vector_literal(yyextra, OFF()))
                         LESS_ALL_BUT_FIRST(); }
{VECLIT}{SP}","{SP}  { if (!vector_literal(yyextra, OFF()))
                         LESS_ALL_BUT_FIRST();
                       else
                         list_comma(yyextra, yytext, yyleng); }

\"([^"\\]|\\(.|\n))*\"  { emit(yyextra, STRING, OFF()); }
\"([^"\\]|\\(.|\n))*\\?  { lex_error(yyextra, OFF(),
                                 "this string is not closed (the file ends first)"); }

{ID}                 { word(yyextra, yytext, yyleng, OFF()); }
"#"[ \t\r\n\f\v]*{ID} { directive(yyextra, yytext, yyleng, OFF()); }
"#"                  { lex_message(yyextra, OFF(), "a '#' with no directive name after it is ignored", true); }

"<="                 { emit(yyextra, LE, OFF()); }
">="                 { emit(yyextra, GE, OFF()); }
"!="                 { emit(yyextra, NE, OFF()); }
[{}()\[\]<>,;=+\-*/?:!&|.] { emit(yyextra, (unsigned char)yytext[0], OFF()); }

\xEF\xBB\xBF         { if (OFF() != 0) lex_error(yyextra, OFF(), "stray byte-order mark"); }
.                    { char msg[64];
                       unsigned char c = (unsigned char)yytext[0];
                       if (c >= 32 && c < 127)
                         snprintf(msg, sizeof msg, "stray character '%c'", c);
                       else
                         snprintf(msg, sizeof msg, "stray byte 0x%02x", c);
                       lex_error(yyextra, OFF(), msg); }

%%

/* Tokens of the part after the split point that are tried against the
 * second half's before giving up on it (they meet at the first token of
 * the second half's as a rule). */
#define LEX_SYNC_TRIES 64

/* Is a token of `kind` at `off` where the second half has one of the same
 * kind?  Then everything the second half found from there on is what this
 * scan would find: the same rules from the same place and start state, and
 * the same token before it (the one choice that looks back, a vector
 * literal's, sees the kind of the token before). */
static bool meets_other(struct lex_state *s, int kind, uint32_t off) {
  const srcfile *o = s->other;
  while (s->other_at < o->n_tok && o->pos[s->other_at] < off) s->other_at++;
  if (s->other_at < o->n_tok && o->pos[s->other_at] == off &&
      tok_kind(o->kind[s->other_at]) == kind)
    return s->synced = true;
  if (++s->tries > LEX_SYNC_TRIES) s->other = NULL;
  return false;
}

/* Has the scan reached the second half's tokens (and so stopped)? */
static bool at_other(struct lex_state *s, int kind, uint32_t off) {
  return s->other && off >= s->other_from && meets_other(s, kind, off);
}

static void emit_raw(struct lex_state *s, int kind, uint32_t aux,
                     uint32_t off) {
  srcfile *f = s->file;
  if (f->n_tok == s->cap) {
    s->cap = s->cap ? s->cap * 2 : 1024;
    f->kind = xrealloc(f->kind, s->cap * sizeof *f->kind);
    f->pos = xrealloc(f->pos, s->cap * sizeof *f->pos);
  }
  f->kind[f->n_tok] = (uint32_t)kind | aux << TOK_KIND_BITS;
  f->pos[f->n_tok] = off;
  f->n_tok++;
}

static void emit_packed(struct lex_state *s, int kind, uint32_t aux,
                        uint32_t off) {
  if (!at_other(s, kind, off)) emit_raw(s, kind, aux, off);
}

static void emit(struct lex_state *s, int kind, uint32_t off) {
  emit_packed(s, kind, 0, off);
}

/* Numbers are decoded once, here, so that loops and macros replaying the
 * token do not parse its text again.  From the file's text, which has the
 * room after it that lex_number reads (flex's buffer has not). */
static void number(struct lex_state *s, uint32_t off) {
  /* before its value is stored: a number the second half has is its */
  if (at_other(s, NUMBER, off)) return;
  double v = lex_number(s->file->text + off, NULL);
  srcfile *f = s->file;
  uint32_t aux = 0;
  if (v < (double)(TOK_INT - 1) && v == (double)(uint32_t)v) {
    aux = TOK_INT | (uint32_t)v;
  } else if (f->n_nums + 1 < TOK_INT) {
    uint32_t n = f->n_nums;
    if (n == 0 || (n >= 64 && (n & (n - 1)) == 0))
      f->nums = xrealloc(f->nums, (n ? 2 * n : 64) * sizeof *f->nums);
    f->nums[f->n_nums++] = v;
    aux = f->n_nums;
  }
  emit_raw(s, NUMBER, aux, off);
}

/* A vector of literal numbers, <1, -2.5, 3>, is one token (VECTOR_LIT),
 * decoded from the text when delivered: the bulk lists of a mesh2 are
 * mostly such vectors, and one token instead of seven keeps a
 * million-triangle mesh2's tokens at a quarter of the size (and a
 * translate <1, 2, 3> in a loop costs the parser one token).  A '<' opens
 * a vector wherever the token before it cannot end an operand (after a
 * comma, a keyword such as rgb or translate, '=', '(' or '{'), since a
 * comparison needs an operand before it; after an operand (a number, an
 * identifier, ')', x...) the '<' is an ordinary token and the rest is
 * lexed again (false). */
static bool vector_literal(struct lex_state *s, uint32_t off) {
  srcfile *f = s->file;
  /* after a literal vector, another opens (vrotate(<1, 0, 0> <0, 90, 0>),
     as POV-Ray reads it): comparing two vectors means nothing */
  int before = f->n_tok > 0 ? tok_kind(f->kind[f->n_tok - 1]) : 0;
  if (before != VECTOR_LIT && f->n_tok > 0 && source_ends_operand(before)) {
    emit(s, '<', off);
    return false;
  }
  emit(s, VECTOR_LIT, off);
  return true;
}

/* The comma after a vector literal in a list (and the blanks either side
 * of it) is taken in the same match, a mesh2's lists being mostly that:
 * one match of flex's instead of three.  The comma is the match's last
 * byte that is not blank. */
static void list_comma(struct lex_state *s, const char *text, size_t len) {
  if (s->synced) return;
  size_t k = len - 1;
  while (text[k] != ',') k--;
  emit(s, ',', s->tok + (uint32_t)k);
}

static void lex_message(struct lex_state *s, uint32_t off, const char *msg,
                        bool warning) {
  if (!warning) s->ok = false;
  if (s->n_errors == LEX_MAX_ERRORS) return;
  s->error_is_warning[s->n_errors] = warning;
  s->error_off[s->n_errors] = off;
  snprintf(s->error_msg[s->n_errors], sizeof s->error_msg[0], "%s", msg);
  s->n_errors++;
}

static void lex_error(struct lex_state *s, uint32_t off, const char *msg) {
  lex_message(s, off, msg, false);
}

static void word(struct lex_state *s, const char *text, size_t len,
                 uint32_t off) {
  int kw = lex_keyword(text, len);
  if (kw) {
    emit(s, kw, off);
    return;
  }
  if (s->no_symbols) {
    emit_packed(s, IDENT, 0, off);
    return;
  }
  sym_id sym = sym_intern(text, len);
  emit_packed(s, IDENT, sym + 1 < TOK_INT ? sym + 1 : 0, off);
}

static void directive(struct lex_state *s, const char *text, size_t len,
                      uint32_t off) {
  const char *name = text + 1;
  while (*name == ' ' || *name == '\t' || *name == '\r' || *name == '\n' ||
         *name == '\f' || *name == '\v')
    name++;
  size_t n = len - (size_t)(name - text);
  int kw = lex_directive(name, n);
  if (kw) {
    emit(s, kw, off);
    return;
  }
  char msg[96];
  snprintf(msg, sizeof msg, "unknown directive '#%.*s'", (int)(n > 40 ? 40 : n),
           name);
  lex_error(s, off, msg);
}

/* flex's YY_INPUT: the next bytes of the part being scanned.  A NUL
 * byte among them makes the file binary, not a scene: the scan ends, and
 * one message says so (lex_file) instead of one per stray byte. */
static size_t feed(struct lex_state *s, char *buf, size_t max) {
  size_t n = s->stop - s->in;
  if (n > max) n = max;
  memcpy(buf, s->file->text + s->in, n);
  const char *nul = memchr(buf, '\0', n);
  if (nul) {
    s->binary = true;
    s->nul = s->in + (uint32_t)(nul - buf);
    return 0;
  }
  s->in += (uint32_t)n;
  return n;
}

/* Scans the text's bytes [from, to) into s (the text of s->file: the
 * second half's part has the file's). */
static void scan(struct lex_state *s, uint32_t from, uint32_t to) {
  yyscan_t scanner;
  if (lexer_lex_init_extra(s, &scanner)) abort();
  s->in = s->at = from;
  s->stop = to;
  lexer_lex(scanner);
  lexer_lex_destroy(scanner);
}

static void lex_state_init(struct lex_state *s, srcfile *f, uint32_t len) {
  memset(s, 0, sizeof *s);
  s->file = f;
  s->ok = true;
  /* room for a token per four bytes of text (a mesh2's lists make one
     per five or so) at once: growing by copies would touch every page
     of the arrays again */
  s->cap = len / 4 + 1024;
  f->kind = xmalloc(s->cap * sizeof *f->kind);
  f->pos = xmalloc(s->cap * sizeof *f->pos);
}

/* ---- Big files on two threads ----------------------------------------

   A file of lex_split_min bytes or more is lexed in two halves at once.
   The split point p is a newline near the middle.  The main thread lexes
   [0, p), and the second thread [p + 1, end) into arrays of its own.
   Then the main thread goes back to the start of its last token (or of a
   vector literal the end may have cut: a '<' followed only by numbers,
   commas and signs), lexes on over the real text, and stops at the first
   token the second
   half also has at the same place with the same kind; the second half's
   tokens from there on are taken, with its numbers renumbered and its
   identifiers interned in file order, so that the tokens, the numbers
   and the symbol numbers are exactly those of one scan.  A newline at p
   ends a line comment there as the buffer's end does; a block comment,
   a string or a '#' open across p is an error of the first half at its
   start, after its last token, so the rescan reads it again; of the
   second half's messages only those from the meeting point on are
   kept.  A scan that fills its list of messages falls back to one scan
   of the file, which reports them. */
uint32_t lex_split_min = 4u << 20;
unsigned lex_splits_joined;

typedef struct lex_half {
  srcfile part; /* its tokens and numbers */
  struct lex_state st;
  uint32_t from, to;
} lex_half;

static void *lex_half_run(void *arg) {
  lex_half *h = arg;
  scan(&h->st, h->from, h->to);
  return NULL;
}

/* Drops the first half's tokens from its last one (or the '<' of a vector
 * literal the split may have cut) on, with their numbers; returns where
 * the rescan starts. */
static uint32_t back_to_safe(srcfile *f) {
  if (f->n_tok == 0) return 0;
  uint32_t k = f->n_tok - 1, j = k;
  for (;;) {
    int kind = tok_kind(f->kind[j]);
    if (kind == '<') {
      k = j;
      break;
    }
    if (j == 0 || !(kind == NUMBER || kind == ',' || kind == '+' || kind == '-'))
      break;
    j--;
  }
  for (uint32_t i = k; i < f->n_tok; i++) {
    uint32_t aux = tok_aux(f->kind[i]);
    if (tok_kind(f->kind[i]) == NUMBER && aux && !(aux & TOK_INT) &&
        aux - 1 < f->n_nums)
      f->n_nums = aux - 1;
  }
  f->n_tok = k;
  return f->pos[k];
}

/* Forgets the messages at offsets from r on, and whether they were
 * errors. */
static void drop_messages_from(struct lex_state *s, uint32_t r) {
  int n = 0;
  s->ok = true;
  for (int i = 0; i < s->n_errors && s->error_off[i] < r; i++, n++)
    if (!s->error_is_warning[i]) s->ok = false;
  s->n_errors = n;
}

/* The second half's tokens are taken on two threads when there are at
 * least this many. */
#define TAKE_PARALLEL_MIN 65536

/* A part of the second half's tokens to copy: [from, to) into f's from
 * `at`, its numbers renumbered (the second half's `first` is f's
 * `base`), its identifiers left to be interned (their number). */
typedef struct take_part {
  srcfile *f;
  const srcfile *o;
  uint32_t from, to, at, base, first, idents;
} take_part;

static void *take_part_run(void *arg) {
  take_part *p = arg;
  uint32_t *kind = p->f->kind + p->at, *pos = p->f->pos + p->at, idents = 0;
  for (uint32_t i = p->from; i < p->to; i++) {
    uint32_t w = p->o->kind[i];
    int k = tok_kind(w);
    uint32_t aux = tok_aux(w);
    if (k == NUMBER && aux && !(aux & TOK_INT)) {
      uint32_t n = p->base + (aux - 1 - p->first);
      w = (uint32_t)k | (n + 1 < TOK_INT ? n + 1 : 0) << TOK_KIND_BITS;
    } else if (k == IDENT) {
      idents++;
    }
    *kind++ = w;
    *pos++ = p->o->pos[i];
  }
  p->idents = idents;
  return NULL;
}

/* Appends the second half's tokens from index `from` to f's. */
static void take_other(struct lex_state *s, const srcfile *o, uint32_t from) {
  srcfile *f = s->file;
  uint32_t m = o->n_tok - from;
  if (f->n_tok + m + 1 > s->cap) {
    s->cap = f->n_tok + m + 1;
    f->kind = xrealloc(f->kind, s->cap * sizeof *f->kind);
    f->pos = xrealloc(f->pos, s->cap * sizeof *f->pos);
  }
  /* its numbers from the first taken token's on follow f's */
  uint32_t first = o->n_nums;
  for (uint32_t i = from; i < o->n_tok; i++) {
    uint32_t aux = tok_aux(o->kind[i]);
    if (tok_kind(o->kind[i]) == NUMBER && aux && !(aux & TOK_INT)) {
      first = aux - 1;
      break;
    }
  }
  uint32_t base = f->n_nums, count = o->n_nums - first;
  if (count) {
    f->nums = xrealloc(f->nums, (size_t)(base + count) * sizeof *f->nums);
    memcpy(f->nums + base, o->nums + first, count * sizeof *f->nums);
    f->n_nums = base + count;
  }
  /* the copy on two threads (it writes memory not used before, and a
     first write of a page costs more than the copy), then the
     identifiers interned in file order */
  uint32_t mid = from + (m >= TAKE_PARALLEL_MIN ? m / 2 : m);
  take_part part[2] = {{f, o, from, mid, f->n_tok, base, first, 0},
                       {f, o, mid, o->n_tok, f->n_tok + (mid - from), base,
                        first, 0}};
  run_pair(take_part_run, &part[0], &part[1], mid < o->n_tok);
  if (part[0].idents + part[1].idents)
    for (uint32_t i = f->n_tok; i < f->n_tok + m; i++) {
      if (tok_kind(f->kind[i]) != IDENT) continue;
      const char *t = f->text + f->pos[i];
      sym_id sym = sym_intern(t, lex_ident_len(t));
      uint32_t aux = sym + 1 < TOK_INT ? sym + 1 : 0;
      f->kind[i] = (uint32_t)IDENT | aux << TOK_KIND_BITS;
    }
  f->n_tok += m;
}

/* Lexes f on two threads into s (see above); false when it did not (no
 * split point, no thread, or a half's list of messages full), with s and
 * f as they were. */
static bool lex_split(srcfile *f, struct lex_state *s) {
  const char *text = f->text;
  uint32_t p = f->len / 2;
  while (p + 2 < f->len && text[p] != '\n') p++;
  if (p + 2 >= f->len) return false;
  lex_half h;
  memset(&h, 0, sizeof h);
  lex_state_init(&h.st, &h.part, f->len - p);
  h.part.text = f->text;
  h.st.no_symbols = true;
  h.from = p + 1;
  h.to = f->len;
  /* the keyword table is built on first use: not by two threads */
  parser_init();
  pthread_t th;
  bool ok = pthread_create(&th, NULL, lex_half_run, &h) == 0;
  if (ok) {
    scan(s, 0, p);
    pthread_join(th, NULL);
  }
  /* with as many messages as are kept, later ones would be unknown; a
     binary file is found (its first NUL) by one scan */
  ok = ok && s->n_errors < LEX_MAX_ERRORS && h.st.n_errors < LEX_MAX_ERRORS &&
       !s->binary && !h.st.binary;
  if (ok) {
    uint32_t r = back_to_safe(f);
    /* what the first half found from r on (a string, a comment or a '#'
       the split cut) is found again by the rescan */
    drop_messages_from(s, r);
    s->other = &h.part;
    s->other_from = p + 1;
    scan(s, r, f->len);
    s->other = NULL;
    if (s->synced) {
      /* the second half's messages before the meeting point were about
         text it did not start reading at a token */
      uint32_t q = h.part.pos[s->other_at];
      for (int i = 0; i < h.st.n_errors; i++)
        if (h.st.error_off[i] >= q)
          lex_message(s, h.st.error_off[i], h.st.error_msg[i],
                      h.st.error_is_warning[i]);
      take_other(s, &h.part, s->other_at);
      lex_splits_joined++;
    }
  } else {
    /* one scan again, from a clean start */
    f->n_tok = 0;
    f->n_nums = 0;
    s->n_errors = 0;
    s->ok = true;
    s->binary = false;
    s->comment_depth = 0;
  }
  free(h.part.kind);
  free(h.part.pos);
  free(h.part.nums);
  return ok;
}

bool lex_file(srcfile *f) {
  struct lex_state st;
  lex_state_init(&st, f, f->len);
  if (f->len < lex_split_min || !lex_split(f, &st)) scan(&st, 0, f->len);
  if (st.binary) {
    diag_error(((srcloc){f->id, st.nul}), "this is not a scene file: it "
               "holds binary data (a NUL byte at offset %u)", st.nul);
    f->n_tok = f->n_nums = 0;
    st.n_errors = 0;
    st.ok = false;
  }
  emit(&st, 0, f->len);
  for (int i = 0; i < st.n_errors; i++) {
    srcloc at = {f->id, st.error_off[i]};
    if (st.error_is_warning[i])
      diag_warning(at, "%s", st.error_msg[i]);
    else
      diag_error(at, "%s", st.error_msg[i]);
  }
  if (st.cap > f->n_tok) {
    f->kind = xrealloc(f->kind, f->n_tok * sizeof *f->kind);
    f->pos = xrealloc(f->pos, f->n_tok * sizeof *f->pos);
  }
  return st.ok;
}
