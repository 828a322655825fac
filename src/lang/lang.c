/* One parse: sets up the token source on the main file, runs the parser
 * on its scene entry point, and finishes the scene. */
#include "lang/lang.h"

#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "lang/eval.h"
#include "lang/eval_mesh.h"
#include "lang/expr.h"
#include "lang/fileio.h"
#include "lang/srcfile.h"
#include "lang/stcache.h"
#include "lang/symtab.h"
#include "lang/xcache.h"
#include "parser.h"

/* The parse runs on a thread of its own with a large stack: nested
 * parses and the evaluation of deeply nested objects recurse, and the
 * limits in lang.h are set so that they end with an error well inside
 * this. */
#define PARSE_STACK_BYTES ((size_t)512 << 20)

bool lang_parse_nested(lang *L, int start, value *result, int *term) {
  if (L->nesting >= LANG_MAX_NESTED_PARSES) {
    diag_error(source_here(L),
               "directives and macro calls nested more than "
               "%d deep",
               LANG_MAX_NESTED_PARSES);
    L->aborted = true;
    return false;
  }
  L->nesting++;
  nested_parse *np = &L->parses[L->nesting];
  np->start = start;
  np->frame = L->src.n_frames - 1;
  np->suspect = false;
  np->array_state = 0;
  np->brace_base = L->n_open_braces;
  arena_mark mark = arena_save(&L->ast_mem);
  L->start_token = start;
  L->result.kind = VAL_NONE;
  int rc = parser_run(L);
  source_settle(L);
  value r = L->result;
  int t = L->result_term;
  arena_release(&L->ast_mem, mark);
  L->nesting--;
  if (rc != 0 || L->aborted) return false;
  *result = r;
  if (term) *term = t;
  return true;
}

static void declare_options(lang *L) {
  const lang_options *o = L->opt;
  for (int i = 0; i < o->n_declares; i++) {
    const char *name = o->declare_names[i];
    sym_declare(sym_intern(name, strlen(name)),
                value_float(o->declare_values[i]), SRCLOC_NONE);
  }
}

static char *dir_of(const char *path) {
  const char *slash = strrchr(path, '/');
  if (!slash) return xstrdup(".");
  size_t n = slash == path ? 1 : (size_t)(slash - path);
  char *d = xmalloc(n + 1);
  memcpy(d, path, n);
  d[n] = '\0';
  return d;
}

typedef struct parse_job {
  scene *s;
  srcfile *f;
  const lang_options *opt;
  bool ok;
} parse_job;

static void run(parse_job *job) {
  lang L;
  memset(&L, 0, sizeof L);
  L.scene = job->s;
  L.mem = &job->s->mem;
  L.opt = job->opt;
  L.default_finish = arena_dup(L.mem, &finish_default, sizeof finish_default);
  L.default_pigment = &pigment_default;
  /* what `version` reads before any #version: POV-Ray 3.7's own */
  L.version = 3.7;
  L.declaring = SYM_NONE;
  parser_init();
  source_init(&L);
  char *dir = dir_of(job->f->path);
  L.src.scene_dir = dir;
  declare_options(&L);
  source_push_file(&L, job->f, SRCLOC_NONE, false);
  L.ast_base = arena_save(&L.ast_mem);
  L.start_token = START_SCENE;
  L.parses[0].start = START_SCENE;
  parser_run(&L);
  eval_finish_scene(&L);
  eval_mesh_abandon(&L);
  eval_intern_free(&L);
  for (int i = 0; i < L.n_files; i++)
    if (L.files[i]->fp) fclose(L.files[i]->fp);
  free(L.files);
  source_free(&L);
  stc_reset(&L);
  xc_reset(&L);
  symtab_reset();
  expr_random_reset();
  arena_free(&L.ast_mem);
  free(L.open_braces);
  free(L.open_brace_kw);
  free(dir);
  job->ok = diag_error_count() == 0;
}

static void *run_thread(void *arg) {
  run(arg);
  return NULL;
}

static bool parse(scene *s, srcfile *f, const lang_options *opt) {
  if (!f->lexed_ok) return false;
  parse_job job = {s, f, opt, false};
  pthread_attr_t attr;
  pthread_t th;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, PARSE_STACK_BYTES);
  if (pthread_create(&th, &attr, run_thread, &job) != 0) {
    run(&job); /* no thread: parse on this stack, with the same limits */
  } else {
    pthread_join(th, NULL);
  }
  pthread_attr_destroy(&attr);
  return job.ok;
}

bool lang_parse_file(scene *s, const char *path, const lang_options *opt) {
  srcfile *f = srcfile_load(path, path);
  if (!f) {
    diag_plain(DIAG_ERROR, "cannot read scene file '%s': %s", path,
               strerror(errno));
    return false;
  }
  return parse(s, f, opt);
}

bool lang_parse_string(scene *s, const char *name, const char *text,
                       const lang_options *opt) {
  return parse(s, srcfile_from_string(name, text), opt);
}
