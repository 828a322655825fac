/* The abstract syntax tree of one statement.  Every block of the scene
 * language (an object, a texture, a camera, a transform...) is a node
 * whose kind is the keyword token that opened it; its items are child
 * nodes in source order, each an item keyword with its arguments.
 * Arguments are values: expressions are evaluated as they are parsed
 * (POV-Ray evaluates them at the same moment, which fixes the order of
 * rand() calls and of side effects), so the tree holds their results.
 *
 * Nodes live in the statement arena and die when the statement has been
 * evaluated; anything that must outlive it is copied into the scene. */
#ifndef SCRY_LANG_AST_H
#define SCRY_LANG_AST_H

#include <stdint.h>
#include <stdio.h>

#include "lang/diag.h"
#include "lang/value.h"

typedef struct ast ast;
struct ast {
  uint16_t kind;  /* keyword token, or one of the AST_ kinds below */
  uint16_t n;     /* number of arguments */
  uint16_t flags; /* AST_NO_COMMA */
  srcloc loc;
  value *v;
  srcloc *vloc; /* where each argument starts */
  ast *kids;    /* items in source order */
  ast *next;
};

/* Node kinds that have no keyword of their own. */
enum {
  AST_IDENT = 1,  /* an identifier used as a block's base (v[0]) */
  AST_COLOUR = 2, /* a colour given as a block's first item (v[0]) */
  AST_VALUE = 3,  /* a bare value item (v[0]) */
  AST_LIST = 4,   /* a { } list of items (array initializers) */
  /* an object already evaluated (v[0], VAL_OBJECT): a CSG child, see
     eval_kid */
  AST_EVALUATED = 5,
};

/* An argument of a function call given with no ',' before it. */
#define AST_NO_COMMA 1u

typedef struct ast_list {
  ast *head, *tail;
} ast_list;

struct lang;

ast *ast_new(struct lang *L, int kind, srcloc loc, int n, const value *v,
             const srcloc *vloc);
ast *ast_block(struct lang *L, int kind, srcloc loc, int n, const value *v,
               const srcloc *vloc, ast_list kids);
/* A copy of node, its values and their places, without kids or next, in
 * mem. */
struct arena;
ast *ast_clone_node(struct arena *mem, const ast *node);
ast_list ast_list_add(ast_list l, ast *node);
ast_list ast_list_join(ast_list a, ast_list b);
static inline ast_list ast_list_empty(void) {
  ast_list l = {NULL, NULL};
  return l;
}
static inline ast_list ast_list_one(ast *node) {
  ast_list l = {node, node};
  return l;
}

/* --dump-ast: one node per line with its location and arguments. */
void ast_dump(FILE *out, const ast *node, int depth);
void value_dump(FILE *out, const value *v);

#endif
