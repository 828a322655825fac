#include "lang/ast.h"

#include <string.h>

#include "lang/lang.h"
#include "lang/lex.h"
#include "lang/srcfile.h"

ast *ast_new(lang *L, int kind, srcloc loc, int n, const value *v,
             const srcloc *vloc) {
  return ast_block(L, kind, loc, n, v, vloc, ast_list_empty());
}

/* A node with its values and their places in one allocation (values
 * keep their 16-byte alignment: the node is 48 bytes, a value 48). */
static ast *node_in(arena *mem, int kind, srcloc loc, int n, const value *v,
                    const srcloc *vloc) {
  _Static_assert(sizeof(ast) % 16 == 0 && sizeof(value) % 16 == 0,
                 "values after the node stay aligned");
  size_t nv = sizeof *v * (size_t)n, nl = sizeof *vloc * (size_t)n;
  ast *a = arena_alloc(mem, sizeof *a + nv + nl);
  a->kind = (uint16_t)kind;
  a->n = (uint16_t)n;
  a->flags = 0;
  a->loc = loc;
  a->v = NULL;
  a->vloc = NULL;
  if (n) {
    a->v = memcpy(a + 1, v, nv);
    a->vloc = memcpy((char *)(a + 1) + nv, vloc, nl);
  }
  a->kids = NULL;
  a->next = NULL;
  return a;
}

ast *ast_block(lang *L, int kind, srcloc loc, int n, const value *v,
               const srcloc *vloc, ast_list kids) {
  ast *a = node_in(&L->ast_mem, kind, loc, n, v, vloc);
  a->kids = kids.head;
  return a;
}

ast *ast_clone_node(arena *mem, const ast *node) {
  ast *a = node_in(mem, node->kind, node->loc, node->n, node->v, node->vloc);
  a->flags = node->flags;
  return a;
}

ast_list ast_list_add(ast_list l, ast *node) {
  if (!node) return l;
  node->next = NULL;
  if (l.tail)
    l.tail->next = node;
  else
    l.head = node;
  l.tail = node;
  return l;
}

ast_list ast_list_join(ast_list a, ast_list b) {
  if (!a.head) return b;
  if (!b.head) return a;
  a.tail->next = b.head;
  a.tail = b.tail;
  return a;
}

void value_dump(FILE *out, const value *v) {
  switch ((value_kind)v->kind) {
  case VAL_FLOAT: fprintf(out, "%.10g", v->u.v[0]); return;
  case VAL_VECTOR:
  case VAL_COLOUR:
    fputs(v->kind == VAL_COLOUR ? "rgbft <" : "<", out);
    for (int i = 0; i < v->dim; i++)
      fprintf(out, "%s%.10g", i ? ", " : "", v->u.v[i]);
    fputc('>', out);
    return;
  case VAL_STRING: fprintf(out, "\"%s\"", v->u.str->s); return;
  default: fprintf(out, "(%s)", value_kind_name((value_kind)v->kind)); return;
  }
}

static const char *node_name(int kind) {
  switch (kind) {
  case AST_IDENT: return "identifier";
  case AST_COLOUR: return "color";
  case AST_VALUE: return "value";
  case AST_LIST: return "list";
  case AST_EVALUATED: return "evaluated object";
  }
  return lex_keyword_name(kind);
}

void ast_dump(FILE *out, const ast *node, int depth) {
  char where[256];
  diag_format_loc(node->loc, where, sizeof where);
  fprintf(out, "%*s%s", depth * 2, "", node_name(node->kind));
  for (int i = 0; i < node->n; i++) {
    fputc(' ', out);
    value_dump(out, &node->v[i]);
  }
  fprintf(out, "  @ %s\n", where);
  for (const ast *k = node->kids; k; k = k->next) ast_dump(out, k, depth + 1);
}
