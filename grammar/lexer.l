/* The scene-language lexer: turns one file's text into its token arrays
 * (srcfile.kind, srcfile.pos).  It runs once per file.  Keywords are
 * recognised here through the parser's own token table, so the list of
 * keywords exists only once, in parser.y.  A string may run over several
 * lines, as in POV-Ray. */
%option reentrant noyywrap nounput noinput never-interactive 8bit
%option prefix="lexer_" extra-type="struct lex_state *"
%option nodefault warn full

%top{
#include <config.h>
}

%{
#include <stdlib.h>
#include <string.h>

#include "lang/lex.h"
#include "lang/source.h"
#include "lang/diag.h"
#include "lang/srcfile.h"
#include "lang/symtab.h"
#include "parser.h"
#include "util/arena.h"

/* Lexing stops reporting after this many errors in one file: a binary
 * file given as a scene would otherwise print one message per byte. */
#define LEX_MAX_ERRORS 10

struct lex_state {
  srcfile *file;
  const char *base;
  uint32_t cap;
  int comment_depth;
  uint32_t comment_start;
  bool ok;
  /* Errors are printed after the scan: while it runs, flex keeps a NUL
   * after the current token in the text, which would cut the source line
   * shown under a message. */
  int n_errors;
  uint32_t error_off[LEX_MAX_ERRORS];
  char error_msg[LEX_MAX_ERRORS][96];
  bool error_is_warning[LEX_MAX_ERRORS];
};

#define OFF() ((uint32_t)(yytext - yyextra->base))

static void emit(struct lex_state *s, int kind, uint32_t off);
static void number(struct lex_state *s, const char *text, uint32_t off);
static bool vector_literal(struct lex_state *s, uint32_t off);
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

{NUM}                { number(yyextra, yytext, OFF()); }

{VECLIT}             { if (!vector_literal(yyextra, OFF())) yyless(1); }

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

static void emit_packed(struct lex_state *s, int kind, uint32_t aux, uint32_t off) {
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

static void emit(struct lex_state *s, int kind, uint32_t off) {
  emit_packed(s, kind, 0, off);
}

/* Numbers are decoded once, here, so that loops and macros replaying the
 * token do not parse its text again. */
static void number(struct lex_state *s, const char *text, uint32_t off) {
  double v = lex_number(text, NULL);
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
  emit_packed(s, NUMBER, aux, off);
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
  if (f->n_tok > 0 && source_ends_operand(tok_kind(f->kind[f->n_tok - 1]))) {
    emit(s, '<', off);
    return false;
  }
  emit(s, VECTOR_LIT, off);
  return true;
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

/* A file with a NUL byte in it is binary, not a scene: one message says
 * so instead of one per stray byte. */
static bool is_binary(const srcfile *f, uint32_t *at) {
  const char *nul = memchr(f->text, '\0', f->len);
  if (!nul) return false;
  *at = (uint32_t)(nul - f->text);
  return true;
}

bool lex_file(srcfile *f) {
  uint32_t nul;
  if (is_binary(f, &nul)) {
    diag_error(((srcloc){f->id, nul}), "this is not a scene file: it holds "
               "binary data (a NUL byte at offset %u)", nul);
    f->kind = malloc(sizeof *f->kind);
    f->pos = malloc(sizeof *f->pos);
    if (!f->kind || !f->pos) abort();
    f->kind[0] = 0;
    f->pos[0] = 0;
    f->n_tok = 1;
    return false;
  }
  yyscan_t scanner;
  struct lex_state st;
  memset(&st, 0, sizeof st);
  st.file = f;
  st.base = f->text;
  st.ok = true;
  /* room for a token per four bytes of text (a mesh2's lists make one
     per five or so) at once: growing by copies would touch every page
     of the arrays again */
  st.cap = f->len / 4 + 1024;
  f->kind = xmalloc(st.cap * sizeof *f->kind);
  f->pos = xmalloc(st.cap * sizeof *f->pos);
  if (lexer_lex_init_extra(&st, &scanner)) abort();
  /* The text was allocated with two trailing NULs, as flex requires. */
  YY_BUFFER_STATE buf = lexer__scan_buffer(f->text, f->len + 2, scanner);
  if (!buf) abort();
  lexer_lex(scanner);
  lexer__delete_buffer(buf, scanner);
  lexer_lex_destroy(scanner);
  emit(&st, 0, f->len);
  for (int i = 0; i < st.n_errors; i++) {
    srcloc at = {f->id, st.error_off[i]};
    if (st.error_is_warning[i])
      diag_warning(at, "%s", st.error_msg[i]);
    else
      diag_error(at, "%s", st.error_msg[i]);
  }
  if (st.cap > f->n_tok) {
    f->kind = realloc(f->kind, f->n_tok * sizeof *f->kind);
    f->pos = realloc(f->pos, f->n_tok * sizeof *f->pos);
  }
  return st.ok;
}
