#include "lang/symtab.h"

#include <stdlib.h>
#include <string.h>

#include "util/arena.h"

/* Open-addressing hash table from names to symbols; the table is kept at
 * most half full. */
static struct {
  char **names;
  uint32_t *lens;
  binding **top;
  size_t n, cap;
  uint32_t *slots; /* symbol + 1, 0 for empty */
  size_t n_slots;
  /* one list of bindings per level; level 0 is the main file */
  binding **levels;
  uint32_t n_levels, cap_levels;
  binding *free_list;
  arena names_mem;
} st;

static uint64_t hash(const char *s, size_t n) {
  uint64_t h = 1469598103934665603ULL; /* FNV-1a */
  for (size_t i = 0; i < n; i++)
    h = (h ^ (unsigned char)s[i]) * 1099511628211ULL;
  return h;
}

static void grow_slots(void) {
  size_t n_slots = st.n_slots ? st.n_slots * 2 : 1024;
  uint32_t *slots = xcalloc(n_slots, sizeof *slots);
  for (size_t i = 0; i < st.n; i++) {
    size_t j = hash(st.names[i], st.lens[i]) & (n_slots - 1);
    while (slots[j]) j = (j + 1) & (n_slots - 1);
    slots[j] = (uint32_t)i + 1;
  }
  free(st.slots);
  st.slots = slots;
  st.n_slots = n_slots;
}

sym_id sym_intern(const char *s, size_t n) {
  if (2 * (st.n + 1) > st.n_slots) grow_slots();
  size_t j = hash(s, n) & (st.n_slots - 1);
  for (; st.slots[j]; j = (j + 1) & (st.n_slots - 1)) {
    uint32_t id = st.slots[j] - 1;
    if (st.lens[id] == n && memcmp(st.names[id], s, n) == 0) return id;
  }
  if (st.n == st.cap) {
    st.cap = st.cap ? st.cap * 2 : 256;
    st.names = xrealloc(st.names, st.cap * sizeof *st.names);
    st.lens = xrealloc(st.lens, st.cap * sizeof *st.lens);
    st.top = xrealloc(st.top, st.cap * sizeof *st.top);
  }
  sym_id id = (sym_id)st.n++;
  st.names[id] = arena_strndup(&st.names_mem, s, n);
  st.lens[id] = (uint32_t)n;
  st.top[id] = NULL;
  st.slots[j] = id + 1;
  return id;
}

const char *sym_name(sym_id s) {
  return s < st.n ? st.names[s] : "?";
}

size_t sym_count(void) {
  return st.n;
}

static void ensure_level0(void) {
  if (st.n_levels == 0) {
    st.cap_levels = 16;
    st.levels = xcalloc(st.cap_levels, sizeof *st.levels);
    st.n_levels = 1;
  }
}

void scope_push(void) {
  ensure_level0();
  if (st.n_levels == st.cap_levels) {
    st.cap_levels *= 2;
    st.levels = xrealloc(st.levels, st.cap_levels * sizeof *st.levels);
  }
  st.levels[st.n_levels++] = NULL;
}

static void release(binding *b) {
  b->below = st.free_list;
  st.free_list = b;
}

void scope_pop(void) {
  if (st.n_levels <= 1) return;
  binding *b = st.levels[--st.n_levels];
  while (b) {
    binding *next = b->scope_next;
    if (!b->dead) st.top[b->sym] = b->below;
    release(b);
    b = next;
  }
}

uint32_t scope_level(void) {
  return st.n_levels ? st.n_levels - 1 : 0;
}

static binding *new_binding(sym_id s, value v, srcloc at, uint32_t level) {
  binding *b = st.free_list;
  if (b)
    st.free_list = b->below;
  else
    b = xmalloc(sizeof *b);
  b->val = v;
  b->deprecated = NULL;
  b->sym = s;
  b->level = level;
  b->ref = NULL;
  b->dead = false;
  b->loc = at;
  b->scope_next = st.levels[level];
  st.levels[level] = b;
  return b;
}

/* Pushes a binding made at the current level on top of s. */
static void push_top(binding *b) {
  b->below = st.top[b->sym];
  st.top[b->sym] = b;
}

binding *sym_lookup(sym_id s) {
  if (s >= st.n) return NULL;
  binding *b = st.top[s];
  while (b && b->ref) b = b->ref;
  return b;
}

void sym_declare(sym_id s, value v, srcloc at) {
  v = value_plain(v);
  ensure_level0();
  binding *b = sym_lookup(s);
  if (b) {
    b->val = v;
    return;
  }
  /* A new global: it goes beneath every local of the same name (there
   * are none, or the lookup above would have found one). */
  b = new_binding(s, v, at, 0);
  push_top(b);
}

void sym_local(sym_id s, value v, srcloc at) {
  v = value_plain(v);
  ensure_level0();
  uint32_t level = scope_level();
  binding *b = st.top[s];
  if (b && b->level == level) {
    while (b->ref) b = b->ref;
    b->val = v;
    return;
  }
  b = new_binding(s, v, at, level);
  push_top(b);
}

void sym_local_at(sym_id s, value v, srcloc at, uint32_t level) {
  v = value_plain(v);
  ensure_level0();
  if (level >= scope_level()) {
    sym_local(s, v, at);
    return;
  }
  if (s >= st.n) { /* not interned, cannot happen for a parsed name */
    sym_local(s, v, at);
    return;
  }
  /* beneath the bindings of deeper scopes, which go first */
  binding **pp = &st.top[s];
  while (*pp && (*pp)->level > level) pp = &(*pp)->below;
  if (*pp && (*pp)->level == level) {
    binding *b = *pp;
    while (b->ref) b = b->ref;
    b->val = v;
    return;
  }
  binding *b = new_binding(s, v, at, level);
  b->below = *pp;
  *pp = b;
}

void sym_bind_ref(sym_id s, binding *target, srcloc at) {
  ensure_level0();
  binding *b = new_binding(s, target->val, at, scope_level());
  b->ref = target;
  push_top(b);
}

bool sym_undef(sym_id s) {
  if (s >= st.n || !st.top[s]) return false;
  binding *b = st.top[s];
  st.top[s] = b->below;
  b->dead = true;
  return true;
}

void sym_each_bound(void (*fn)(void *ud, sym_id s), void *ud) {
  for (size_t i = 0; i < st.n; i++)
    if (st.top[i]) fn(ud, (sym_id)i);
}

void symtab_reset(void) {
  while (st.n_levels > 1) scope_pop();
  if (st.n_levels) {
    binding *b = st.levels[0];
    while (b) {
      binding *next = b->scope_next;
      free(b);
      b = next;
    }
  }
  while (st.free_list) {
    binding *next = st.free_list->below;
    free(st.free_list);
    st.free_list = next;
  }
  free(st.names);
  free(st.lens);
  free(st.top);
  free(st.slots);
  free(st.levels);
  arena_free(&st.names_mem);
  memset(&st, 0, sizeof st);
}
