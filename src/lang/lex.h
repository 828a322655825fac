/* The lexer's interface (grammar/lexer.l) and the decoding of token text.
 * Keyword and directive names come from the parser's token table
 * (grammar/parser.y), the only list of them. */
#ifndef SCRY_LANG_LEX_H
#define SCRY_LANG_LEX_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct srcfile;

/* Fills f->kind and f->pos; false after a lexical error (reported). */
bool lex_file(struct srcfile *f);
/* Files of at least this many bytes (4 MiB) are lexed on two threads,
 * with the same tokens as one scan; tests lower it. */
extern uint32_t lex_split_min;
/* How many files took the second half's tokens (for tests). */
extern unsigned lex_splits_joined;

/* Token kind of a keyword or directive name, 0 if it is none.  "colour"
 * spellings are accepted wherever "color" is. */
int lex_keyword(const char *s, size_t n);
int lex_directive(const char *s, size_t n);
/* The name of a token kind as written in a scene ("sphere", "#declare",
 * "'{'"), for messages. */
const char *lex_token_name(int kind);
/* The bare spelling of a keyword token ("sphere"). */
const char *lex_keyword_name(int kind);

/* Decoding of token text starting at p.  lex_number reads the number's
 * digits 8 bytes at a time: p must have LEX_NUMBER_PAD readable bytes
 * after the number's end (every file's text has, srcfile.h). */
#define LEX_NUMBER_PAD 16
double lex_number(const char *p, size_t *len);
size_t lex_ident_len(const char *p);
/* Decodes the string literal at p (starting with the quote) into out,
 * which must have room for the literal's length.  Returns the decoded
 * length, or -1 with *bad set to the offset of an invalid escape. */
long lex_string(const char *p, char *out, size_t *literal_len, size_t *bad);

#endif
