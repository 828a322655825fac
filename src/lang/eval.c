/* Evaluation of statements into the scene.  Each function handles one
 * kind of block; its items are the node's children in source order. */
#include "lang/eval.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lang/eval_mesh.h"
#include "lang/evaltex.h"
#include "lang/expr.h"
#include "lang/lang.h"
#include "lang/lex.h"
#include "lang/srcfile.h"
#include "lang/symtab.h"
#include "parser.h"

/* Where Debian's povray-includes puts POV-Ray's include files and fonts. */
#define POVRAY_INCLUDE_DIR "/usr/share/povray-3.7/include"
#include "shapes/mesh.h"
#include "shapes/shape.h"
#include "shapes/ttf.h"

static const double DEG = 3.14159265358979323846 / 180.0;

/* A vector this short has no direction (a plane normal, a zero scale). */
#define ZERO_LENGTH 1e-20

static void misplaced(ast *item, const char *block) {
  diag_error(item->loc, "%s cannot be used in %s", lex_token_name(item->kind),
             block);
}

/* ---- Sharing equal textures -------------------------------------------- */

/* Open addressing over 64-bit hashes; entries are the canonical copies. */
typedef struct intern_table {
  const void **slot;
  uint64_t *hash;
  size_t n, cap;
  const void *last; /* the last canonical entity returned */
  /* the last one returned of each of a few sizes (one kind of entity
     each, mostly), checked before hashing */
  const void *recent[8];
  size_t recent_size[8];
} intern_table;

/* Hash of n bytes, eight at a time (the entities are arrays of doubles
 * and pointers). */
static uint64_t hash_bytes(const void *p, size_t n, uint64_t h) {
  const unsigned char *b = p;
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    uint64_t w;
    memcpy(&w, b + i, 8);
    h = (h ^ w) * 0x9E3779B97F4A7C15ULL;
    h ^= h >> 29;
  }
  for (; i < n; i++) h = (h ^ b[i]) * 1099511628211ULL;
  return h;
}

/* The canonical copy in the scene arena of an entity of `size` bytes
 * (compared byte for byte: entities are built by copying zeroed or
 * static ones, so their padding is zero).  p itself may be a temporary
 * of the statement arena. */
static const void *intern(lang *L, const void *p, size_t size) {
  intern_table *t = L->interned;
  /* the same canonical entity again (a default finish, say) */
  if (t && p == t->last) return p;
  /* the same contents as the last one of its size (a loop's objects
     often share a texture): no hashing */
  size_t r = (size >> 3) & 7;
  if (t && t->recent_size[r] == size && memcmp(t->recent[r], p, size) == 0)
    return t->last = t->recent[r];
  if (!t) t = L->interned = xcalloc(1, sizeof *t);
  if (2 * (t->n + 1) > t->cap) {
    size_t cap = t->cap ? t->cap * 2 : 1024;
    const void **slot = xcalloc(cap, sizeof *slot);
    uint64_t *hash = xcalloc(cap, sizeof *hash);
    for (size_t i = 0; i < t->cap; i++) {
      if (!t->slot[i]) continue;
      size_t j = t->hash[i] & (cap - 1);
      while (slot[j]) j = (j + 1) & (cap - 1);
      slot[j] = t->slot[i];
      hash[j] = t->hash[i];
    }
    free(t->slot);
    free(t->hash);
    t->slot = slot;
    t->hash = hash;
    t->cap = cap;
  }
  uint64_t h = hash_bytes(p, size, 1469598103934665603ULL ^ size);
  size_t j = h & (t->cap - 1);
  for (; t->slot[j]; j = (j + 1) & (t->cap - 1))
    if (t->hash[j] == h && memcmp(t->slot[j], p, size) == 0) break;
  if (!t->slot[j]) {
    t->slot[j] = arena_dup(L->mem, p, size);
    t->hash[j] = h;
    t->n++;
  }
  t->recent[r] = t->slot[j];
  t->recent_size[r] = size;
  return t->last = t->slot[j];
}

void eval_intern_free(lang *L) {
  if (!L->interned) return;
  free(L->interned->slot);
  free(L->interned->hash);
  free(L->interned);
  L->interned = NULL;
}

static const pigment *keep_pigment(lang *L, const pigment *p) {
  return p ? intern(L, p, sizeof *p) : NULL;
}

static const finish *keep_finish(lang *L, const finish *f) {
  return f ? intern(L, f, sizeof *f) : NULL;
}

/* A texture built in the statement arena, made permanent: its parts are
 * shared with any equal ones already in the scene. */
static texture *keep_texture(lang *L, const texture *t) {
  if (!t) return NULL;
  texture copy = *t;
  copy.next = keep_texture(L, t->next);
  copy.pigment = keep_pigment(L, t->pigment);
  copy.finish = keep_finish(L, t->finish);
  if (t->pattern) {
    copy.pattern = arena_dup(L->mem, t->pattern, sizeof *t->pattern);
    return arena_dup(L->mem, &copy, sizeof copy);
  }
  return (texture *)intern(L, &copy, sizeof copy);
}

/* Moves what an object's modifiers made in the statement arena (its
 * texture, its interior) to the scene's memory; done after the last
 * modifier, also those a light applies after its looks_like or
 * projected_through object, since that arena is given back after each
 * CSG child and each statement.  Returns o. */
static object *keep_object(lang *L, object *o) {
  o->tex = keep_texture(L, o->tex);
  if (o->interior)
    o->interior = (interior *)intern(L, o->interior, sizeof *o->interior);
  return o;
}

/* ---- Transformations ------------------------------------------------- */

/* scale with a zero component would make the transform singular; POV-Ray
 * replaces each zero by 1 and warns. */
static vec3 safe_scale(vec3 s, srcloc at) {
  double c[3] = {s.x, s.y, s.z};
  bool fixed = false;
  for (int i = 0; i < 3; i++)
    if (c[i] == 0) c[i] = 1, fixed = true;
  if (fixed)
    diag_warning(at, "scale by 0 ignored in that direction (treated as 1)");
  return v3(c[0], c[1], c[2]);
}

/* One transformation item; false if the node is not one. */
static bool eval_xform_item(lang *L, ast *it, xform *t) {
  switch (it->kind) {
  case K_TRANSLATE:
    xform_translate(t, expr_get_vec3(L, &it->v[0], it->vloc[0], "translate"));
    return true;
  case K_ROTATE:
    xform_rotate(t, expr_get_vec3(L, &it->v[0], it->vloc[0], "rotate"));
    return true;
  case K_SCALE:
    xform_scale(t, safe_scale(expr_get_vec3(L, &it->v[0], it->vloc[0], "scale"),
                              it->vloc[0]));
    return true;
  case K_MATRIX: {
    double m[12];
    for (int i = 0; i < 12; i++)
      m[i] = expr_get_float(L, &it->v[i], it->vloc[i], "a matrix entry");
    if (!xform_from_matrix(t, m)) {
      diag_error(it->loc, "this matrix is singular: it has no inverse");
      xform_identity(t);
    }
    return true;
  }
  case AST_IDENT:
    if (it->v[0].kind != VAL_TRANSFORM) return false;
    *t = *it->v[0].u.xf;
    return true;
  case K_TRANSFORM: {
    xform_identity(t);
    for (ast *k = it->kids; k; k = k->next) {
      xform step;
      if (k->kind == K_INVERSE) {
        xform_invert(t);
      } else if (eval_xform_item(L, k, &step)) {
        xform_then(t, &step);
      }
    }
    return true;
  }
  }
  return false;
}

value eval_transform_value(lang *L, ast *node) {
  xform t;
  eval_xform_item(L, node, &t);
  value v = {.kind = VAL_TRANSFORM};
  v.u.xf = arena_dup(L->mem, &t, sizeof t);
  return v;
}

/* ---- Pigment, finish, texture, interior ------------------------------ */

/* pigment { ... }, starting from base (POV-Ray modifies the pigment
 * already there): evaltex.c reads pigments, normals and textures. */
static const pigment *eval_pigment(lang *L, ast *node, const pigment *base) {
  return evtex_pigment(L, node, base);
}

value eval_pigment_value(lang *L, ast *node) {
  value v = {.kind = VAL_PIGMENT};
  v.u.pig = keep_pigment(L, eval_pigment(L, node, NULL));
  return v;
}

static rgb colour_rgb(lang *L, ast *it, const char *what) {
  return rgbft_rgb(expr_get_colour(L, &it->v[0], it->vloc[0], what));
}

static double item_float(lang *L, ast *it) {
  return expr_get_float(L, &it->v[0], it->vloc[0], lex_token_name(it->kind));
}

/* reflection { COLOR_MIN [, COLOR_MAX] [fresnel B] [falloff F]
 * [exponent E] [metallic M] } */
static void eval_reflection_block(lang *L, ast *node, finish *f) {
  rgb first = colour_rgb(L, node, "reflection");
  f->refl_min = f->refl_max = first;
  if (node->n == 2) {
    ast second = *node;
    second.v = node->v + 1;
    second.vloc = node->vloc + 1;
    f->refl_max = colour_rgb(L, &second, "reflection");
  }
  for (ast *it = node->kids; it; it = it->next) {
    switch (it->kind) {
    case K_FRESNEL: f->refl_fresnel = expr_truth(item_float(L, it)); break;
    case K_FALLOFF: f->refl_falloff = item_float(L, it); break;
    case K_EXPONENT: f->refl_exponent = item_float(L, it); break;
    case K_METALLIC: f->refl_metallic = item_float(L, it); break;
    }
  }
  /* fresnel with a single colour: that colour is the maximum, at grazing
   * angles, and the minimum is 0 */
  if (f->refl_fresnel && node->n == 1) f->refl_min = rgb_grey(0);
}

/* Which intensities of a finish block were given with `albedo`. */
typedef struct albedo_flags {
  bool diffuse, phong, specular;
} albedo_flags;

static void not_rendered(lang *L, srcloc at, bool used, const char *feature);

static void eval_finish_item(lang *L, ast *it, finish *f, albedo_flags *alb) {
  switch (it->kind) {
  case AST_IDENT: *f = *it->v[0].u.fin; break;
  case K_AMBIENT: f->ambient = colour_rgb(L, it, "ambient"); break;
  case K_EMISSION: f->emission = colour_rgb(L, it, "emission"); break;
  case K_ALBEDO:
  case K_DIFFUSE:
    /* diffuse FRONT [, BACK]; without BACK the back is 0 again */
    f->diffuse = item_float(L, it);
    f->diffuse_back =
        it->n > 1 ? expr_get_float(L, &it->v[1], it->vloc[1], "diffuse") : 0;
    alb->diffuse = it->kind == K_ALBEDO;
    break;
  case K_BRILLIANCE: f->brilliance = item_float(L, it); break;
  case K_PHONG:
    f->phong = item_float(L, it);
    alb->phong = it->n > 1;
    break;
  case K_PHONG_SIZE: f->phong_size = item_float(L, it); break;
  case K_SPECULAR:
    f->specular = item_float(L, it);
    alb->specular = it->n > 1;
    break;
  case K_CRAND: f->crand = item_float(L, it); break;
  case K_SUBSURFACE:
    not_rendered(L, it->loc, true, "subsurface light transport");
    break;
  case K_IRID:
    f->irid = item_float(L, it);
    for (ast *k = it->kids; k; k = k->next) {
      if (k->kind == K_THICKNESS)
        f->irid_thickness = item_float(L, k);
      else if (k->kind == K_TURBULENCE)
        f->irid_turbulence =
            expr_get_vec3(L, &k->v[0], k->vloc[0], "turbulence").x;
    }
    break;
  case K_ROUGHNESS: {
    /* roughness 0 makes a highlight of zero size; POV-Ray warns */
    double r = item_float(L, it);
    if (r == 0)
      diag_warning(it->vloc[0], "roughness 0: the specular highlight vanishes");
    f->roughness = r;
    break;
  }
  case K_METALLIC: f->metallic = item_float(L, it); break;
  case K_REFLECTION:
    if (it->kids || it->n == 2) {
      eval_reflection_block(L, it, f);
    } else {
      f->refl_min = f->refl_max = colour_rgb(L, it, "reflection");
      f->refl_fresnel = false;
    }
    break;
  case K_REFLECTION_EXPONENT: f->refl_exponent = item_float(L, it); break;
  case K_CONSERVE_ENERGY:
    f->conserve_energy = expr_truth(item_float(L, it));
    break;
  default: misplaced(it, "a finish"); break;
  }
}

/* `albedo` rescales an intensity, with the finish's final brilliance,
 * phong_size or roughness, so that 1 sends back all the light that comes
 * in (POV-Ray's factors). */
static void apply_albedo(finish *f, const albedo_flags *alb) {
  if (alb->diffuse) {
    f->diffuse *= (f->brilliance + 1) / 2;
    f->diffuse_back *= (f->brilliance + 1) / 2;
  }
  if (alb->phong) f->phong *= (f->phong_size + 1) / 2;
  if (alb->specular && f->roughness != 0) {
    double e = 1 / f->roughness;
    f->specular *= (e + 2) / (4 * (2 - pow(2, -e / 2)));
  }
}

static const finish *eval_finish(lang *L, ast *node, const finish *base) {
  finish *f =
      arena_dup(&L->ast_mem, base ? base : L->default_finish, sizeof *f);
  albedo_flags alb = {false, false, false};
  for (ast *it = node->kids; it; it = it->next)
    eval_finish_item(L, it, f, &alb);
  apply_albedo(f, &alb);
  return f;
}

value eval_finish_value(lang *L, ast *node) {
  value v = {.kind = VAL_FINISH};
  v.u.fin = keep_finish(L, eval_finish(L, node, NULL));
  return v;
}

static texture *texture_new(lang *L) {
  texture *t = ARENA_NEW(&L->ast_mem, texture);
  t->pigment = L->default_pigment;
  t->finish = L->default_finish;
  t->normal = evtex_current_default_normal(L);
  return t;
}

/* texture { ... }: evaltex.c */
static texture *eval_texture(lang *L, ast *node) {
  return evtex_texture(L, node);
}

value eval_texture_value(lang *L, ast *node) {
  value v = {.kind = VAL_TEXTURE};
  v.u.tex = keep_texture(L, eval_texture(L, node));
  return v;
}

/* A feature that scry reads but does not simulate yet: said once per
 * scene, where an object first uses it, so that the picture's difference
 * from POV-Ray's is never silent. */
static void not_rendered(lang *L, srcloc at, bool used, const char *feature) {
  if (!used) return;
  for (int i = 0; i < L->n_not_rendered; i++)
    if (strcmp(L->not_rendered[i], feature) == 0) return;
  if (L->n_not_rendered < LANG_MAX_NOT_RENDERED)
    L->not_rendered[L->n_not_rendered++] = feature;
  diag_warning(
      at, "scry does not simulate %s yet: the image is rendered without it",
      feature);
}

static const interior *eval_interior(lang *L, ast *node, const interior *base) {
  interior *in =
      arena_dup(&L->ast_mem, base ? base : &interior_default, sizeof *in);
  for (ast *it = node->kids; it; it = it->next) {
    switch (it->kind) {
    case AST_IDENT: *in = *it->v[0].u.inter; break;
    case K_IOR: in->ior = item_float(L, it); break;
    case K_FADE_DISTANCE: in->fade_distance = item_float(L, it); break;
    case K_FADE_POWER: in->fade_power = item_float(L, it); break;
    case K_FADE_COLOR: in->fade_colour = colour_rgb(L, it, "fade_color"); break;
    case K_DISPERSION: in->dispersion = item_float(L, it); break;
    case K_DISPERSION_SAMPLES: {
      double n = item_float(L, it);
      in->dispersion_samples = n < 2 ? 2 : value_to_int(n);
      break;
    }
    case K_CAUSTICS: in->caustics = item_float(L, it); break;
    default: misplaced(it, "an interior"); break;
    }
  }
  return in;
}

value eval_interior_value(lang *L, ast *node) {
  value v = {.kind = VAL_INTERIOR};
  v.u.inter = intern(L, eval_interior(L, node, NULL), sizeof(interior));
  return v;
}

/* ---- Objects --------------------------------------------------------- */

static bool is_object_node(const ast *n) {
  switch (n->kind) {
  case AST_EVALUATED:
  case K_SPHERE:
  case K_PLANE:
  case K_BOX:
  case K_UNION:
  case K_LIGHT_GROUP:
  case K_OBJECT:
  case K_LIGHT_SOURCE:
  case K_CYLINDER:
  case K_CONE:
  case K_DISC:
  case K_QUADRIC:
  case K_TORUS:
  case K_OVUS:
  case K_SUPERELLIPSOID:
  case K_CUBIC:
  case K_QUARTIC:
  case K_POLY:
  case K_TRIANGLE:
  case K_SMOOTH_TRIANGLE:
  case K_POLYGON:
  case K_PRISM:
  case K_LATHE:
  case K_SOR:
  case K_TEXT:
  case K_MESH:
  case K_MESH2:
  case K_MERGE:
  case K_INTERSECTION:
  case K_DIFFERENCE: return true;
  }
  return false;
}

/* The object's own top texture layer, copied so that it can be changed;
 * NULL (after an error) over a patterned texture, which POV-Ray does not
 * layer over. */
static texture *own_texture(lang *L, object *o, srcloc at) {
  if (!o->tex) {
    o->tex = texture_new(L);
  } else if (o->tex->kind != TEXTURE_PLAIN) {
    diag_error(at, "cannot layer over a patterned texture");
    return NULL;
  } else {
    texture *t = arena_dup(&L->ast_mem, o->tex, sizeof *t);
    o->tex = t;
  }
  return o->tex;
}

/* texture {...} on an object: a second texture is layered on top. */
static void add_texture(object *o, texture *t, srcloc at) {
  if (!evtex_can_layer(o->tex, t, at)) return;
  if (!o->tex) {
    o->tex = t;
    return;
  }
  texture *last = t;
  while (last->next) last = last->next;
  last->next = o->tex;
  o->tex = t;
}

static void eval_clip_or_bound(lang *L, object *o, ast *it);
static void set_flag(lang *L, object *o, ast *it, uint32_t flag);

static void eval_object_mod(lang *L, object *o, ast *it) {
  xform t;
  switch (it->kind) {
  case K_PHOTONS:
  case K_RADIOSITY:
    return; /* an object's part in photons or radiosity: not simulated */
  case K_TEXTURE: add_texture(o, eval_texture(L, it), it->loc); return;
  case K_PIGMENT: {
    texture *tx = own_texture(L, o, it->loc);
    if (tx) tx->pigment = eval_pigment(L, it, tx->pigment);
    return;
  }
  case K_FINISH: {
    texture *tx = own_texture(L, o, it->loc);
    if (tx) tx->finish = eval_finish(L, it, tx->finish);
    return;
  }
  case K_NORMAL: {
    texture *tx = own_texture(L, o, it->loc);
    if (tx) tx->normal = evtex_normal(L, it, tx->normal);
    return;
  }
  case K_MATERIAL:
  case K_INTERIOR_TEXTURE:
  case K_UV_MAPPING: evtex_object_mod(L, o, it); return;
  case K_INTERIOR:
    o->interior = (interior *)eval_interior(L, it, o->interior);
    return;
  case K_CUTAWAY_TEXTURES:
    if (!o->ops || o->ops->kind != SHAPE_INTERSECTION)
      diag_error(it->loc, "cutaway_textures can be used only with "
                          "intersection and difference");
    else
      o->flags |= OBJ_CUTAWAY;
    return;
  case K_NO_SHADOW: o->flags |= OBJ_NO_SHADOW; return;
  case K_INVERSE: o->flags ^= OBJ_INVERSE; return;
  case K_NO_IMAGE: set_flag(L, o, it, OBJ_NO_IMAGE); return;
  case K_NO_REFLECTION: set_flag(L, o, it, OBJ_NO_REFLECTION); return;
  case K_DOUBLE_ILLUMINATE: set_flag(L, o, it, OBJ_DOUBLE_ILLUMINATE); return;
  case K_CLIPPED_BY:
  case K_BOUNDED_BY: eval_clip_or_bound(L, o, it); return;
  case K_OPEN:
    if (!shape_set_open(o))
      diag_warning(it->loc, "'open' has no effect on this object");
    return;
  case K_STURM:
    if (!shape_set_sturm(o, expr_truth(item_float(L, it))))
      diag_warning(it->loc, "'sturm' has no effect on this object");
    return;
  case K_HOLLOW:
    o->flags |= OBJ_HOLLOW_SET;
    if (expr_truth(item_float(L, it)))
      o->flags |= OBJ_HOLLOW;
    else
      o->flags &= ~(uint32_t)OBJ_HOLLOW;
    return;
  case K_HIERARCHY:
    /* read by mesh_own_mods in the mesh's own block; POV-Ray ignores it
       on a copy, object { M hierarchy off } */
    if (o->ops != &mesh_ops)
      diag_warning(it->loc, "'hierarchy' has no effect on this object");
    return;
  }
  if (eval_xform_item(L, it, &t)) {
    object_transform(L->mem, o, &t);
    return;
  }
  misplaced(it, "an object");
}

static object *eval_object(lang *L, ast *node);
static void eval_looks_like(lang *L, object *o, ast *it);

/* Light modifiers, in order, as POV-Ray reads them: the keywords of a
 * spotlight or cylinder light need that kind first. */
static bool light_needs(const light *l, ast *it, bool parallel_ok) {
  if (l->kind != LIGHT_POINT || (parallel_ok && l->parallel)) return true;
  diag_error(it->loc, "%s needs spotlight or cylinder%s before it",
             lex_keyword_name(it->kind), parallel_ok ? " (or parallel)" : "");
  return false;
}

static void eval_light_item(lang *L, object *o, ast *it) {
  light *l = object_light(o);
  switch (it->kind) {
  case K_SHADOWLESS: l->shadowless = true; return;
  case K_FADE_DISTANCE: l->fade_distance = item_float(L, it); return;
  case K_FADE_POWER: l->fade_power = item_float(L, it); return;
  case K_COLOR: l->colour = colour_rgb(L, it, "a light's color"); return;
  case K_SPOTLIGHT:
    l->kind = LIGHT_SPOT;
    l->radius = cos(30 * DEG);
    l->falloff = cos(45 * DEG);
    l->tightness = 0;
    return;
  case K_CYLINDER:
    l->kind = LIGHT_CYLINDER;
    l->radius = 0.75;
    l->falloff = 1;
    l->tightness = 0;
    l->parallel = true;
    return;
  case K_PARALLEL: l->parallel = true; return;
  case K_POINT_AT:
    if (light_needs(l, it, true))
      l->point_at = expr_get_vec3(L, &it->v[0], it->vloc[0], "point_at");
    return;
  case K_TIGHTNESS:
    if (light_needs(l, it, false)) l->tightness = item_float(L, it);
    return;
  case K_RADIUS:
  case K_FALLOFF:
    if (light_needs(l, it, false)) {
      /* a spotlight's angles are kept as cosines */
      double v = item_float(L, it);
      if (l->kind == LIGHT_SPOT) v = cos(v * DEG);
      if (it->kind == K_RADIUS)
        l->radius = v;
      else
        l->falloff = v;
    }
    return;
  case K_AREA_LIGHT: {
    l->area = true;
    l->axis1 = expr_get_vec3(L, &it->v[0], it->vloc[0], "area_light");
    l->axis2 = expr_get_vec3(L, &it->v[1], it->vloc[1], "area_light");
    double n1 = expr_get_float(L, &it->v[2], it->vloc[2], "area_light");
    double n2 = expr_get_float(L, &it->v[3], it->vloc[3], "area_light");
    l->size1 = value_to_int(n1);
    l->size2 = value_to_int(n2);
    if (l->size1 < 1 || l->size2 < 1 || l->size1 > LIGHT_MAX_AREA_SIZE ||
        l->size2 > LIGHT_MAX_AREA_SIZE)
      diag_error(
          it->vloc[l->size1 < 1 || l->size1 > LIGHT_MAX_AREA_SIZE ? 2 : 3],
          "an area light has 1 to %d points along each axis",
          LIGHT_MAX_AREA_SIZE);
    return;
  }
  case K_ADAPTIVE: {
    double a = item_float(L, it);
    l->adaptive = a < 0 ? 0 : value_to_int(a);
    return;
  }
  case K_JITTER: l->jitter = true; return;
  case K_CIRCULAR:
  case K_ORIENT:
    if (!l->area)
      diag_warning(it->loc, "%s only affects an area_light",
                   lex_keyword_name(it->kind));
    if (it->kind == K_CIRCULAR)
      l->circular = true;
    else
      l->orient = true;
    return;
  case K_AREA_ILLUMINATION:
    l->area_illumination = expr_truth(item_float(L, it));
    return;
  case K_MEDIA_INTERACTION:
    l->media_interaction = expr_truth(item_float(L, it));
    return;
  case K_MEDIA_ATTENUATION:
    l->media_attenuation = expr_truth(item_float(L, it));
    return;
  case K_LOOKS_LIKE: eval_looks_like(L, o, it); return;
  case K_PHOTONS: return; /* matters only with photons (not simulated) */
  case K_PROJECTED_THROUGH: {
    object *p = eval_object(L, it->kids);
    if (!p) return;
    for (ast *m = it->kids->next; m; m = m->next) eval_object_mod(L, p, m);
    l->projected_through = keep_object(L, p);
    return;
  }
  }
  eval_object_mod(L, o, it);
}

/* looks_like { OBJECT MODS }: the light's child, placed at the light,
 * casting no shadow; like POV-Ray, the light becomes a union holding it. */
static void eval_looks_like(lang *L, object *o, ast *it) {
  if (o->n_kids) {
    diag_error(it->loc, "a light_source has one looks_like at most");
    return;
  }
  object *shape = eval_object(L, it->kids);
  if (!shape) return;
  xform t;
  xform_identity(&t);
  xform_translate(&t, object_light(o)->pos);
  object_transform(L->mem, shape, &t);
  for (ast *m = it->kids->next; m; m = m->next) eval_object_mod(L, shape, m);
  keep_object(L, shape);
  shape->flags |= OBJ_NO_SHADOW;
  o->kids = ARENA_ARRAY(L->mem, object *, 1);
  o->kids[0] = shape;
  o->n_kids = 1;
  o->ops = &union_ops;
  o->flags |= OBJ_NO_SHADOW;
}

/* light_source { LIGHT MODIFIERS }: a copy of a declared light, moved by
 * the object modifiers after it. */
static object *light_copy(lang *L, ast *node) {
  const object *src = node->v[0].u.obj;
  if (!object_light(src)) {
    diag_error(node->vloc[0],
               "light_source { } may start with a light identifier, not "
               "another object");
    return NULL;
  }
  /* the copy has a light of its own (object_copy copies it) */
  object *o = object_copy(L->mem, src);
  object_light(o)->loc = node->loc;
  o->loc = node->loc;
  for (ast *it = node->kids; it; it = it->next) eval_object_mod(L, o, it);
  return o;
}

static object *eval_light(lang *L, ast *node) {
  if (node->n == 1) return light_copy(L, node);
  object *o = ARENA_NEW(L->mem, object);
  light *l = ARENA_NEW(L->mem, light);
  l->kind = LIGHT_POINT;
  l->pos = expr_get_vec3(L, &node->v[0], node->vloc[0], "the light's position");
  l->colour = rgbft_rgb(
      expr_get_colour(L, &node->v[1], node->vloc[1], "the light's color"));
  l->point_at = v3(0, 0, 1);
  l->axis1 = v3(0, 0, 1);
  l->axis2 = v3(0, 1, 0);
  l->adaptive = LIGHT_ADAPTIVE_DEFAULT;
  l->media_interaction = true;
  l->loc = node->loc;
  object_more_of(L->mem, o)->light = l;
  o->loc = node->loc;
  for (ast *it = node->kids; it; it = it->next) eval_light_item(L, o, it);
  if (l->circular && l->area && (l->size1 <= 1 || l->size2 <= 1))
    diag_error(node->loc, "a circular area light needs more than 1 point "
                          "along each axis");
  return o;
}

static object *eval_object(lang *L, ast *node);

/* cylinder { BASE, CAP, RADIUS } and cone { BASE, R1, CAP, R2 } */
static object *eval_cone(lang *L, ast *node) {
  bool cyl = node->kind == K_CYLINDER;
  const char *what = cyl ? "a cylinder" : "a cone";
  char msg[64];
  snprintf(msg, sizeof msg, "the base of %s", what);
  vec3 base = expr_get_vec3(L, &node->v[0], node->vloc[0], msg);
  int cap_i = cyl ? 1 : 2;
  snprintf(msg, sizeof msg, "the cap of %s", what);
  vec3 cap = expr_get_vec3(L, &node->v[cap_i], node->vloc[cap_i], msg);
  snprintf(msg, sizeof msg, "a radius of %s", what);
  double r1 =
      expr_get_float(L, &node->v[cyl ? 2 : 1], node->vloc[cyl ? 2 : 1], msg);
  double r2 = cyl ? r1 : expr_get_float(L, &node->v[3], node->vloc[3], msg);
  if (v3_len(v3_sub(cap, base)) < ZERO_LENGTH) {
    diag_error(node->loc, "degenerate %s: its base and cap are the same point",
               cyl ? "cylinder" : "cone");
    cap = v3_add(base, v3(0, 1, 0));
  }
  return cone_new(L->mem, base, r1, cap, r2, cyl || r1 == r2);
}

/* torus { MAJOR, MINOR } */
static object *eval_torus(lang *L, ast *node) {
  double r[2];
  for (int i = 0; i < 2; i++) {
    r[i] = expr_get_float(L, &node->v[i], node->vloc[i],
                          i ? "the minor radius of a torus"
                            : "the major radius of a torus");
    if (r[i] < 0)
      diag_warning(node->vloc[i], "negative torus radius; using %g", -r[i]);
  }
  return torus_new(L->mem, r[0], r[1]);
}

/* ovus { BOTTOM_RADIUS, TOP_RADIUS }: a top radius of twice the bottom
 * one or more makes the top sphere alone, as POV-Ray does. */
static object *eval_ovus(lang *L, ast *node) {
  double b =
      expr_get_float(L, &node->v[0], node->vloc[0], "the radius of an ovus");
  double t =
      expr_get_float(L, &node->v[1], node->vloc[1], "the radius of an ovus");
  if (b < 0 || t < 0) {
    diag_error(node->loc, "the radii of an ovus cannot be negative");
    return NULL;
  }
  if (t < 2 * b) return ovus_new(L->mem, b, t);
  diag_warning(node->vloc[1],
               "the top radius of an ovus should be less than twice the "
               "bottom one; using a sphere, which is what it would be");
  return sphere_new(L->mem, v3(0, b, 0), t);
}

/* superellipsoid { <E, N> } */
static object *eval_superellipsoid(lang *L, ast *node) {
  vec3 v = expr_get_vec3(L, &node->v[0], node->vloc[0],
                         "the exponents of a superellipsoid");
  if (!(v.x > 0 && v.y > 0)) {
    diag_error(node->vloc[0],
               "the exponents of a superellipsoid must be positive");
    return NULL;
  }
  return superellipsoid_new(L->mem, v.x, v.y);
}

/* poly { ORDER, <COEFFICIENTS> }, cubic { <20 COEFFICIENTS> } and
 * quartic { <35 COEFFICIENTS> }: the coefficients are the block's first
 * item, an AST_LIST of values. */
static object *eval_poly(lang *L, ast *node) {
  const char *name = lex_keyword_name(node->kind);
  int order = node->kind == K_CUBIC ? 3 : node->kind == K_QUARTIC ? 4 : 0;
  if (!order) {
    double f =
        expr_get_float(L, &node->v[0], node->vloc[0], "the order of a poly");
    order = value_to_int(f);
    if (order < 2 || order > POLY_MAX_ORDER) {
      diag_error(node->vloc[0], "the order of a poly must be from 2 to %d",
                 POLY_MAX_ORDER);
      return NULL;
    }
  }
  ast *list = node->kids;
  int want = poly_term_count(order), got = 0;
  for (ast *c = list->kids; c; c = c->next) got++;
  if (got != want) {
    if (node->kind == K_POLY)
      diag_error(list->loc, "a poly of order %d takes %d coefficients, not %d",
                 order, want, got);
    else
      diag_error(list->loc, "a %s takes %d coefficients, not %d", name, want,
                 got);
    return NULL;
  }
  double *coef = ARENA_ARRAY(L->mem, double, want);
  int i = 0;
  for (ast *c = list->kids; c; c = c->next)
    coef[i++] = expr_get_float(L, &c->v[0], c->loc, "a coefficient");
  return poly_new(L->mem, order, coef);
}

/* A mesh's own block: `hierarchy off` there (not on a later copy) gives
 * CSG every hit of a hollow mesh, as in POV-Ray (mesh_set_hierarchy). */
static object *mesh_own_mods(lang *L, ast *node) {
  if (node->v[0].kind != VAL_OBJECT) return NULL;
  object *o = node->v[0].u.obj;
  for (ast *it = node->kids; it; it = it->next)
    if (it->kind == K_HIERARCHY)
      mesh_set_hierarchy(o, expr_truth(item_float(L, it)));
  return o;
}

/* prism { [SPLINE] [SWEEP] y1, y2, n, <x, z>... }: node->v[0] is y1, the
 * AST_LIST holds the kinds, y2, n and the points. */
static object *eval_prism(lang *L, ast *node) {
  double y1 = expr_get_float(L, &node->v[0], node->vloc[0],
                             "the first height of a prism");
  ast *it = node->kids->kids;
  bool conic = false;
  spline_kind kind = SPLINE_LINEAR;
  for (; it && it->kind != AST_VALUE; it = it->next) {
    switch (it->kind) {
    case K_CONIC_SWEEP: conic = true; break;
    case K_LINEAR_SWEEP: conic = false; break;
    case K_LINEAR_SPLINE: kind = SPLINE_LINEAR; break;
    case K_QUADRATIC_SPLINE: kind = SPLINE_QUADRATIC; break;
    case K_CUBIC_SPLINE: kind = SPLINE_CUBIC; break;
    case K_BEZIER_SPLINE: kind = SPLINE_BEZIER; break;
    }
  }
  if (!it || !it->next) {
    diag_error(node->loc, "a prism needs two heights and the number of its "
                          "points");
    return NULL;
  }
  double y2 =
      expr_get_float(L, &it->v[0], it->loc, "the second height of a prism");
  it = it->next;
  double c =
      expr_get_float(L, &it->v[0], it->loc, "the number of points of a prism");
  long want = value_to_long(c);
  uint32_t got = 0;
  for (ast *k = it->next; k; k = k->next) got++;
  if (want < 3) {
    diag_error(it->loc, "a prism needs at least 3 points, not %ld", want);
    return NULL;
  }
  if ((long)got != want) {
    diag_error(got < want ? node->loc : it->loc,
               "this prism says it has %ld points but gives %u", want, got);
    return NULL;
  }
  double *xz = arena_alloc(&L->ast_mem, 2 * got * sizeof *xz);
  uint32_t n = 0;
  for (ast *k = it->next; k; k = k->next, n++) {
    vec3 p = expr_get_vec3(L, &k->v[0], k->loc, "a prism's point");
    xz[2 * n] = p.x;
    xz[2 * n + 1] = p.y; /* <x, z>: the second component is z */
  }
  bool unclosed;
  object *o = prism_new(L->mem, y1, y2, conic, kind, xz, n, &unclosed);
  if (!o && kind == SPLINE_BEZIER)
    diag_error(node->loc,
               "this bezier_spline prism has %u points: it takes four for "
               "each segment",
               n);
  else if (!o)
    diag_error(node->loc,
               "too few points in this prism: a %s needs its control "
               "points",
               kind == SPLINE_QUADRATIC ? "quadratic_spline" : "cubic_spline");
  if (unclosed)
    diag_warning(node->loc, "prism not closed: closing it, as POV-Ray does");
  return o;
}

/* lathe { [SPLINE] n, <r, y>... }: node->v[0] is n, the AST_LIST holds
 * the spline kind and the points. */
static object *eval_lathe(lang *L, ast *node) {
  spline_kind kind = SPLINE_LINEAR;
  ast *it = node->kids->kids;
  for (; it && it->kind != AST_VALUE; it = it->next) {
    switch (it->kind) {
    case K_LINEAR_SPLINE: kind = SPLINE_LINEAR; break;
    case K_QUADRATIC_SPLINE: kind = SPLINE_QUADRATIC; break;
    case K_CUBIC_SPLINE: kind = SPLINE_CUBIC; break;
    case K_BEZIER_SPLINE: kind = SPLINE_BEZIER; break;
    default:
      diag_error(it->loc, "a lathe takes no %s (only prisms are swept)",
                 lex_token_name(it->kind));
      return NULL;
    }
  }
  double c = expr_get_float(L, &node->v[0], node->vloc[0],
                            "the number of points of a lathe");
  long want = value_to_long(c);
  uint32_t got = 0;
  for (ast *k = it; k; k = k->next) got++;
  if ((long)got != want) {
    diag_error(got < want ? node->loc : node->vloc[0],
               "this lathe says it has %ld points but gives %u", want, got);
    return NULL;
  }
  double *ry = arena_alloc(&L->ast_mem, 2 * (got ? got : 1) * sizeof *ry);
  uint32_t n = 0;
  for (ast *k = it; k; k = k->next, n++) {
    vec3 p = expr_get_vec3(L, &k->v[0], k->loc, "a lathe's point");
    ry[2 * n] = p.x;
    ry[2 * n + 1] = p.y;
  }
  object *o = lathe_new(L->mem, kind, ry, n);
  if (!o)
    diag_error(node->loc,
               "too few points in this lathe: a linear_spline needs 2, a "
               "quadratic_spline 3, a cubic_spline 4, a bezier_spline 4 "
               "for each segment");
  return o;
}

/* sor { n, <r, y>... }: node->v[0] is n, the AST_LIST the points. */
static object *eval_sor(lang *L, ast *node) {
  double c = expr_get_float(L, &node->v[0], node->vloc[0],
                            "the number of points of a sor");
  long want = value_to_long(c);
  uint32_t got = 0;
  for (ast *k = node->kids->kids; k; k = k->next) got++;
  if ((long)got != want) {
    diag_error(got < want ? node->loc : node->vloc[0],
               "this sor says it has %ld points but gives %u", want, got);
    return NULL;
  }
  double *ry = arena_alloc(&L->ast_mem, 2 * (got ? got : 1) * sizeof *ry);
  uint32_t n = 0;
  for (ast *k = node->kids->kids; k; k = k->next, n++) {
    vec3 p = expr_get_vec3(L, &k->v[0], k->loc, "a sor's point");
    ry[2 * n] = p.x;
    ry[2 * n + 1] = p.y;
  }
  const char *why;
  object *o = sor_new(L->mem, ry, n, &why);
  if (!o) diag_error(node->loc, "%s", why);
  return o;
}

/* A string's characters as code points: UTF-8 where the bytes are
 * UTF-8, any other byte as itself (Latin-1).  Returns how many. */
static uint32_t decode_text(const vstring *s, uint32_t *codes) {
  const unsigned char *p = (const unsigned char *)s->s;
  uint32_t n = 0;
  for (size_t i = 0; i < s->len;) {
    unsigned c = p[i];
    int more = c >= 0xF0 && c < 0xF8 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
    if (c >= 0xF8) more = 0;
    uint32_t code = more ? c & (0x3F >> more) : c;
    bool ok = more && i + (size_t)more < s->len;
    for (int k = 1; ok && k <= more; k++) {
      if ((p[i + k] & 0xC0) != 0x80) ok = false;
      code = code << 6 | (p[i + k] & 0x3F);
    }
    if (!ok) code = c, more = 0;
    codes[n++] = code;
    i += 1 + (size_t)more;
  }
  return n;
}

/* text { ttf FONT STRING thickness, offset } (reference 3.4.5.1.16; commas
 * anywhere between the four), or
 * text { internal N ... }, which names the fonts POV-Ray builds in by
 * their files (0 povlogo, 1 timrom, 2 cyrvetic, 3 crystal; others 0).
 * The font is looked for where an include file would be. */
static object *eval_text(lang *L, ast *node) {
  static const char *const internal[] = {"povlogo.ttf", "timrom.ttf",
                                         "cyrvetic.ttf", "crystal.ttf"};
  const char *name;
  ast *kinds = node->kids->kids;
  if (kinds && kinds->kind == K_INTERNAL) {
    long k = value_to_long(expr_get_float(L, &node->v[0], node->vloc[0],
                                          "the number of an internal font"));
    name = internal[k >= 0 && k < 4 ? k : 0];
  } else {
    name = expr_get_string(L, &node->v[0], node->vloc[0], "the font's file")->s;
  }
  const vstring *str =
      expr_get_string(L, &node->v[1], node->vloc[1], "the text's string");
  double thickness =
      expr_get_float(L, &node->v[2], node->vloc[2], "the thickness of a text");
  vec3 offset =
      expr_get_vec3(L, &node->v[3], node->vloc[3], "the offset of a text");
  if (L->opt->no_file_access) {
    diag_error(node->loc, "reading font files is turned off");
    return NULL;
  }
  char *path = evtex_find_file(L, name);
  const char *base = strrchr(name, '/');
  if (!path && !strchr(base ? base : name, '.')) {
    /* as POV-Ray does, a name without an extension is also a .ttf */
    char *ttf = xmalloc(strlen(name) + 5);
    strcpy(ttf, name), strcat(ttf, ".ttf");
    path = evtex_find_file(L, ttf);
    free(ttf);
  }
  if (!path) {
    diag_error(node->loc,
               "cannot find the font file '%s' (looked in the scene's "
               "folder, the +L folders and scry's include folder)",
               name);
    /* POV-Ray's own fonts (timrom.ttf, cyrvetic.ttf...) are not scry's */
    char pov[512];
    snprintf(pov, sizeof pov, "%s/%s", POVRAY_INCLUDE_DIR, name);
    if (!strchr(name, '/') && access(pov, R_OK) == 0)
      diag_note(node->loc,
                "POV-Ray's copy is in %s: add +L%s to read it from there",
                POVRAY_INCLUDE_DIR, POVRAY_INCLUDE_DIR);
    return NULL;
  }
  char err[512];
  ttf_font *f = ttf_load(path, err, sizeof err);
  free(path);
  if (!f) {
    diag_error(node->loc, "%s", err);
    return NULL;
  }
  uint32_t *codes = xmalloc((str->len ? str->len : 1) * sizeof *codes);
  uint32_t n = decode_text(str, codes);
  object *o = text_new(L->mem, f, codes, n, thickness, offset, err, sizeof err);
  if (!o) diag_error(node->loc, "font '%s': %s", name, err);
  free(codes);
  ttf_free(f);
  return o;
}

static object *eval_shape(lang *L, ast *node) {
  switch (node->kind) {
  case K_SPHERE: {
    vec3 c =
        expr_get_vec3(L, &node->v[0], node->vloc[0], "the centre of a sphere");
    double r =
        expr_get_float(L, &node->v[1], node->vloc[1], "the radius of a sphere");
    if (r < 0) {
      /* POV-Ray draws such a sphere or not depending on its bounding */
      diag_warning(node->vloc[1], "negative sphere radius; using %g", -r);
      r = -r;
    }
    return sphere_new(L->mem, c, r);
  }
  case K_PLANE: {
    vec3 n =
        expr_get_vec3(L, &node->v[0], node->vloc[0], "the normal of a plane");
    double d = expr_get_float(L, &node->v[1], node->vloc[1],
                              "the distance of a plane");
    if (v3_len(n) < ZERO_LENGTH) {
      diag_error(node->vloc[0],
                 "the normal of a plane cannot be the zero vector");
      n = v3(0, 1, 0);
    }
    return plane_new(L->mem, n, d);
  }
  case K_BOX: {
    vec3 a = expr_get_vec3(L, &node->v[0], node->vloc[0], "a corner of a box");
    vec3 b = expr_get_vec3(L, &node->v[1], node->vloc[1], "a corner of a box");
    return box_new(L->mem, a, b);
  }
  case K_CYLINDER:
  case K_CONE: return eval_cone(L, node);
  case K_DISC: {
    vec3 c =
        expr_get_vec3(L, &node->v[0], node->vloc[0], "the centre of a disc");
    vec3 n =
        expr_get_vec3(L, &node->v[1], node->vloc[1], "the normal of a disc");
    double r =
        expr_get_float(L, &node->v[2], node->vloc[2], "the radius of a disc");
    double hole = node->n > 3 ? expr_get_float(L, &node->v[3], node->vloc[3],
                                               "the hole radius of a disc")
                              : 0;
    if (v3_len(n) < ZERO_LENGTH) {
      diag_error(node->vloc[1],
                 "the normal of a disc cannot be the zero vector");
      n = v3(0, 1, 0);
    }
    return disc_new(L->mem, c, n, r, hole);
  }
  case K_QUADRIC: {
    double c[10];
    for (int i = 0; i < 3; i++) {
      vec3 v =
          expr_get_vec3(L, &node->v[i], node->vloc[i], "quadric coefficients");
      c[i * 3] = v.x, c[i * 3 + 1] = v.y, c[i * 3 + 2] = v.z;
    }
    c[9] =
        expr_get_float(L, &node->v[3], node->vloc[3], "the quadric's constant");
    return quadric_new(L->mem, c);
  }
  case K_TORUS: return eval_torus(L, node);
  case K_OVUS: return eval_ovus(L, node);
  case K_SUPERELLIPSOID: return eval_superellipsoid(L, node);
  case K_CUBIC:
  case K_QUARTIC:
  case K_POLY: return eval_poly(L, node);
  case K_TRIANGLE:
  case K_SMOOTH_TRIANGLE: return eval_triangle(L, node);
  case K_POLYGON: return eval_polygon(L, node);
  case K_PRISM: return eval_prism(L, node);
  case K_LATHE: return eval_lathe(L, node);
  case K_SOR: return eval_sor(L, node);
  case K_TEXT: return eval_text(L, node);
  /* built while they were read (lang/eval_mesh.c) */
  case K_MESH:
  case K_MESH2: return mesh_own_mods(L, node);
  }
  return NULL;
}

/* union | merge | intersection | difference { OBJECTS... MODIFIERS... }:
 * children come first (the grammar guarantees it).  A difference is an
 * intersection with every child after the first inverted, as in POV-Ray. */
/* Gives every object under o the lights of a light group: the group's
 * own (its direct children), plus those of groups it is inside. */
static void give_group(lang *L, object *o, const light_group *g) {
  if (object_light(o)) return;
  const light_group *have = o->more ? o->more->group : NULL;
  const light_group *mine = g;
  if (have) {
    /* an inner group keeps its own lights and global_lights setting and
       gains the outer group's lights */
    light_group *m = ARENA_NEW(L->mem, light_group);
    m->n_lights = have->n_lights + g->n_lights;
    m->lights = ARENA_ARRAY(L->mem, light *, m->n_lights);
    memcpy(m->lights, have->lights, have->n_lights * sizeof *m->lights);
    memcpy(m->lights + have->n_lights, g->lights,
           g->n_lights * sizeof *m->lights);
    m->global_lights = have->global_lights;
    mine = m;
  }
  object_more_of(L->mem, o)->group = mine;
  for (uint32_t i = 0; i < o->n_kids; i++) give_group(L, o->kids[i], g);
}

/* light_group { OBJECTS LIGHTS [global_lights] }: a union whose lights
 * light only its own objects (POV-Ray's Promote_Local_Lights). */
static void promote_group_lights(lang *L, object *o, bool global_lights) {
  light_group *g = ARENA_NEW(L->mem, light_group);
  g->global_lights = global_lights;
  for (uint32_t i = 0; i < o->n_kids; i++)
    if (object_light(o->kids[i])) g->n_lights++;
  if (!g->n_lights) {
    diag_warning(o->loc, "this light_group has no light_source");
    return;
  }
  g->lights = ARENA_ARRAY(L->mem, light *, g->n_lights);
  g->n_lights = 0;
  for (uint32_t i = 0; i < o->n_kids; i++) {
    light *l = object_light(o->kids[i]);
    if (!l) continue;
    l->group = g;
    g->lights[g->n_lights++] = l;
  }
  for (uint32_t i = 0; i < o->n_kids; i++) give_group(L, o->kids[i], g);
}

static object *eval_csg(lang *L, ast *node, ast **mods) {
  const shape_ops *ops = node->kind == K_UNION || node->kind == K_LIGHT_GROUP
                             ? &union_ops
                         : node->kind == K_MERGE ? &merge_ops
                                                 : &intersection_ops;
  object *o = csg_new(L->mem, ops);
  ast *it = node->kids;
  for (; it && is_object_node(it); it = it->next) {
    object *k = eval_object(L, it);
    if (!k) continue;
    if (node->kind == K_DIFFERENCE && o->n_kids > 0) k->flags ^= OBJ_INVERSE;
    csg_add(L->mem, o, k);
  }
  if (o->n_kids == 0 && node->kind != K_UNION && node->kind != K_LIGHT_GROUP)
    diag_warning(node->loc, "%s with no objects is empty",
                 lex_keyword_name(node->kind));
  *mods = it;
  return o;
}

/* clipped_by { OBJECTS } / bounded_by { OBJECTS }, or either naming the
 * other: `clipped_by { bounded_by }` clips by the bounding objects. */
static void eval_clip_or_bound(lang *L, object *o, ast *it) {
  bool clip = it->kind == K_CLIPPED_BY;
  object **list = NULL;
  uint32_t n = 0;
  if (it->kids &&
      (it->kids->kind == K_BOUNDED_BY || it->kids->kind == K_CLIPPED_BY)) {
    bool from_clip = it->kids->kind == K_CLIPPED_BY;
    list = !o->more ? NULL : from_clip ? o->more->clip : o->more->bound;
    n = from_clip ? object_n_clip(o) : object_n_bound(o);
    if (!n)
      diag_error(
          it->loc, "%s refers to %s, which this object does not have yet",
          lex_keyword_name(it->kind), from_clip ? "clipped_by" : "bounded_by");
  } else {
    for (ast *k = it->kids; k; k = k->next) n++;
    list = ARENA_ARRAY(L->mem, object *, n ? n : 1);
    n = 0;
    for (ast *k = it->kids; k; k = k->next) {
      object *ob = eval_object(L, k);
      if (ob && ob->ops) list[n++] = ob;
    }
  }
  object_more_of(L->mem, o);
  if (clip) {
    o->more->clip = list;
    o->more->n_clip = n;
  } else {
    o->more->bound = list;
    o->more->n_bound = n;
  }
}

static void set_flag(lang *L, object *o, ast *it, uint32_t flag) {
  if (expr_truth(item_float(L, it)))
    o->flags |= flag;
  else
    o->flags &= ~flag;
}

static object *eval_object(lang *L, ast *node) {
  object *o = NULL;
  ast *mods = node->kids;
  switch (node->kind) {
  case AST_EVALUATED: return node->v[0].u.obj; /* evaluated once, by eval_kid */
  case K_LIGHT_SOURCE:
    o = eval_light(L, node);
    return o ? keep_object(L, o) : NULL;
  case K_UNION:
  case K_MERGE:
  case K_INTERSECTION:
  case K_LIGHT_GROUP:
  case K_DIFFERENCE: o = eval_csg(L, node, &mods); break;
  case K_OBJECT:
    if (node->n == 1) {
      o = object_copy(L->mem, node->v[0].u.obj);
    } else {
      o = eval_object(L, node->kids);
      mods = node->kids->next;
    }
    break;
  default:
    o = eval_shape(L, node);
    /* the coefficients of poly, cubic and quartic come first */
    if (mods && mods->kind == AST_LIST) mods = mods->next;
    break;
  }
  if (!o) return NULL;
  if (node->kind != K_OBJECT) o->loc = node->loc;
  bool global_lights = false;
  for (ast *it = mods; it; it = it->next) {
    if (it->kind == K_GLOBAL_LIGHTS && node->kind == K_LIGHT_GROUP)
      global_lights = expr_truth(item_float(L, it));
    else if (object_light(o))
      eval_light_item(L, o, it);
    else
      eval_object_mod(L, o, it);
  }
  if (node->kind == K_LIGHT_GROUP) promote_group_lights(L, o, global_lights);
  if (!o->tex && o->more && o->more->interior_tex) {
    /* as POV-Ray: an #default texture does not count */
    srcloc at = node->loc;
    for (ast *it = mods; it; it = it->next)
      if (it->kind == K_INTERIOR_TEXTURE || it->kind == K_MATERIAL)
        at = it->loc;
    diag_error(at, "an interior_texture needs a texture of the object's own "
                   "(its outside), as in POV-Ray");
    return NULL;
  }
  return keep_object(L, o);
}

ast *eval_kid(lang *L, arena_mark mark, ast *node) {
  if (!node || L->opt->dump_ast) return node;
  srcloc at = node->loc;
  object *o = eval_object(L, node);
  /* the object holds nothing of the AST arena (eval_statement releases
     it the same way after a whole statement) */
  arena_release(&L->ast_mem, mark);
  if (!o) return NULL;
  value v = {.kind = VAL_OBJECT};
  v.u.obj = o;
  return ast_new(L, AST_EVALUATED, at, 1, &v, &at);
}

value eval_object_value(lang *L, ast *node) {
  value v = {.kind = VAL_OBJECT};
  v.u.obj = eval_object(L, node);
  if (!v.u.obj) v.kind = VAL_NONE;
  return v;
}

/* ---- Camera ---------------------------------------------------------- */

/* POV-Ray applies the camera's items in a fixed order whatever order they
 * are written in (POVRAY-PARITY.md, camera): right, direction, angle, up,
 * sky, location, look_at, then the transformations in their order. */
typedef struct camera_items {
  bool kind_set, right, direction, angle, up, sky, location, look_at;
  bool focal_point;
  camera_kind kind;
  vec3 v_right, v_direction, v_up, v_sky, v_location, v_look_at;
  vec3 v_focal_point;
  double v_angle, v_angle2;
  bool angle2;
} camera_items;

/* sky and the view direction this close to parallel leave no right
 * vector to aim by (their cross product vanishes). */
#define PARALLEL_SKY 1e-10
/* An orthographic camera at its look_at point, or with no direction,
 * has no view to scale its right and up to: they are kept. */
#define ORTHO_MIN_LENGTH 1e-10

static void look_at(camera *c, vec3 sky, vec3 at, srcloc where) {
  double ld = v3_len(c->direction), lu = v3_len(c->up), lr = v3_len(c->right);
  /* handedness of the (up, direction, right) frame, kept through look_at;
     a degenerate frame (up along direction, as with `up z`) gives -1:
     POV-Ray's test is "> 0" */
  double h = v3_dot(v3_cross(c->up, c->direction), c->right) > 0 ? 1 : -1;
  vec3 to = v3_sub(at, c->location);
  if (v3_len(to) < ZERO_LENGTH) {
    diag_error(where, "the camera's location and look_at are the same point");
    return;
  }
  vec3 d = v3_norm(to);
  c->direction = v3_scale(d, ld);
  vec3 r = v3_cross(sky, c->direction);
  if (v3_len(r) < PARALLEL_SKY * ld) {
    /* POV-Ray keeps the right vector it has and says so */
    diag_warning(where, "the camera looks along its sky vector; using the "
                        "right vector it already has");
    r = c->right;
    h = 1;
  }
  c->right = v3_scale(v3_norm(r), lr * h);
  c->up = v3_scale(v3_cross(d, v3_norm(c->right)), lu * h);
}

static void apply_camera_items(lang *L, camera *c, const camera_items *ci,
                               ast *node, vec3 *sky) {
  /* the length POV-Ray takes as the focal distance when none is given:
     1, or the direction's length after angle or look_at */
  double direction_length = 1;
  if (ci->kind_set) c->kind = ci->kind;
  if (ci->right) c->right = ci->v_right;
  if (ci->direction) c->direction = ci->v_direction;
  if (ci->angle) {
    bool flat = c->kind == CAMERA_PERSPECTIVE || c->kind == CAMERA_ORTHOGRAPHIC;
    if (ci->v_angle < 0) {
      diag_error(node->loc, "a camera's angle cannot be negative");
    } else if (c->kind == CAMERA_SPHERICAL) {
      c->h_angle = ci->v_angle;
      c->v_angle = ci->angle2 ? ci->v_angle2 : ci->v_angle / 2;
    } else if (flat && ci->v_angle >= 180) {
      diag_error(node->loc, "a %s camera's angle must be below 180 degrees",
                 c->kind == CAMERA_PERSPECTIVE ? "perspective"
                                               : "orthographic");
    } else {
      c->angle = ci->v_angle;
      if (flat && ci->v_angle > 0) {
        direction_length = v3_len(c->right) / (2 * tan(ci->v_angle * DEG / 2));
        c->direction = v3_scale(v3_norm(c->direction), direction_length);
      }
    }
  }
  if (ci->up) c->up = ci->v_up;
  if (ci->sky) *sky = ci->v_sky;
  if (ci->location) c->location = ci->v_location;
  if (ci->look_at) {
    direction_length = v3_len(c->direction);
    look_at(c, *sky, ci->v_look_at, node->loc);
    c->look_at = ci->v_look_at;
  }
  /* orthographic without up and right, or with angle: the view of a
   * perspective camera at the look_at plane */
  if (c->kind == CAMERA_ORTHOGRAPHIC && (!(ci->up || ci->right) || ci->angle)) {
    /* POV-Ray measures to the last look_at (<0, 0, 1> if none was given) */
    double dist = v3_len(v3_sub(c->look_at, c->location));
    double dlen = v3_len(c->direction);
    if (dist > ORTHO_MIN_LENGTH && dlen > ORTHO_MIN_LENGTH) {
      c->right = v3_scale(c->right, dist / dlen);
      c->up = v3_scale(c->up, dist / dlen);
    }
  }
  if (ci->focal_point)
    c->focal_distance = v3_len(v3_sub(ci->v_focal_point, c->location));
  if (c->focal_distance < 0) c->focal_distance = direction_length;
  if (c->focal_distance == 0) c->focal_distance = 1;
  (void)L;
}

/* camera { TYPE ... }: POV-Ray wants the type before anything else. */
static bool camera_type_item(lang *L, ast *it, camera_items *ci, bool late) {
  camera_kind k;
  switch (it->kind) {
  case K_PERSPECTIVE: k = CAMERA_PERSPECTIVE; break;
  case K_ORTHOGRAPHIC: k = CAMERA_ORTHOGRAPHIC; break;
  case K_FISHEYE: k = CAMERA_FISHEYE; break;
  case K_ULTRA_WIDE_ANGLE: k = CAMERA_ULTRA_WIDE_ANGLE; break;
  case K_OMNIMAX: k = CAMERA_OMNIMAX; break;
  case K_PANORAMIC: k = CAMERA_PANORAMIC; break;
  case K_SPHERICAL: k = CAMERA_SPHERICAL; break;
  case K_CYLINDER: {
    double n = item_float(L, it);
    if (n != 1 && n != 2 && n != 3 && n != 4) {
      diag_error(it->vloc[0],
                 "a cylinder camera is of type 1, 2, 3 or 4, "
                 "not %g",
                 n);
      return true;
    }
    k = (camera_kind)(CAMERA_CYLINDER_1 + (int)n - 1);
    break;
  }
  default: return false;
  }
  if (late)
    diag_error(it->loc, "the camera's type must come before its other items");
  ci->kind_set = true;
  ci->kind = k;
  return true;
}

/* Is this item the identifier a block copies (camera { C ... })?  An
 * AST_IDENT may also be `transform T`, which is a transformation. */
static bool base_ident(const ast *it, value_kind k) {
  return it->kind == AST_IDENT && it->v[0].kind == k;
}

static const camera *eval_camera(lang *L, ast *node) {
  camera *c = ARENA_NEW(L->mem, camera);
  camera_default(c);
  camera_items ci;
  memset(&ci, 0, sizeof ci);
  vec3 sky = v3(0, 1, 0);
  bool late = false; /* an item other than the type came already */
  for (ast *it = node->kids; it; it = it->next) {
    if (camera_type_item(L, it, &ci, late)) continue;
    if (!base_ident(it, VAL_CAMERA)) late = true;
    switch (it->kind) {
    case AST_IDENT:
      if (!base_ident(it, VAL_CAMERA)) break; /* transform T: below */
      *c = *it->v[0].u.cam;
      sky = c->sky;
      break;
    case K_APERTURE: c->aperture = item_float(L, it); break;
    case K_BLUR_SAMPLES: {
      /* blur_samples [MIN,] MAX */
      double a = item_float(L, it);
      double b = it->n > 1
                     ? expr_get_float(L, &it->v[1], it->vloc[1], "blur_samples")
                     : 0;
      if (a <= 0 || (it->n > 1 && b < a)) {
        diag_error(it->vloc[0], "blur_samples must be at least 1 (and the "
                                "minimum no more than the maximum)");
        break;
      }
      c->blur_samples_min = it->n > 1 ? value_to_int(a) : 0;
      c->blur_samples = value_to_int(it->n > 1 ? b : a);
      break;
    }
    case K_FOCAL_POINT:
      ci.focal_point = true;
      ci.v_focal_point =
          expr_get_vec3(L, &it->v[0], it->vloc[0], "focal_point");
      break;
    case K_CONFIDENCE: {
      double k = item_float(L, it);
      if (k > 0 && k < 1)
        c->confidence = k;
      else
        diag_warning(it->vloc[0], "confidence must be between 0 and 1; the "
                                  "default 0.9 stays");
      break;
    }
    case K_VARIANCE: {
      double k = item_float(L, it);
      if (k >= 0 && k <= 1)
        c->variance = k;
      else
        diag_warning(it->vloc[0], "variance must be between 0 and 1; the "
                                  "default stays");
      break;
    }
#define VEC_ITEM(tok, field, name)                                             \
  case tok:                                                                    \
    ci.field = true;                                                           \
    ci.v_##field = expr_get_vec3(L, &it->v[0], it->vloc[0], name);             \
    break;
      VEC_ITEM(K_LOCATION, location, "location")
      VEC_ITEM(K_LOOK_AT, look_at, "look_at")
      VEC_ITEM(K_DIRECTION, direction, "direction")
      VEC_ITEM(K_UP, up, "up")
      VEC_ITEM(K_RIGHT, right, "right")
      VEC_ITEM(K_SKY, sky, "sky")
#undef VEC_ITEM
    case K_ANGLE:
      ci.angle = true, ci.v_angle = item_float(L, it);
      ci.angle2 = it->n > 1;
      if (ci.angle2)
        ci.v_angle2 = expr_get_float(L, &it->v[1], it->vloc[1], "angle");
      break;
    default: break;
    }
  }
  apply_camera_items(L, c, &ci, node, &sky);
  c->sky = sky;
  for (ast *it = node->kids; it; it = it->next) {
    xform t;
    if (base_ident(it, VAL_CAMERA)) continue;
    if (!eval_xform_item(L, it, &t)) continue;
    c->location = xform_point(&t, c->location);
    c->direction = xform_dir(&t, c->direction);
    c->up = xform_dir(&t, c->up);
    c->right = xform_dir(&t, c->right);
  }
  return c;
}

value eval_camera_value(lang *L, ast *node) {
  value v = {.kind = VAL_CAMERA};
  v.u.cam = eval_camera(L, node);
  return v;
}

/* ---- Global settings ------------------------------------------------- */

static void eval_global_settings(lang *L, ast *node) {
  scene *s = L->scene;
  for (ast *it = node->kids; it; it = it->next) {
    switch (it->kind) {
    case K_ASSUMED_GAMMA: {
      double g = item_float(L, it);
      if (g <= 0)
        diag_error(it->vloc[0], "assumed_gamma must be greater than 0");
      else
        s->assumed_gamma = g;
      break;
    }
    case K_SRGB:
      diag_warning(it->loc, "assumed_gamma srgb is treated as 2.2");
      s->assumed_gamma = 2.2;
      break;
    case K_MAX_TRACE_LEVEL: {
      /* POV-Ray takes anything below 1 as 1 */
      double m = item_float(L, it);
      if (m > SCENE_MAX_TRACE_LEVEL_LIMIT)
        diag_error(it->vloc[0], "max_trace_level must be in 1..%d",
                   SCENE_MAX_TRACE_LEVEL_LIMIT);
      else
        s->max_trace_level = !(m >= 1) ? 1 : value_to_int(m);
      break;
    }
    case K_ADC_BAILOUT: s->adc_bailout = item_float(L, it); break;
    case K_AMBIENT_LIGHT:
      s->ambient_light = colour_rgb(L, it, "ambient_light");
      break;
    case K_IRID_WAVELENGTH:
      s->irid_wavelength = colour_rgb(L, it, "irid_wavelength");
      break;
    case K_NOISE_GENERATOR: {
      double g = item_float(L, it);
      if (!(g >= 1 && g <= 3))
        diag_error(it->vloc[0], "noise_generator must be 1, 2 or 3");
      else
        s->noise_generator = value_to_int(g);
      break;
    }
    case K_NUMBER_OF_WAVES: {
      double n = item_float(L, it);
      if (!(n >= 1 && n <= NOISE_WAVES_MAX))
        diag_error(it->vloc[0], "number_of_waves must be in 1..%d",
                   NOISE_WAVES_MAX);
      else
        s->number_of_waves = value_to_int(n);
      break;
    }
    case K_RADIOSITY: not_rendered(L, it->loc, true, "radiosity"); break;
    case K_PHOTONS: not_rendered(L, it->loc, true, "photons"); break;
    case K_SUBSURFACE:
      not_rendered(L, it->loc, true, "subsurface light transport");
      break;
    default: break; /* accepted, no effect on a Whitted render */
    }
  }
}

/* ---- Arrays ---------------------------------------------------------- */

/* Arrays larger than this are refused: a typo in a size should not take
 * all the memory there is. */
#define ARRAY_MAX_ELEMENTS 100000000u

/* Fills elements [*at, ...) of a from an initializer list for dimension
 * d; reports a list of the wrong length. */
static bool fill_array(lang *L, varray *a, int d, const ast *list, size_t *at) {
  uint32_t count = 0;
  for (const ast *it = list->kids; it; it = it->next) count++;
  if (count != a->dims[d]) {
    diag_error(list->loc,
               "this list has %u item%s but the array's dimension %d "
               "has %u",
               count, count == 1 ? "" : "s", d + 1, a->dims[d]);
    return false;
  }
  for (const ast *it = list->kids; it; it = it->next) {
    bool nested = it->kind == AST_LIST;
    if (nested != (d + 1 < a->ndims)) {
      diag_error(it->loc, nested ? "a value is expected here, not a { } list"
                                 : "a { } list is expected here, one for each "
                                   "dimension");
      return false;
    }
    if (nested) {
      if (!fill_array(L, a, d + 1, it, at)) return false;
    } else {
      if (*at > 0 && !value_same_kind(&a->elem[0], &it->v[0])) {
        diag_error(it->loc,
                   "an array holds one kind of value: this %s "
                   "cannot join its %ss",
                   value_kind_name((value_kind)it->v[0].kind),
                   value_kind_name((value_kind)a->elem[0].kind));
        return false;
      }
      a->elem[(*at)++] = value_plain(it->v[0]);
    }
  }
  return true;
}

value eval_copy_array(lang *L, value v) {
  if (v.kind != VAL_ARRAY) return v;
  const varray *a = v.u.arr;
  varray *c = arena_dup(L->mem, a, sizeof *a);
  c->elem = arena_alloc(L->mem, a->n * sizeof *c->elem);
  for (size_t i = 0; i < a->n; i++) c->elem[i] = eval_copy_array(L, a->elem[i]);
  v.u.arr = c;
  return v;
}

value eval_array(lang *L, srcloc at, ast_list dims, ast *init) {
  value v = {.kind = VAL_NONE};
  varray *a = ARENA_NEW(L->mem, varray);
  size_t n = 1;
  for (ast *d = dims.head; d; d = d->next) {
    if (a->ndims == ARRAY_MAX_DIMS) {
      diag_error(d->loc, "an array has at most %d dimensions", ARRAY_MAX_DIMS);
      return v;
    }
    double size = expr_get_float(L, &d->v[0], d->vloc[0], "an array size");
    double limit = L->opt->max_array_elements
                       ? (double)L->opt->max_array_elements
                       : ARRAY_MAX_ELEMENTS;
    if (!(size >= 1) || size * (double)n > limit) {
      diag_error(d->vloc[0],
                 "an array size must be between 1 and %g elements "
                 "in all, not %g",
                 limit, size);
      return v;
    }
    a->dims[a->ndims++] = (uint32_t)size;
    n *= (uint32_t)size;
  }
  a->n = n;
  a->elem = arena_zalloc(L->mem, n * sizeof *a->elem);
  size_t filled = 0;
  if (init && !fill_array(L, a, 0, init, &filled)) return v;
  (void)at;
  v.kind = VAL_ARRAY;
  v.u.arr = a;
  return v;
}

value eval_dimension_size(lang *L, value array, value dim, srcloc at) {
  double d = expr_get_float(L, &dim, at, "the dimension");
  const varray *a = array.u.arr;
  int i = value_to_int(d);
  if (i < 1 || i > a->ndims) {
    /* POV-Ray answers 0 */
    diag_warning(at, "dimension_size: the array has %d dimension%s, not %g: 0",
                 a->ndims, a->ndims == 1 ? "" : "s", d);
    return value_float(0);
  }
  return value_float(a->dims[i - 1]);
}

/* ---- Object queries -------------------------------------------------- */

/* POV-Ray's extent of an unbounded object (BOUND_HUGE / 2). */
#define UNBOUNDED_EXTENT 1e10
/* trace() starts its ray here, as POV-Ray's does, so that a surface at the
 * start point is not found. */
#define TRACE_MIN_DEPTH 1e-4
#define TRACE_MAX_DEPTH 1e7

value eval_inside(lang *L, value obj, value p, srcloc at) {
  vec3 q = expr_get_vec3(L, &p, at, "the point");
  const object *o = obj.u.obj;
  if (!o->ops) return value_float(0);
  return value_float(object_inside(o, q));
}

value eval_extent(lang *L, value obj, bool max, srcloc at) {
  (void)L, (void)at;
  bbox b;
  double e = max ? UNBOUNDED_EXTENT : -UNBOUNDED_EXTENT;
  if (!obj.u.obj->ops || !object_bounds(obj.u.obj, &b))
    return value_vec3(v3(e, e, e));
  return value_vec3(max ? b.hi : b.lo);
}

value eval_trace(lang *L, value obj, value from, value dir,
                 const uint32_t *normal_sym, srcloc at) {
  vec3 o = expr_get_vec3(L, &from, at, "trace()'s start");
  vec3 d = expr_get_vec3(L, &dir, at, "trace()'s direction");
  vec3 point = v3(0, 0, 0), normal = v3(0, 0, 0);
  const object *ob = obj.u.obj;
  hit h;
  ray r = {o, v3_norm(d)};
  if (ob->ops && v3_len(d) > 0 &&
      object_intersect(ob, &r, TRACE_MIN_DEPTH, TRACE_MAX_DEPTH, &h)) {
    point = v3_madd(r.o, r.d, h.t);
    normal = object_normal(h.obj, point, &h); /* outward, as POV-Ray's */
  }
  if (normal_sym) sym_declare(*normal_sym, value_vec3(normal), at);
  return value_vec3(point);
}

value eval_input_file_name(lang *L) {
  srcfile *f = srcfile_get(L->src.n_frames ? L->src.frames[0].file->id : 0);
  const char *name = f ? f->name : "";
  return value_string(L, name, strlen(name));
}

/* ---- Defaults -------------------------------------------------------- */

void eval_default(lang *L, ast *node) {
  switch (node->kind) {
  case K_TEXTURE: {
    texture *t = eval_texture(L, node);
    if (t->kind != TEXTURE_PLAIN) {
      diag_error(node->loc, "a default texture must be a plain texture");
      break;
    }
    L->default_pigment = keep_pigment(L, t->pigment);
    L->default_finish = (finish *)keep_finish(L, t->finish);
    evtex_set_default_normal(L, t->normal);
    break;
  }
  case K_PIGMENT:
    L->default_pigment =
        keep_pigment(L, eval_pigment(L, node, L->default_pigment));
    break;
  case K_FINISH:
    L->default_finish =
        (finish *)keep_finish(L, eval_finish(L, node, L->default_finish));
    break;
  case K_NORMAL: evtex_default_normal(L, node); break;
  }
  L->default_texture = NULL;
}

/* The texture of shapes that reach the scene with none: the #default in
 * effect at that moment (not when they were declared). */
static texture *leaf_default_texture(lang *L) {
  if (!L->default_texture) L->default_texture = keep_texture(L, texture_new(L));
  return L->default_texture;
}

/* ---- Statements ------------------------------------------------------ */

/* fog { ... }: POV-Ray's defaults are a constant fog of distance 0 (no
 * fog at all until a distance is given), black, up along y. */
static fog *build_fog(lang *L, ast *node) {
  fog *f = ARENA_NEW(L->mem, fog);
  f->kind = FOG_CONSTANT;
  f->up = v3(0, 1, 0);
  f->turb_depth = 0.5;
  f->octaves = 6;
  f->omega = 0.5;
  f->lambda = 2;
  for (ast *it = node->kids; it; it = it->next) {
    xform t;
    switch (it->kind) {
    case AST_IDENT: /* fog { F ... }: a copy of F, changed by the items */
      if (base_ident(it, VAL_FOG)) {
        *f = *it->v[0].u.fog;
        f->next = NULL;
      } else if (eval_xform_item(L, it, &t)) { /* transform T */
        f->up = xform_dir(&t, f->up);
      }
      break;
    case K_FOG_TYPE: {
      double k = item_float(L, it);
      if (k == 1 || k == 2)
        f->kind = (fog_kind)(int)k;
      else
        diag_warning(it->vloc[0],
                     "fog_type is 1 (constant) or 2 (ground), "
                     "not %g",
                     k);
      break;
    }
    case K_DISTANCE: f->distance = item_float(L, it); break;
    case K_COLOR:
      f->colour = expr_get_colour(L, &it->v[0], it->vloc[0], "the fog's color");
      break;
    case K_FOG_OFFSET: f->offset = item_float(L, it); break;
    case K_FOG_ALT: f->alt = item_float(L, it); break;
    case K_UP: f->up = expr_get_vec3(L, &it->v[0], it->vloc[0], "up"); break;
    /* any of turbulence, octaves, omega, lambda makes the fog turbulent,
       as in POV-Ray (the amount is then 0 unless given) */
    case K_TURBULENCE:
      f->turbulent = true;
      f->turbulence = expr_get_vec3(L, &it->v[0], it->vloc[0], "turbulence");
      break;
    case K_TURB_DEPTH: f->turb_depth = item_float(L, it); break;
    case K_OMEGA:
      f->turbulent = true;
      f->omega = item_float(L, it);
      break;
    case K_LAMBDA:
      f->turbulent = true;
      f->lambda = item_float(L, it);
      break;
    case K_OCTAVES: {
      f->turbulent = true;
      double n = item_float(L, it);
      f->octaves = n < 1 ? 1 : n > 10 ? 10 : (int)n;
      break;
    }
    default:
      if (eval_xform_item(L, it, &t))
        f->up = xform_dir(&t, f->up);
      else
        misplaced(it, "a fog");
      break;
    }
  }
  if (v3_len(f->up) > 0) f->up = v3_norm(f->up);
  return f;
}

value eval_fog_value(lang *L, ast *node) {
  value v = {.kind = VAL_FOG};
  v.u.fog = build_fog(L, node);
  return v;
}

static void eval_fog(lang *L, ast *node) {
  fog *f = build_fog(L, node);
  /* the order of fogs changes nothing: keep them as given */
  fog **tail = &L->scene->fogs;
  while (*tail) tail = &(*tail)->next;
  *tail = f;
}

/* sky_sphere { [SKY_SPHERE_ID] pigment { } ... [emission C]
 * [TRANSFORMATIONS] }: the base's layers come first, then the new ones;
 * new transformations follow the base's.  NULL after an error. */
static sky_sphere *build_sky_sphere(lang *L, ast *node) {
  sky_sphere *sk = ARENA_NEW(L->mem, sky_sphere);
  sk->emission = rgb_grey(1);
  const sky_sphere *base = NULL;
  uint32_t n = 0;
  for (ast *it = node->kids; it; it = it->next) {
    n += it->kind == K_PIGMENT;
    if (base_ident(it, VAL_SKY_SPHERE)) base = it->v[0].u.sky;
  }
  if (base) {
    n += base->n_layers;
    sk->emission = base->emission;
    if (base->trans) {
      sk->trans = ARENA_NEW(L->mem, xform);
      *sk->trans = *base->trans;
    }
  }
  if (n == 0) {
    diag_error(node->loc, "a sky_sphere needs at least one pigment");
    return NULL;
  }
  sk->layers = ARENA_ARRAY(L->mem, const pigment *, n);
  if (base)
    for (uint32_t i = 0; i < base->n_layers; i++)
      sk->layers[sk->n_layers++] = base->layers[i];
  for (ast *it = node->kids; it; it = it->next) {
    xform t;
    if (base_ident(it, VAL_SKY_SPHERE)) {
      continue;
    } else if (it->kind == K_PIGMENT) {
      sk->layers[sk->n_layers++] =
          keep_pigment(L, eval_pigment(L, it, &pigment_default));
    } else if (it->kind == K_EMISSION) {
      sk->emission = colour_rgb(L, it, "emission");
    } else if (eval_xform_item(L, it, &t)) {
      if (!sk->trans) {
        sk->trans = ARENA_NEW(L->mem, xform);
        xform_identity(sk->trans);
      }
      xform_then(sk->trans, &t);
    } else {
      misplaced(it, "a sky_sphere");
    }
  }
  return sk;
}

value eval_sky_sphere_value(lang *L, ast *node) {
  value v = {.kind = VAL_SKY_SPHERE};
  v.u.sky = build_sky_sphere(L, node);
  if (!v.u.sky) v.kind = VAL_NONE;
  return v;
}

static void eval_sky_sphere(lang *L, ast *node) {
  sky_sphere *sk = build_sky_sphere(L, node);
  if (sk) L->scene->sky = sk;
}

void eval_statement(lang *L, ast *node) {
  if (L->opt->dump_ast)
    ast_dump(L->opt->dump_out ? L->opt->dump_out : stdout, node, 0);
  switch (node->kind) {
  case K_CAMERA: L->scene->cam = *eval_camera(L, node); break;
  case K_GLOBAL_SETTINGS: eval_global_settings(L, node); break;
  case K_BACKGROUND: {
    rgbft c = expr_get_colour(L, &node->v[0], node->vloc[0], "the background");
    /* From #version 3.7 (in effect at the background), POV-Ray's
     * background lets through as much as its transmit says, and what is
     * behind it is black (an image without alpha): the colour times
     * 1 - transmit, for every ray that meets nothing.  Its filter does
     * nothing.  Without a #version, or an older one, transmit does
     * nothing either. */
    if (L->version_set && L->version >= 3.7) {
      c.r *= 1 - c.t, c.g *= 1 - c.t, c.b *= 1 - c.t;
      c.t = 0;
    }
    L->scene->background = c;
    break;
  }
  case K_FOG: eval_fog(L, node); break;
  case K_SKY_SPHERE: eval_sky_sphere(L, node); break;
  default: {
    object *o = eval_object(L, node);
    if (o) scene_add_object(L->scene, o, leaf_default_texture(L));
    break;
  }
  }
  arena_release(&L->ast_mem, L->ast_base);
}

/* ---- For evaltex.c -------------------------------------------------- */

bool eval_transform_item(lang *L, ast *it, xform *t) {
  return eval_xform_item(L, it, t);
}

void eval_misplaced(ast *item, const char *block) {
  misplaced(item, block);
}

const finish *eval_finish_block(lang *L, ast *node, const finish *base) {
  return eval_finish(L, node, base);
}

const interior *eval_interior_block(lang *L, ast *node, const interior *base) {
  return intern(L, eval_interior(L, node, base), sizeof(interior));
}

const pigment *eval_keep_pigment(lang *L, const pigment *p) {
  return keep_pigment(L, p);
}

texture *eval_keep_texture(lang *L, const texture *t) {
  return keep_texture(L, t);
}

void eval_finish_scene(lang *L) {
  scene *s = L->scene;
  s->version = L->version;
  s->version_set = L->version_set;
  /* POVRAY-PARITY.md, gamma table */
  if (s->assumed_gamma > 0) {
    s->gamma_on = true;
  } else if (L->version_set && L->version >= 3.7) {
    s->assumed_gamma = 1.0;
    s->gamma_on = true;
  } else {
    s->gamma_on = false;
  }
  evtex_finish_scene(L);
}

/* ---- Undeclared identifiers ------------------------------------------ */

/* Edit distance between two names, for "did you mean". */
static size_t edit_distance(const char *a, const char *b) {
  size_t n = strlen(a), m = strlen(b);
  if (n > 64 || m > 64) return 99;
  size_t row[65];
  for (size_t j = 0; j <= m; j++) row[j] = j;
  for (size_t i = 1; i <= n; i++) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= m; j++) {
      size_t up = row[j];
      size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      size_t best = diag + cost;
      if (row[j] + 1 < best) best = row[j] + 1;
      if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
      row[j] = best;
      diag = up;
    }
  }
  return row[m];
}

typedef struct nearest {
  const char *name;
  const char *best;
  size_t dist;
} nearest;

static void consider(void *ud, sym_id s) {
  nearest *n = ud;
  const char *cand = sym_name(s);
  size_t d = edit_distance(n->name, cand);
  if (d < n->dist) {
    n->dist = d;
    n->best = cand;
  }
}

void eval_undeclared(lang *L, srcloc at) {
  srcfile *f = srcfile_get(at.file);
  char name[128] = "?";
  if (f) {
    size_t n = lex_ident_len(f->text + at.off);
    if (n >= sizeof name) n = sizeof name - 1;
    memcpy(name, f->text + at.off, n);
    name[n] = '\0';
  }
  /* a suggestion must be closer than a third of the name's length, so
   * that short names are not "corrected" into unrelated ones */
  nearest best = {name, NULL, (strlen(name) + 1) / 3 + 1};
  sym_each_bound(consider, &best);
  if (best.best)
    diag_error(at, "undeclared identifier '%s'; did you mean '%s'?", name,
               best.best);
  else
    diag_error(at, "undeclared identifier '%s'", name);
  /* #declare V = <1, 2, 3> #debug vstr(3, V, ...): the directive runs
     while the value still waits for its ';' */
  if (f && L->declaring != SYM_NONE && L->nesting > L->declaring_nesting &&
      L->parses[L->nesting].start != START_ARG &&
      source_ident_at(at) == L->declaring)
    diag_note(L->declaring_at,
              "%s is being declared here, and its value has no ';' before "
              "the directive that uses it (POV-Ray needs ';' after a float, "
              "vector or color declaration)",
              name);
}
