#include "util/arena.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

/* Blocks are at least this big; larger requests get a block of their
 * own. */
#define ARENA_BLOCK_BYTES (256u * 1024u)
#define ARENA_ALIGN       16u

struct arena_block {
  arena_block *prev;
  size_t size, used;
  _Alignas(16) unsigned char data[];
};

static void out_of_memory(size_t n) {
  fprintf(stderr, "scry: error: out of memory (asked for %zu bytes)\n", n);
  exit(1);
}

void mem_advise_huge(void *p, size_t n) {
#ifdef MADV_HUGEPAGE
  const uintptr_t huge = (uintptr_t)2 << 20;
  uintptr_t lo = ((uintptr_t)p + huge - 1) & ~(huge - 1);
  uintptr_t hi = ((uintptr_t)p + n) & ~(huge - 1);
  if (hi > lo) (void)madvise((void *)lo, hi - lo, MADV_HUGEPAGE);
#else
  (void)p, (void)n;
#endif
}

void *xmalloc(size_t n) {
  void *p = malloc(n ? n : 1);
  if (!p) out_of_memory(n);
  if (n >= MEM_HUGE_MIN) mem_advise_huge(p, n);
  return p;
}

void *xcalloc(size_t n, size_t size) {
  void *p = calloc(n ? n : 1, size ? size : 1);
  if (!p) out_of_memory(n * size);
  return p;
}

void *xrealloc(void *p, size_t n) {
  p = realloc(p, n ? n : 1);
  if (!p) out_of_memory(n);
  if (n >= MEM_HUGE_MIN) mem_advise_huge(p, n);
  return p;
}

char *xstrdup(const char *s) {
  size_t n = strlen(s) + 1;
  return memcpy(xmalloc(n), s, n);
}

/* Blocks grow with the arena, to a quarter of what it holds (at most
 * ARENA_BLOCK_MAX): a scene arena of a million objects then takes a few
 * dozen blocks, and those of MEM_HUGE_MIN bytes or more are backed by
 * huge pages, which saves most of the page faults of filling it. */
#define ARENA_BLOCK_MAX ((size_t)64 << 20)

static size_t block_size(const arena *a, size_t size) {
  size_t bs = a->total / 4;
  if (bs > ARENA_BLOCK_MAX) bs = ARENA_BLOCK_MAX;
  if (bs < ARENA_BLOCK_BYTES) bs = ARENA_BLOCK_BYTES;
  if (bs >= MEM_HUGE_MIN)
    bs = (bs + MEM_HUGE_MIN - 1) & ~(size_t)(MEM_HUGE_MIN - 1);
  return size > bs ? size : bs;
}

void *arena_alloc(arena *a, size_t size) {
  size = (size + ARENA_ALIGN - 1) & ~(size_t)(ARENA_ALIGN - 1);
  arena_block *b = a->head;
  if (!b || b->size - b->used < size) {
    size_t bs = block_size(a, size);
    if (a->spare && bs == ARENA_BLOCK_BYTES) {
      b = a->spare;
      a->spare = NULL;
    } else {
      b = malloc(sizeof *b + bs);
      if (!b) out_of_memory(bs);
      if (bs >= MEM_HUGE_MIN) mem_advise_huge(b, sizeof *b + bs);
    }
    b->prev = a->head;
    b->size = bs;
    b->used = 0;
    a->head = b;
  }
  void *p = b->data + b->used;
  b->used += size;
  a->total += size;
  return p;
}

void *arena_zalloc(arena *a, size_t size) {
  return memset(arena_alloc(a, size), 0, size);
}

void *arena_dup(arena *a, const void *p, size_t size) {
  return memcpy(arena_alloc(a, size), p, size);
}

char *arena_strndup(arena *a, const char *s, size_t n) {
  char *d = arena_alloc(a, n + 1);
  memcpy(d, s, n);
  d[n] = '\0';
  return d;
}

struct arena_owned {
  arena_owned *next;
  void *p;
};

void *arena_own(arena *a, void *p) {
  arena_owned *o = arena_alloc(a, sizeof *o);
  o->p = p;
  o->next = a->owned;
  a->owned = o;
  return p;
}

arena_mark arena_save(const arena *a) {
  arena_mark m = {a->head, a->head ? a->head->used : 0, a->owned};
  return m;
}

void arena_release(arena *a, arena_mark m) {
  /* the list's nodes live in the blocks freed below: walk it first */
  while (a->owned != m.owned) {
    free(a->owned->p);
    a->owned = a->owned->next;
  }
  while (a->head && a->head != m.block) {
    arena_block *prev = a->head->prev;
    a->total -= a->head->used;
    if (!a->spare && a->head->size == ARENA_BLOCK_BYTES)
      a->spare = a->head;
    else
      free(a->head);
    a->head = prev;
  }
  if (a->head) {
    a->total -= a->head->used - m.used;
    a->head->used = m.used;
  }
}

void arena_free(arena *a) {
  arena_mark none = {NULL, 0, NULL};
  arena_release(a, none);
  free(a->spare);
  a->spare = NULL;
  a->total = 0;
}
