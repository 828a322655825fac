/* Scene files and their tokens.  A file is read and lexed exactly once;
 * its tokens are kept in two parallel arrays (kind and byte offset) for
 * the life of the parse, so that loops, macros and repeated includes
 * replay them without lexing again.  A token's text is not copied: the
 * file text stays in memory and numbers, strings and names are decoded
 * from it when the token is delivered. */
#ifndef SCRY_LANG_SRCFILE_H
#define SCRY_LANG_SRCFILE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "lang/diag.h"
#include "lang/lex.h"

/* NUL bytes after every file's text: lex_number reads the 8 bytes at a
 * place before it knows where a number ends. */
#define SRCFILE_PAD LEX_NUMBER_PAD

typedef struct srcfile {
  uint32_t id;
  char *path; /* as opened */
  char *name; /* as shown in messages */
  char *dir;  /* folder of path, for relative includes */
  /* read-only, with SRCFILE_PAD NUL bytes after its len bytes (a big file
     is a mapping of it: see srcfile_load) */
  const char *text;
  uint32_t len;
  size_t mapped;        /* bytes mapped at text, 0 if it was read into memory */
  uint32_t *line_start; /* offsets of line starts, computed on demand */
  uint32_t n_lines;
  /* Token kinds (the last is 0, end of file), with a decoded value packed
     above TOK_KIND_BITS for identifiers and numbers: see tok_kind(). */
  uint32_t *kind;
  uint32_t *pos;  /* token start offsets */
  uint32_t n_tok; /* including the end token */
  double *nums;   /* values of the numbers that are not small integers */
  uint32_t n_nums;
  bool lexed_ok;
} srcfile;

/* A token's packed word: the kind in the low bits; for IDENT, above them,
 * the symbol + 1; for NUMBER, either TOK_INT with a small non-negative
 * integer value, or the index + 1 of its value in nums.  0 above the kind
 * means "decode the text" (too many symbols or numbers to pack). */
enum {
  TOK_KIND_BITS = 10,
  TOK_AUX_BITS = 32 - TOK_KIND_BITS,
  TOK_INT = 1u << (TOK_AUX_BITS - 1),
};
static inline int tok_kind(uint32_t w) {
  return (int)(w & ((1u << TOK_KIND_BITS) - 1));
}
static inline uint32_t tok_aux(uint32_t w) {
  return w >> TOK_KIND_BITS;
}

/* Reads and lexes path.  Returns NULL when the file cannot be read (the
 * caller reports that, since it knows who asked).  Lexical errors are
 * reported with their location and leave lexed_ok false.  The same path
 * is loaded only once.  A regular file of SRCFILE_MAP_MIN bytes or more is
 * mapped, not copied: its pages are the system's file cache, with nothing
 * to allocate or clear.  Such a file cut short while scry runs ends it
 * with a message (and exit status 1) at the first read past its new end,
 * as the system reports that read. */
#define SRCFILE_MAP_MIN (1u << 20)
srcfile *srcfile_load(const char *path, const char *name);
/* A file made from a string (command-line declarations, tests). */
srcfile *srcfile_from_string(const char *name, const char *text);
srcfile *srcfile_get(uint32_t id);
void srcfile_linecol(srcfile *f, uint32_t off, uint32_t *line, uint32_t *col);
/* The text of the line holding off, without its newline. */
const char *srcfile_line(srcfile *f, uint32_t off, size_t *len);
void srcfile_free_all(void);

#endif
