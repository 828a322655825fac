/* The evaluator: turns the AST of a completed statement into scene
 * entities.  The parser calls it for each top-level statement (which goes
 * into the scene) and for each block used as a value (#declare, macro
 * arguments).  It never sees tokens. */
#ifndef SCRY_LANG_EVAL_H
#define SCRY_LANG_EVAL_H

#include "lang/ast.h"
#include "lang/value.h"

struct lang;

/* A top-level statement: an object, the camera, global settings, the
 * background.  Releases the statement's AST afterwards. */
void eval_statement(struct lang *L, ast *node);

value eval_object_value(struct lang *L, ast *node);

/* A CSG child, just read: evaluated now and its AST (everything in the
 * AST arena after `mark`) given back; returns the AST_EVALUATED node that
 * stands for it, or NULL when it evaluated to nothing.  With --dump-ast
 * the child stays as it is, to be printed with its statement. */
ast *eval_kid(struct lang *L, arena_mark mark, ast *node);
value eval_texture_value(struct lang *L, ast *node);
value eval_pigment_value(struct lang *L, ast *node);
value eval_finish_value(struct lang *L, ast *node);
value eval_interior_value(struct lang *L, ast *node);
value eval_camera_value(struct lang *L, ast *node);
value eval_sky_sphere_value(struct lang *L, ast *node);
value eval_fog_value(struct lang *L, ast *node);
value eval_transform_value(struct lang *L, ast *node);

/* array[N]...: a new array, filled from the initializer list if any. */
value eval_array(struct lang *L, srcloc at, ast_list dims, ast *init);
/* A copy of an array value (arrays inside it too), for #declare B = A:
 * POV-Ray copies, so changing B later leaves A alone. */
value eval_copy_array(struct lang *L, value v);
value eval_dimension_size(struct lang *L, value array, value dim, srcloc at);
/* inside(O, P), min_extent(O), max_extent(O), trace(O, A, B [, N]) */
value eval_inside(struct lang *L, value obj, value p, srcloc at);
value eval_extent(struct lang *L, value obj, bool max, srcloc at);
value eval_trace(struct lang *L, value obj, value from, value dir,
                 const uint32_t *normal_sym, srcloc at);
value eval_input_file_name(struct lang *L);

/* #default { texture | pigment | finish } */
void eval_default(struct lang *L, ast *node);

/* Reports the undeclared identifier at `at`, suggesting the declared name
 * nearest to it. */
void eval_undeclared(struct lang *L, srcloc at);

/* Frees the table of shared textures at the end of a parse. */
void eval_intern_free(struct lang *L);

/* The scene-wide settings that follow from the whole parse (gamma). */
void eval_finish_scene(struct lang *L);

/* For the texture half of the evaluator (evaltex.c). */
bool eval_transform_item(struct lang *L, ast *it, xform *t);
void eval_misplaced(ast *item, const char *block);
const finish *eval_finish_block(struct lang *L, ast *node, const finish *base);
const interior *eval_interior_block(struct lang *L, ast *node,
                                    const interior *base);
const pigment *eval_keep_pigment(struct lang *L, const pigment *p);
texture *eval_keep_texture(struct lang *L, const texture *t);

#endif
