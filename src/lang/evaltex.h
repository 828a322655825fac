/* The evaluator's texture half: pigment, normal, texture and material
 * blocks, patterns with their modifiers, maps, warps and images
 * (reference 3.4.6 to 3.4.9).  eval.c hands these blocks over; the
 * results are scene data (src/texture/material.h, scene.h). */
#ifndef SCRY_LANG_EVALTEX_H
#define SCRY_LANG_EVALTEX_H

#include "lang/ast.h"
#include "lang/value.h"
#include "scene/scene.h"

struct lang;

/* pigment { ... } starting from base (NULL: the default pigment). */
const pigment *evtex_pigment(struct lang *L, ast *node, const pigment *base);
/* normal { ... } starting from base (NULL: none). */
const tnormal *evtex_normal(struct lang *L, ast *node, const tnormal *base);
/* texture { ... }: its layers, top first, in the statement arena. */
texture *evtex_texture(struct lang *L, ast *node);
/* The same from the items of a block (texture_map entries, tiles). */
texture *evtex_texture_items(struct lang *L, ast *items, srcloc at);

value evtex_normal_value(struct lang *L, ast *node);
value evtex_map_value(struct lang *L, ast *node);
value evtex_material_value(struct lang *L, ast *node);
/* function { pattern { ... } } and function { pigment { ... } } */
value evtex_pattern_function(struct lang *L, ast *node, srcloc at);

/* Object modifiers that belong to textures: normal, material,
 * interior_texture, uv_mapping.  False if the item is none of these. */
bool evtex_object_mod(struct lang *L, object *o, ast *it);

/* #default { normal { } }, and the default normal in effect. */
void evtex_default_normal(struct lang *L, ast *node);
void evtex_set_default_normal(struct lang *L, const tnormal *n);
const tnormal *evtex_current_default_normal(struct lang *L);

/* A texture made permanent (scene arena), its parts shared with equal
 * ones already kept. */
texture *evtex_keep_texture(struct lang *L, const texture *t);
/* #declare T = texture {...} texture {...}: the texture value below with
 * top's layers stacked on it (POV-Ray's Link_Textures). */
value evtex_layer_value(struct lang *L, value below, value top, srcloc at);
/* Whether top may be layered over below, as POV-Ray allows: only plain
 * textures stack (a patterned texture stands alone); otherwise an error
 * at `at` and false.  NULL below: anything goes. */
bool evtex_can_layer(const texture *below, const texture *top, srcloc at);

/* After the whole parse: images converted to the scene's working colour
 * space (gamma is known only then). */
void evtex_finish_scene(struct lang *L);

/* A data file (an image, a font) looked for where an include file would
 * be: the scene's folder, each +L path, the installed include folder.
 * The path found (malloc'd), NULL when there is none. */
char *evtex_find_file(struct lang *L, const char *name);

#endif
