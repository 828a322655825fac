#include "lang/srcfile.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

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

static srcfile *add(char *path, const char *name, const char *text,
                    uint32_t len, size_t mapped) {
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
  f->mapped = mapped;
  reg.files[reg.n++] = f;
  f->lexed_ok = lex_file(f);
  return f;
}

/* ---- Mapped files ------------------------------------------------------

   A read of a mapped file past its end (the file was cut short after it
   was mapped) raises SIGBUS.  The handler says which file, if the address
   is in one, and ends the run; any other SIGBUS is the system's.  At most
   MAX_MAPS files are mapped at once (the others are read). */
#define MAX_MAPS 64

static struct {
  const char *lo, *hi;
  const char *name;
} maps[MAX_MAPS];
static volatile sig_atomic_t n_maps;

static void put(const char *s) {
  ssize_t r = write(STDERR_FILENO, s, strlen(s));
  (void)r;
}

static void on_sigbus(int sig, siginfo_t *info, void *ctx) {
  (void)ctx;
  const char *a = info->si_addr;
  for (sig_atomic_t i = 0; i < n_maps; i++)
    if (a >= maps[i].lo && a < maps[i].hi) {
      put("scry: error: ");
      put(maps[i].name);
      put(" was changed (cut short) while it was being read\n");
      _exit(1);
    }
  signal(sig, SIG_DFL);
  raise(sig);
}

static bool map_slot_free(void) {
  for (sig_atomic_t i = 0; i < n_maps; i++)
    if (!maps[i].lo) return true;
  return n_maps < MAX_MAPS;
}

/* Watches [p, p + n), in a slot map_slot_free found. */
static void watch_map(const char *p, size_t n, const char *name) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_sigaction = on_sigbus;
  sa.sa_flags = SA_SIGINFO;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGBUS, &sa, NULL);
  for (sig_atomic_t i = 0; i < n_maps; i++)
    if (!maps[i].lo) {
      maps[i].lo = p, maps[i].hi = p + n, maps[i].name = name;
      return;
    }
  maps[n_maps].lo = p, maps[n_maps].hi = p + n, maps[n_maps].name = name;
  n_maps++;
}

static void unwatch_map(const char *p) {
  for (sig_atomic_t i = 0; i < n_maps; i++)
    if (maps[i].lo == p) maps[i].lo = maps[i].hi = NULL;
}

/* The pages mapped at once (Linux), not at their first reads. */
#ifdef MAP_POPULATE
#define MAP_POPULATE_IF_ANY MAP_POPULATE
#else
#define MAP_POPULATE_IF_ANY 0
#endif

/* Maps len bytes of fd read-only with whole zero pages after them, so
 * that at least SRCFILE_PAD NULs follow the text; NULL if the system will
 * not. */
static char *map_file(int fd, size_t len, size_t *mapped) {
  size_t page = (size_t)sysconf(_SC_PAGESIZE);
  size_t span = (len + SRCFILE_PAD + page - 1) / page * page;
  char *p = mmap(NULL, span, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) return NULL;
  /* the file's pages over the zeros; past len its last page reads 0 */
  if (mmap(p, len, PROT_READ, MAP_PRIVATE | MAP_FIXED | MAP_POPULATE_IF_ANY, fd,
           0) == MAP_FAILED) {
    munmap(p, span);
    return NULL;
  }
  *mapped = span;
  return p;
}

/* Reads the whole file with SRCFILE_PAD NUL bytes after it; a big regular
 * file is mapped (*mapped its mapping's length, else 0). */
static char *read_all(const char *path, uint32_t *len, size_t *mapped) {
  *mapped = 0;
  FILE *fp = fopen(path, "rb");
  if (!fp) return NULL;
  size_t cap = 1 << 16, n = 0;
  /* a regular file is read into a buffer of its size at once */
  struct stat st;
  if (fstat(fileno(fp), &st) == 0 && S_ISREG(st.st_mode) &&
      st.st_size < MAX_FILE_BYTES) {
    if (st.st_size >= SRCFILE_MAP_MIN && map_slot_free()) {
      char *p = map_file(fileno(fp), (size_t)st.st_size, mapped);
      if (p) {
        fclose(fp);
        *len = (uint32_t)st.st_size;
        return p;
      }
    }
    cap = (size_t)st.st_size + SRCFILE_PAD + 1;
  }
  char *buf = xmalloc(cap);
  for (;;) {
    if (cap - n < SRCFILE_PAD + 1) {
      cap *= 2;
      buf = xrealloc(buf, cap);
    }
    size_t got = fread(buf + n, 1, cap - n - SRCFILE_PAD, fp);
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
  memset(buf + n, 0, SRCFILE_PAD);
  *len = (uint32_t)n;
  return buf;
}

srcfile *srcfile_load(const char *path, const char *name) {
  for (uint32_t i = 0; i < reg.n; i++)
    if (strcmp(reg.files[i]->path, path) == 0) return reg.files[i];
  uint32_t len;
  size_t mapped;
  char *text = read_all(path, &len, &mapped);
  if (!text) return NULL;
  char *p = dup_str(path);
  if (mapped) watch_map(text, mapped, p);
  return add(p, name, text, len, mapped);
}

srcfile *srcfile_from_string(const char *name, const char *text) {
  size_t n = strlen(text);
  char *buf = xmalloc(n + SRCFILE_PAD);
  memcpy(buf, text, n);
  memset(buf + n, 0, SRCFILE_PAD);
  char path[64];
  snprintf(path, sizeof path, "<string %u>", reg.n);
  return add(dup_str(path), name, buf, (uint32_t)n, 0);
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
    if (f->mapped) {
      unwatch_map(f->text);
      munmap((void *)f->text, f->mapped);
    } else {
      free((void *)f->text);
    }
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
