/* Bump allocation in large blocks.  Everything a parse creates lives in
 * one of two arenas: the scene arena (values, scene entities; freed when
 * the program ends) and the statement arena (AST nodes; released back to
 * a mark after each statement is evaluated). */
#ifndef SCRY_UTIL_ARENA_H
#define SCRY_UTIL_ARENA_H

#include <stddef.h>

typedef struct arena_block arena_block;

typedef struct arena_owned arena_owned;

typedef struct arena {
  arena_block *head;
  size_t total;       /* bytes handed out, for statistics */
  arena_owned *owned; /* malloc'd blocks freed with the arena */
  /* the last block given back by arena_release, kept for the next one
     needed if it is big enough: a statement arena released after every
     statement would otherwise ask the system for a block and give it
     back each time */
  arena_block *spare;
} arena;

typedef struct arena_mark {
  arena_block *block;
  size_t used;
  arena_owned *owned;
} arena_mark;

void *arena_alloc(arena *a, size_t size);
void *arena_zalloc(arena *a, size_t size);
void *arena_dup(arena *a, const void *p, size_t size);
char *arena_strndup(arena *a, const char *s, size_t n);
arena_mark arena_save(const arena *a);
/* Hands a malloc'd block p to the arena, which frees it when it is
 * released past this point (or freed): for large arrays built by realloc,
 * which would cost a copy to move into the arena.  Returns p. */
void *arena_own(arena *a, void *p);
/* Frees everything allocated since m. */
void arena_release(arena *a, arena_mark m);
void arena_free(arena *a);

#define ARENA_NEW(a, type)      ((type *)arena_zalloc((a), sizeof(type)))
#define ARENA_ARRAY(a, type, n) ((type *)arena_zalloc((a), sizeof(type) * (n)))

/* malloc and friends that end the program with a message when memory
 * runs out: there is no useful recovery from that in a renderer. */
void *xmalloc(size_t n);
/* Memory on a 64-byte boundary (a cache line), freed with free(); a big
 * block (MEM_HUGE_MIN bytes or more) on a 2 MiB boundary, in huge pages. */
void *xmalloc_lines(size_t n);
void *xcalloc(size_t n, size_t size);
/* calloc, in huge pages when big as xmalloc; NULL when out of memory. */
void *mem_calloc(size_t n, size_t size);
void *xrealloc(void *p, size_t n);
char *xstrdup(const char *s);
/* Asks the system to back the whole 2 MiB pages inside [p, p + n) with
 * huge pages (Linux's transparent huge pages, where enabled): a big array
 * filled once (a scene file's text, its tokens, a mesh) then takes one
 * page fault per 2 MiB instead of one per 4 KiB, which on a virtual
 * machine is a large part of reading a big mesh.  xmalloc and xrealloc do
 * it for blocks of MEM_HUGE_MIN bytes or more, which they also make a
 * little larger so that all of such a block can be in huge pages. */
#define MEM_HUGE_MIN (4u << 20)
void mem_advise_huge(void *p, size_t n);
/* Called once at the start of a program: blocks of MEM_MAP_MIN bytes or
 * more are mappings of their own, always.  (glibc's malloc otherwise
 * raises that size to the size of each such block freed, up to 32 MiB,
 * and the big arrays made after that come from its heap, in small
 * pages.) */
#define MEM_MAP_MIN (1u << 20)
void mem_setup(void);

#endif
