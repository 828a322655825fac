#include "lang/diag.h"

#include <stdlib.h>
#include <string.h>

#include "lang/srcfile.h"

static struct {
  FILE *out;
  int errors;
  unsigned long messages; /* of every level, shown or not */
  bool quiet_warnings;
  diag_context_fn context;
  void *context_ud;
} diag = {NULL, 0, 0, false, NULL, NULL};

static FILE *stream(void) {
  return diag.out ? diag.out : stderr;
}

static const char *level_name(diag_level level) {
  switch (level) {
  case DIAG_ERROR: return "error";
  case DIAG_WARNING: return "warning";
  case DIAG_NOTE: return "note";
  }
  return "error";
}

void diag_format_loc(srcloc at, char *buf, size_t size) {
  srcfile *f = at.file == UINT32_MAX ? NULL : srcfile_get(at.file);
  if (!f) {
    snprintf(buf, size, "<command line>");
    return;
  }
  uint32_t line, col;
  srcfile_linecol(f, at.off, &line, &col);
  snprintf(buf, size, "%s:%u:%u", f->name, line, col);
}

/* The source line, then a caret under the column.  Tabs in the line are
 * repeated in the caret line so that the caret lines up in any editor. */
static void show_line(FILE *out, srcfile *f, uint32_t off) {
  size_t len;
  const char *line = srcfile_line(f, off, &len);
  if (!line) return;
  /* control characters would upset the terminal: shown as '?' */
  fputc(' ', out);
  for (size_t i = 0; i < len; i++) {
    unsigned char c = (unsigned char)line[i];
    fputc(c < 32 && c != '\t' ? '?' : c, out);
  }
  fputs("\n ", out);
  uint32_t lineno, col;
  srcfile_linecol(f, off, &lineno, &col);
  for (uint32_t i = 0; i + 1 < col && i < len; i++)
    fputc(line[i] == '\t' ? '\t' : ' ', out);
  fputs("^\n", out);
}

void diag_vat(diag_level level, srcloc at, const char *fmt, va_list ap) {
  diag.messages++;
  if (level == DIAG_WARNING && diag.quiet_warnings) return;
  /* the message is made whole in memory, then written at once: stderr
     has no buffer, and a write per character made a warning repeated by
     a loop cost more than the loop */
  char *text = NULL;
  size_t text_len = 0;
  FILE *mem = open_memstream(&text, &text_len);
  FILE *out = mem ? mem : stream();
  srcfile *f = at.file == UINT32_MAX ? NULL : srcfile_get(at.file);
  if (f) {
    char where[512];
    diag_format_loc(at, where, sizeof where);
    fprintf(out, "%s: %s: ", where, level_name(level));
  } else {
    fprintf(out, "scry: %s: ", level_name(level));
  }
  vfprintf(out, fmt, ap);
  fputc('\n', out);
  if (f) show_line(out, f, at.off);
  if (level != DIAG_NOTE && diag.context) diag.context(diag.context_ud, out);
  if (mem) {
    fclose(mem);
    fwrite(text, 1, text_len, stream());
    fflush(stream());
    free(text);
  }
  if (level == DIAG_ERROR) diag.errors++;
}

void diag_at(diag_level level, srcloc at, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  diag_vat(level, at, fmt, ap);
  va_end(ap);
}

void diag_plain(diag_level level, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  diag_vat(level, SRCLOC_NONE, fmt, ap);
  va_end(ap);
}

void diag_set_context(diag_context_fn fn, void *ud) {
  diag.context = fn;
  diag.context_ud = ud;
}

int diag_error_count(void) {
  return diag.errors;
}

unsigned long diag_count(void) {
  return diag.messages;
}

bool diag_too_many(void) {
  return diag.errors >= DIAG_MAX_ERRORS;
}

void diag_set_quiet_warnings(bool quiet) {
  diag.quiet_warnings = quiet;
}

void diag_reset(void) {
  diag.errors = 0;
  diag.context = NULL;
  diag.context_ud = NULL;
}

void diag_set_stream(FILE *out) {
  diag.out = out;
}
