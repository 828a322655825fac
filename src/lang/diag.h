/* Messages about a scene.  Every message that concerns a place in a scene
 * file is printed as
 *
 *   file:line:col: error: message
 *    source line
 *    ^
 *
 * followed by the chain of macro calls and includes that led there (the
 * token source installs a context printer for that).  Messages go to
 * stderr; errors are counted so that the caller can stop before
 * rendering. */
#ifndef SCRY_LANG_DIAG_H
#define SCRY_LANG_DIAG_H

#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

/* A place in a scene file: the file's id (srcfile) and a byte offset.
 * Line and column are computed only when a message is printed. */
typedef struct srcloc {
  uint32_t file;
  uint32_t off;
} srcloc;

#define SRCLOC_NONE ((srcloc){UINT32_MAX, 0})

/* After this many errors the parse stops: later errors are mostly echoes
 * of earlier ones. */
#define DIAG_MAX_ERRORS 20

typedef enum diag_level { DIAG_ERROR, DIAG_WARNING, DIAG_NOTE } diag_level;

void diag_at(diag_level level, srcloc at, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void diag_vat(diag_level level, srcloc at, const char *fmt, va_list ap);
#define diag_error(at, ...)   diag_at(DIAG_ERROR, (at), __VA_ARGS__)
#define diag_warning(at, ...) diag_at(DIAG_WARNING, (at), __VA_ARGS__)
#define diag_note(at, ...)    diag_at(DIAG_NOTE, (at), __VA_ARGS__)

/* A message with no place in a scene ("scry: error: ..."). */
void diag_plain(diag_level level, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Prints "file:line:col" of a place into buf (for "opened at ..."). */
void diag_format_loc(srcloc at, char *buf, size_t size);

/* The token source prints the chain of frames that led to the current
 * token after each error or warning with a location. */
typedef void (*diag_context_fn)(void *ud, FILE *out);
void diag_set_context(diag_context_fn fn, void *ud);

int diag_error_count(void);
/* Messages of every level so far (warnings too when they are quiet). */
unsigned long diag_count(void);
bool diag_too_many(void);
void diag_set_quiet_warnings(bool quiet);
/* Restarts counting (tests run several scenes in one process). */
void diag_reset(void);
/* Messages are written here; tests redirect it. Default stderr. */
void diag_set_stream(FILE *out);

#endif
