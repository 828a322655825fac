#include "lang/srcfile.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "lang/lex.h"
#include "util/arena.h"

/* Scene text larger than this cannot be addressed by 32-bit offsets. */
#define MAX_FILE_BYTES 0xFFFFFF00u

static struct {
  srcfile **files;
  uint32_t n, cap;
} reg;

static char *dup_str(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (!d) abort();
  return memcpy(d, s, n);
}

static char *dir_of(const char *path) {
  const char *slash = strrchr(path, '/');
  if (!slash) return dup_str(".");
  size_t n = (size_t)(slash - path);
  if (n == 0) n = 1;
  char *d = malloc(n + 1);
  if (!d) abort();
  memcpy(d, path, n);
  d[n] = '\0';
  return d;
}

static srcfile *add(char *path, const char *name, char *text, uint32_t len) {
  if (reg.n == reg.cap) {
    reg.cap = reg.cap ? reg.cap * 2 : 16;
    reg.files = realloc(reg.files, reg.cap * sizeof *reg.files);
    if (!reg.files) abort();
  }
  srcfile *f = calloc(1, sizeof *f);
  if (!f) abort();
  f->id = reg.n;
  f->path = path;
  f->name = dup_str(name);
  f->dir = dir_of(path);
  f->text = text;
  f->len = len;
  reg.files[reg.n++] = f;
  f->lexed_ok = lex_file(f);
  return f;
}

/* Reads the whole file with two NUL bytes after it (flex's buffer
 * convention). */
static char *read_all(const char *path, uint32_t *len) {
  FILE *fp = fopen(path, "rb");
  if (!fp) return NULL;
  size_t cap = 1 << 16, n = 0;
  /* a regular file is read into a buffer of its size at once */
  struct stat st;
  if (fstat(fileno(fp), &st) == 0 && S_ISREG(st.st_mode) &&
      st.st_size < MAX_FILE_BYTES)
    cap = (size_t)st.st_size + 3;
  char *buf = xmalloc(cap);
  for (;;) {
    if (cap - n < 3) {
      cap *= 2;
      buf = xrealloc(buf, cap);
    }
    size_t got = fread(buf + n, 1, cap - n - 2, fp);
    n += got;
    if (got == 0) break;
    if (n > MAX_FILE_BYTES) {
      errno = EFBIG;
      free(buf);
      fclose(fp);
      return NULL;
    }
  }
  bool failed = ferror(fp);
  fclose(fp);
  if (failed) {
    free(buf);
    return NULL;
  }
  buf[n] = buf[n + 1] = '\0';
  *len = (uint32_t)n;
  return buf;
}

srcfile *srcfile_load(const char *path, const char *name) {
  for (uint32_t i = 0; i < reg.n; i++)
    if (strcmp(reg.files[i]->path, path) == 0) return reg.files[i];
  uint32_t len;
  char *text = read_all(path, &len);
  if (!text) return NULL;
  return add(dup_str(path), name, text, len);
}

srcfile *srcfile_from_string(const char *name, const char *text) {
  size_t n = strlen(text);
  char *buf = malloc(n + 2);
  if (!buf) abort();
  memcpy(buf, text, n);
  buf[n] = buf[n + 1] = '\0';
  char path[64];
  snprintf(path, sizeof path, "<string %u>", reg.n);
  return add(dup_str(path), name, buf, (uint32_t)n);
}

srcfile *srcfile_get(uint32_t id) {
  return id < reg.n ? reg.files[id] : NULL;
}

static void index_lines(srcfile *f) {
  uint32_t cap = 64, n = 0;
  uint32_t *ls = malloc(cap * sizeof *ls);
  if (!ls) abort();
  ls[n++] = 0;
  for (uint32_t i = 0; i < f->len; i++) {
    if (f->text[i] != '\n') continue;
    if (n == cap) {
      cap *= 2;
      ls = realloc(ls, cap * sizeof *ls);
      if (!ls) abort();
    }
    ls[n++] = i + 1;
  }
  f->line_start = ls;
  f->n_lines = n;
}

/* Index of the line holding off, by binary search of the line starts. */
static uint32_t line_index(srcfile *f, uint32_t off) {
  if (!f->line_start) index_lines(f);
  uint32_t lo = 0, hi = f->n_lines;
  while (hi - lo > 1) {
    uint32_t mid = lo + (hi - lo) / 2;
    if (f->line_start[mid] <= off)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

void srcfile_linecol(srcfile *f, uint32_t off, uint32_t *line, uint32_t *col) {
  uint32_t i = line_index(f, off);
  *line = i + 1;
  *col = off - f->line_start[i] + 1;
}

const char *srcfile_line(srcfile *f, uint32_t off, size_t *len) {
  if (off > f->len) return NULL;
  uint32_t i = line_index(f, off);
  const char *start = f->text + f->line_start[i];
  const char *end = start;
  while (*end && *end != '\n' && *end != '\r') end++;
  *len = (size_t)(end - start);
  return start;
}

void srcfile_free_all(void) {
  for (uint32_t i = 0; i < reg.n; i++) {
    srcfile *f = reg.files[i];
    free(f->path);
    free(f->name);
    free(f->dir);
    free(f->text);
    free(f->line_start);
    free(f->kind);
    free(f->pos);
    free(f->nums);
    free(f);
  }
  free(reg.files);
  reg.files = NULL;
  reg.n = reg.cap = 0;
}
