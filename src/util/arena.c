#include "util/arena.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

/* Under AddressSanitizer memory given back by arena_release is poisoned,
 * so that a read of it is reported like a use after free (the arena
 * reuses it, which ASan cannot see otherwise). */
#if defined(__SANITIZE_ADDRESS__)
#define ARENA_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ARENA_ASAN 1
#endif
#endif
#ifdef ARENA_ASAN
#include <sanitizer/asan_interface.h>
#define POISON(p, n)   ASAN_POISON_MEMORY_REGION((p), (n))
#define UNPOISON(p, n) ASAN_UNPOISON_MEMORY_REGION((p), (n))
#else
#define POISON(p, n)   ((void)(p), (void)(n))
#define UNPOISON(p, n) ((void)(p), (void)(n))
#endif

/* Blocks are at least this big; larger requests get a block of their
 * own. */
#define ARENA_BLOCK_BYTES (256u * 1024u)
#define ARENA_ALIGN       16u

struct arena_block {
  arena_block *prev;
  size_t size, used;
  size_t mapped; /* bytes mapped for it (block_new), 0 if from malloc */
  /* bytes from the start that may not be zero: past them a mapped block
     is still as the system gave it, all zeros */
  size_t dirty;
  /* a mapped block: bytes from the start given to the prefault thread */
  size_t asked;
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

/* A big block is a mapping of its own (glibc's malloc maps it, with a
 * header of MAP_HEADER bytes before the block and its length rounded to
 * whole pages), and Linux puts a mapping whose length is a multiple of
 * 2 MiB on a 2 MiB boundary.  So a big request is made a little larger,
 * to such a length: then every page of the block can be a huge page, not
 * only those inside its first and last 2 MiB boundaries (a block of 6 MiB
 * otherwise has about 2 MiB in small pages: 500 page faults, each several
 * microseconds on a virtual machine).  Where the allocator does not work
 * that way the block is only larger than asked for. */
#define HUGE_PAGE ((size_t)2 << 20)
#if defined(__linux__) && !defined(MADV_COLLAPSE)
#define MADV_COLLAPSE 25
#endif
#define MAP_HEADER 16u
#define MAP_PAGE   4096u

static size_t huge_request(size_t n) {
  if (n < MEM_HUGE_MIN || n > SIZE_MAX / 2) return n ? n : 1;
  return (n + MAP_PAGE + HUGE_PAGE - 1) / HUGE_PAGE * HUGE_PAGE - MAP_PAGE;
}

/* Advises a block of huge_request(n) bytes at p: the whole mapping when
 * it is what huge_request arranged, else the huge pages inside it. */
static void advise_block(void *p, size_t n) {
  if (n < MEM_HUGE_MIN) return;
#ifdef MADV_HUGEPAGE
  uintptr_t start = (uintptr_t)p - MAP_HEADER;
  if (start % HUGE_PAGE == 0) {
    (void)madvise((void *)start, n + MAP_PAGE, MADV_HUGEPAGE);
    /* malloc wrote its header before the advice, so that the first 2 MiB
       would stay in small pages: made one huge page now (Linux 6.1 on) */
    (void)madvise((void *)start, HUGE_PAGE, MADV_COLLAPSE);
    return;
  }
#endif
  mem_advise_huge(p, n);
}

void mem_setup(void) {
#ifdef M_MMAP_THRESHOLD
  (void)mallopt(M_MMAP_THRESHOLD, MEM_MAP_MIN);
#endif
}

void *xmalloc(size_t n) {
  size_t want = huge_request(n);
  void *p = malloc(want);
  if (!p) out_of_memory(n);
  advise_block(p, want);
  return p;
}

void *xmalloc_lines(size_t n) {
  bool big = n >= MEM_HUGE_MIN && n <= SIZE_MAX / 2;
  size_t align = big ? HUGE_PAGE : 64;
  size_t size = n ? (n + align - 1) / align * align : align;
  void *p = aligned_alloc(align, size);
  if (!p) out_of_memory(n);
  if (big) mem_advise_huge(p, size);
  return p;
}

void *mem_calloc(size_t n, size_t size) {
  if (size && n > SIZE_MAX / size) return NULL;
  size_t want = huge_request(n * size);
  void *p = calloc(want, 1);
  if (p) advise_block(p, want);
  return p;
}

void *xcalloc(size_t n, size_t size) {
  void *p = mem_calloc(n, size);
  if (!p) out_of_memory(n * size);
  return p;
}

void *xrealloc(void *p, size_t n) {
  size_t want = huge_request(n);
  p = realloc(p, want);
  if (!p) out_of_memory(n);
  advise_block(p, want);
  return p;
}

char *xstrdup(const char *s) {
  size_t n = strlen(s) + 1;
  return memcpy(xmalloc(n), s, n);
}

/* Blocks grow with the arena: 256 KB ones until it holds 1 MB, then
 * huge-page-sized ones, a quarter of what it holds (at most
 * ARENA_BLOCK_MAX).  Those are mapped on a huge-page boundary and asked
 * to be backed by huge pages, so that filling an arena of a million
 * objects faults a few dozen times instead of thousands (the faults, not
 * the filling, were most of the time of building a big scene). */
#define ARENA_BLOCK_MAX ((size_t)64 << 20)
#define ARENA_HUGE_FROM ((size_t)1 << 20)

static size_t block_size(const arena *a, size_t size) {
  size_t bs = ARENA_BLOCK_BYTES;
  if (a->total >= ARENA_HUGE_FROM) {
    bs = a->total / 4;
    if (bs > ARENA_BLOCK_MAX) bs = ARENA_BLOCK_MAX;
    bs = (bs + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
  }
  return size > bs ? size : bs;
}

/* ---- Backing pages ahead, on another thread -------------------------- */

/* The first write to memory the system has not given the process yet is
 * slow: the kernel clears the page, and on these virtual machines the
 * host backs it, at 1 GB/s or less when its memory is cold.  An arena
 * filled by a million objects spent a third of the parse there.  So a
 * thread of its own asks the kernel to back the next huge pages of a
 * mapped block being filled (MADV_POPULATE_WRITE: nothing is read or
 * written from user space, the contents stay zero) while the filling
 * goes on; the filling then finds them ready.  Where the kernel does not
 * know the request, nothing changes. */
#define PREFAULT_AHEAD (2 * HUGE_PAGE)
#define PREFAULT_QUEUE 8

typedef struct prefault_job {
  const arena_block *block;
  unsigned char *lo;
  size_t len;
} prefault_job;

static struct {
  pthread_mutex_t mu;
  pthread_cond_t cv;
  pthread_once_t once;
  bool running;
  prefault_job queue[PREFAULT_QUEUE];
  int n;
  const arena_block *busy; /* the block the thread is backing now */
} pf = {PTHREAD_MUTEX_INITIALIZER,
        PTHREAD_COND_INITIALIZER,
        PTHREAD_ONCE_INIT,
        false,
        {{0}},
        0,
        NULL};

static void *prefault_main(void *arg) {
  (void)arg;
  pthread_mutex_lock(&pf.mu);
  for (;;) {
    while (pf.n == 0) pthread_cond_wait(&pf.cv, &pf.mu);
    prefault_job j = pf.queue[0];
    memmove(&pf.queue[0], &pf.queue[1], (size_t)--pf.n * sizeof *pf.queue);
    pf.busy = j.block;
    pthread_mutex_unlock(&pf.mu);
#ifdef MADV_POPULATE_WRITE
    (void)madvise(j.lo, j.len, MADV_POPULATE_WRITE);
#endif
    pthread_mutex_lock(&pf.mu);
    pf.busy = NULL;
    pthread_cond_broadcast(&pf.cv);
  }
  return NULL;
}

static void prefault_start(void) {
  pthread_attr_t at;
  pthread_t t;
  if (pthread_attr_init(&at) != 0) return;
  (void)pthread_attr_setdetachstate(&at, PTHREAD_CREATE_DETACHED);
  (void)pthread_attr_setstacksize(&at, (size_t)64 << 10);
  __atomic_store_n(&pf.running,
                   pthread_create(&t, &at, prefault_main, NULL) == 0,
                   __ATOMIC_RELEASE);
  pthread_attr_destroy(&at);
}

/* Block b is filled up to b->used: the next pages are asked for. */
static void prefault_ahead(arena_block *b) {
#ifdef MADV_POPULATE_WRITE
  size_t end = b->mapped - sizeof *b; /* from data[0] */
  size_t want = b->used + PREFAULT_AHEAD;
  if (want > end) want = end;
  if (b->asked >= want) return;
  /* whole huge pages of the mapping: data[0] is sizeof *b past its start */
  size_t lo = (b->asked + sizeof *b + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
  size_t hi = (want + sizeof *b + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
  if (hi > b->mapped) hi = b->mapped;
  b->asked = want;
  if (hi <= lo) return;
  pthread_once(&pf.once, prefault_start);
  if (!__atomic_load_n(&pf.running, __ATOMIC_ACQUIRE)) return;
  pthread_mutex_lock(&pf.mu);
  if (pf.n < PREFAULT_QUEUE) {
    pf.queue[pf.n++] = (prefault_job){b, (unsigned char *)b + lo, hi - lo};
    pthread_cond_broadcast(&pf.cv);
  }
  pthread_mutex_unlock(&pf.mu);
#else
  (void)b;
#endif
}

/* Before a mapped block is unmapped: nothing of it is asked for. */
static void prefault_forget(const arena_block *b) {
  if (!__atomic_load_n(&pf.running, __ATOMIC_ACQUIRE)) return;
  pthread_mutex_lock(&pf.mu);
  for (int i = 0; i < pf.n;)
    if (pf.queue[i].block == b)
      memmove(&pf.queue[i], &pf.queue[i + 1],
              (size_t)(--pf.n - i) * sizeof *pf.queue);
    else
      i++;
  while (pf.busy == b) pthread_cond_wait(&pf.cv, &pf.mu);
  pthread_mutex_unlock(&pf.mu);
}

/* A block for bs bytes: from malloc when small, else mapped on a huge
 * page boundary (its header included in the first page). */
static arena_block *block_new(size_t bs) {
  size_t want = sizeof(arena_block) + bs;
  arena_block *b = NULL;
#if defined(MADV_HUGEPAGE) && defined(MAP_ANONYMOUS)
  if (bs >= HUGE_PAGE) {
    size_t len = (want + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
    unsigned char *p = mmap(NULL, len + HUGE_PAGE, PROT_READ | PROT_WRITE,
                            MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) out_of_memory(bs);
    /* keep the aligned len bytes, give back the rest */
    size_t lead = (size_t)(-(uintptr_t)p & (HUGE_PAGE - 1));
    if (lead) munmap(p, lead);
    if (HUGE_PAGE - lead) munmap(p + lead + len, HUGE_PAGE - lead);
    (void)madvise(p + lead, len, MADV_HUGEPAGE);
    b = (arena_block *)(void *)(p + lead);
    b->mapped = len;
    b->size = len - sizeof *b;
    b->dirty = 0;
    /* its first huge page is written at once, by the caller */
    b->asked = HUGE_PAGE - sizeof *b;
    return b;
  }
#endif
  b = malloc(want);
  if (!b) out_of_memory(bs);
  b->mapped = 0;
  b->size = bs;
  b->dirty = bs;
  b->asked = 0;
  return b;
}

static void block_free(arena_block *b) {
  if (!b) return;
  /* the memory may come back from the system for anything else */
  UNPOISON(b->data, b->size);
#ifdef MAP_ANONYMOUS
  if (b->mapped) {
    prefault_forget(b);
    munmap(b, b->mapped);
    return;
  }
#endif
  free(b);
}

/* size bytes; *fresh (if asked) tells whether they are still zero as the
 * system gave them. */
static void *alloc_in(arena *a, size_t size, bool *fresh) {
  size = (size + ARENA_ALIGN - 1) & ~(size_t)(ARENA_ALIGN - 1);
  arena_block *b = a->head;
  if (!b || b->size - b->used < size) {
    size_t bs = block_size(a, size);
    if (a->spare && a->spare->size >= bs) {
      b = a->spare;
      a->spare = NULL;
    } else {
      b = block_new(bs);
    }
    b->prev = a->head;
    b->used = 0;
    a->head = b;
  }
  void *p = b->data + b->used;
  UNPOISON(p, size);
  if (fresh) *fresh = b->used >= b->dirty;
  b->used += size;
  if (b->used > b->dirty) b->dirty = b->used;
  if (b->mapped && b->used + PREFAULT_AHEAD > b->asked) prefault_ahead(b);
  a->total += size;
  return p;
}

void *arena_alloc(arena *a, size_t size) {
  return alloc_in(a, size, NULL);
}

void *arena_zalloc(arena *a, size_t size) {
  /* fresh memory of a mapped block is zero already: clearing it would
     write every page of a big scene twice */
  bool fresh;
  void *p = alloc_in(a, size, &fresh);
  return fresh ? p : memset(p, 0, size);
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
    /* the last block given back is kept for the next one needed, so that
       a mark released and filled again over a block's end (a statement,
       a mesh's triangle) does not ask the system each time */
    block_free(a->spare);
    a->spare = a->head;
    POISON(a->spare->data, a->spare->used);
    a->head = prev;
  }
  if (a->head) {
    a->total -= a->head->used - m.used;
    POISON(a->head->data + m.used, a->head->used - m.used);
    a->head->used = m.used;
  }
}

void arena_free(arena *a) {
  arena_mark none = {NULL, 0, NULL};
  arena_release(a, none);
  block_free(a->spare);
  a->spare = NULL;
  a->total = 0;
}
