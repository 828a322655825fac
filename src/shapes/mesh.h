/* mesh and mesh2: many triangles sharing vertices, with their own
 * bounding hierarchy.
 *
 * A mesh object is two parts: the mesh data (vertices, normals, uv
 * coordinates, the triangles as indices, the hierarchy over them), built
 * once and never changed afterwards, and the object's own small part (its
 * textures; its transform is the object's).  Copies of a mesh identifier
 * share the data, so a mesh instanced a thousand times is stored once;
 * only the transforms differ.
 *
 * Vertices and normals are stored in float, as POV-Ray stores them
 * (its MeshVector), indices in 32 bits; per-triangle normal, uv and
 * texture indices exist only when the mesh has them, and normals or uv
 * coordinates indexed like the vertices share the vertex indices. */
#ifndef SCRY_SHAPES_MESH_H
#define SCRY_SHAPES_MESH_H

#include <stdbool.h>
#include <stdint.h>

#include "accel/bvh.h"
#include "shapes/shape.h"

/* A triangle's normal or uv index that is not there: a flat triangle. */
#define MESH_NONE UINT32_MAX

typedef struct mesh_data {
  uint32_t n_tris, n_verts, n_normals, n_uv, n_tex;
  float (*v)[3];
  float (*n)[3];  /* unit normals; NULL when there are none */
  float (*uv)[2]; /* NULL when there are none */
  /* per triangle, in the hierarchy's leaf order: */
  uint32_t (*tri)[3];    /* vertex indices */
  uint32_t (*tri_n)[3];  /* normal indices ([0] MESH_NONE: flat); NULL:
                            all flat; may be tri itself */
  uint32_t (*tri_uv)[3]; /* uv indices ([0] MESH_NONE: none); NULL: none;
                            may be tri itself */
  int32_t (*tri_tex)[3]; /* texture indices ([0] < 0: the object's own;
                            [1] < 0: one texture); NULL: none */
  bvh_node *nodes;
  bvh4_node *wide; /* the same, four children a node (NULL: one leaf) */
  uint32_t n_nodes;
  bbox box;
  vec3 inside; /* unit; the direction of the inside test, when solid */
  bool solid;  /* inside_vector given: a closed solid for CSG */
} mesh_data;

/* The data being built.  The language front end fills the arrays, either
 * directly (mesh2: the counts are given first) or through the adding
 * functions below (mesh: triangle by triangle, with shared vertices found
 * by hashing), then mesh_finish makes the object. */
typedef struct mesh_build {
  float (*v)[3];
  uint32_t n_v, cap_v;
  float (*n)[3];
  uint32_t n_n, cap_n;
  float (*uv)[2];
  uint32_t n_uv, cap_uv;
  uint32_t (*f)[3]; /* faces: vertex indices */
  uint32_t n_f, cap_f;
  uint32_t (*fn)[3];      /* normal indices, parallel to f, or NULL */
  uint32_t (*fuv)[3];     /* uv indices, parallel to f, or NULL */
  int32_t (*ft)[3];       /* texture indices, parallel to f, or NULL */
  bool fn_is_f, fuv_is_f; /* normals / uv indexed like the vertices */
  texture **tex;
  uint32_t n_tex, cap_tex;
  vec3 inside;
  struct mesh_hash *vh, *nh, *uvh, *th; /* mesh: sharing tables */
} mesh_build;

mesh_build *mesh_build_new(void);
/* Frees the build and whatever it still holds (after mesh_finish, only
 * the build itself). */
void mesh_build_free(mesh_build *b);
/* Room for exactly n more items (mesh2's counts). */
void mesh_build_reserve(mesh_build *b, uint32_t vertices, uint32_t normals,
                        uint32_t uvs, uint32_t faces);
/* Room for at least this many more items of each list past its last
 * (mesh2's long lists fill the slots themselves, then count them in). */
void mesh_build_room(mesh_build *b, uint32_t vertices, uint32_t normals,
                     uint32_t uvs, uint32_t faces);
/* mesh2: the next item of a list, as given. */
void mesh_build_push_vertex(mesh_build *b, vec3 p);
void mesh_build_push_normal(mesh_build *b, vec3 n);
void mesh_build_push_uv(mesh_build *b, double u, double v);
void mesh_build_push_face(mesh_build *b, const uint32_t v[3]);
void mesh_build_push_texture(mesh_build *b, texture *t);
/* mesh: the index of a vertex, normal, uv or texture, shared when an equal
 * one was added before (POV-Ray's hashing: equal in float). */
uint32_t mesh_build_vertex(mesh_build *b, vec3 p);
uint32_t mesh_build_normal(mesh_build *b, vec3 n);
uint32_t mesh_build_uv(mesh_build *b, double u, double v);
uint32_t mesh_build_texture(mesh_build *b, texture *t);
/* mesh: a face from indices; n and uv may be NULL (flat, no uv) and tex
 * has -1 for absent textures. */
void mesh_build_face(mesh_build *b, const uint32_t v[3], const uint32_t *n,
                     const uint32_t *uv, const int32_t tex[3]);

/* Makes the mesh object: takes the arrays (the scene arena a frees them
 * with the scene), drops the degenerate triangles (zero area: POV-Ray
 * never hits them; *degenerate counts them) and builds the hierarchy.
 * inside_vector, if not ~0, makes the mesh a solid. */
object *mesh_finish(arena *a, mesh_build *b, uint32_t *degenerate);

/* hierarchy on|off (the object's own, not shared with copies): only
 * which hits CSG sees; the mesh keeps its hierarchy either way. */
void mesh_set_hierarchy(object *o, bool on);

/* The mesh data of a mesh object (tests, statistics). */
const mesh_data *mesh_data_of(const object *o);

#endif
