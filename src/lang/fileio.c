#include "lang/fileio.h"

#include <ctype.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "lang/expr.h"
#include "lang/lang.h"

static bool under(const char *path, const char *dir) {
  size_t n = strlen(dir);
  if (strncmp(path, dir, n) != 0) return false;
  return path[n] == '\0' || path[n] == '/' || (n == 1 && dir[0] == '/');
}

bool fileio_allowed(const char *path, const char *const *dirs, int n_dirs) {
  char real[PATH_MAX], folder[PATH_MAX];
  if (!realpath(path, real)) {
    /* a new file: its folder must exist and be allowed */
    snprintf(folder, sizeof folder, "%s", path);
    char *slash = strrchr(folder, '/');
    if (slash == folder)
      slash[1] = '\0';
    else if (slash)
      *slash = '\0';
    else
      snprintf(folder, sizeof folder, ".");
    if (!realpath(folder, real)) return false;
  }
  for (int i = 0; i < n_dirs; i++) {
    char d[PATH_MAX];
    if (dirs[i] && realpath(dirs[i], d) && under(real, d)) return true;
  }
  return false;
}

static int next_char(vfile *f) {
  int c = fgetc(f->fp);
  if (c == '\n') f->line++;
  return c;
}

/* Skips white space and the commas between items. */
static int skip_separators(vfile *f) {
  int c;
  do {
    c = next_char(f);
  } while (c != EOF && (isspace(c) || c == ','));
  return c;
}

bool fileio_at_end(vfile *f) {
  int c;
  do {
    c = next_char(f);
  } while (c != EOF && isspace(c));
  if (c == EOF) return true;
  /* a comma after the last item keeps the file open (POV-Ray: the next
     #read finds the end) */
  if (c == ',') return false;
  ungetc(c, f->fp);
  return false;
}

/* A number: [+-] digits [. digits] [e [+-] digits]. */
static bool read_number(vfile *f, int c, double *out) {
  char buf[64];
  size_t n = 0;
  while (c != EOF &&
         (isdigit(c) || c == '.' || c == 'e' || c == 'E' || c == '+' ||
          c == '-') &&
         n + 1 < sizeof buf) {
    buf[n++] = (char)c;
    c = next_char(f);
  }
  if (c != EOF) ungetc(c, f->fp);
  buf[n] = '\0';
  char *end;
  *out = strtod(buf, &end);
  return n > 0 && *end == '\0';
}

static int skip_space(vfile *f) {
  int c;
  do {
    c = next_char(f);
  } while (c != EOF && isspace(c));
  return c;
}

read_result fileio_read(lang *L, vfile *f, value *out, char *err,
                        size_t errsize) {
  int c = skip_separators(f);
  if (c == EOF) return READ_END;
  if (c == '"') {
    size_t cap = 64, n = 0;
    char *s = xmalloc(cap);
    while ((c = next_char(f)) != EOF && c != '"') {
      if (c == '\\') {
        int e = next_char(f);
        c = e == 'n' ? '\n' : e == 't' ? '\t' : e;
      }
      if (n + 1 == cap) s = xrealloc(s, cap *= 2);
      s[n++] = (char)c;
    }
    *out = value_string(L, s, n);
    free(s);
    if (c != '"') {
      snprintf(err, errsize, "a string is not closed");
      return READ_BAD;
    }
    return READ_OK;
  }
  if (c == '<') {
    double comp[5];
    int n = 0;
    for (;;) {
      c = skip_space(f);
      if (n == 5 || !read_number(f, c, &comp[n])) {
        snprintf(err, errsize, "a vector needs 2 to 5 numbers");
        return READ_BAD;
      }
      n++;
      c = skip_space(f);
      if (c == '>') break;
      if (c != ',') {
        snprintf(err, errsize, "expected ',' or '>' in a vector");
        return READ_BAD;
      }
    }
    if (n < 2) {
      snprintf(err, errsize, "a vector needs 2 to 5 numbers");
      return READ_BAD;
    }
    *out = value_vector(n, comp);
    return READ_OK;
  }
  double v;
  if (!read_number(f, c, &v)) {
    snprintf(err, errsize, "expected a float, vector or string literal");
    return READ_BAD;
  }
  *out = value_float(v);
  return READ_OK;
}

void fileio_write(vfile *f, const value *v) {
  switch ((value_kind)v->kind) {
  case VAL_STRING: fputs(v->u.str->s, f->fp); return;
  case VAL_FLOAT: fprintf(f->fp, "%g", v->u.v[0]); return;
  case VAL_VECTOR:
  case VAL_COLOUR:
    fputc('<', f->fp);
    for (int i = 0; i < v->dim; i++)
      fprintf(f->fp, "%s%g", i ? "," : "", v->u.v[i]);
    fputs("> ", f->fp);
    return;
  default: return;
  }
}
