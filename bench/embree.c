/* Benchmark: primary-ray throughput of scry's mesh hierarchy against
 * Intel Embree's single-ray rtcIntersect1 on the same triangles.
 *
 * The triangles are bench/mesh2.sh's (a latitude-longitude sphere and a
 * torus, about TRIS of them, vertices in float as both store them), the
 * rays its camera's (location <0, 3, -7>, look_at <0, 0.3, 0>, 16:9,
 * angle 50), one through the centre of each pixel of W x H.  Each side
 * builds its hierarchy (timed), then traces every ray for the nearest
 * hit on 1 and on THREADS threads (each taking the next row not yet
 * taken, so that a thread slowed by other work takes fewer), REPS times
 * each (default 3, the two in turn), keeping the best.  Printed:
 * build time, rays per second, the ratio scry / Embree (the issue's
 * target: at least 0.5), and how far the two agree (rays hit, largest
 * difference in distance).
 *
 * Embree is a benchmark-only dependency: bench/embree.sh compiles this
 * file with -DHAVE_EMBREE when the library is there, and without it this
 * file measures scry alone and says so. */
#include <math.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "shapes/mesh.h"
#include "shapes/shape.h"
#include "util/arena.h"

#ifdef HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* ---- The triangles (as bench/mesh2.sh writes them) ------------------- */

typedef struct tris {
  float (*v)[3];
  uint32_t (*f)[3];
  uint32_t nv, nf;
} tris;

static tris make_tris(long want) {
  const double pi = 3.14159265358979;
  int m = (int)sqrt((double)want / 8);
  if (m < 2) m = 2;
  int nu = 2 * m, nv = m;
  tris t;
  t.nv = (uint32_t)(2 * nu * (nv + 1));
  t.nf = (uint32_t)(2 * 2 * nu * nv);
  t.v = xmalloc(t.nv * sizeof *t.v);
  t.f = xmalloc(t.nf * sizeof *t.f);
  uint32_t k = 0;
  for (int s = 0; s < 2; s++)
    for (int i = 0; i < nu; i++)
      for (int j = 0; j <= nv; j++) {
        double u = 2 * pi * i / nu, x, y, z;
        if (s == 0) {
          double v = pi * j / nv;
          x = -1.2 + sin(v) * cos(u), y = cos(v), z = sin(v) * sin(u);
        } else {
          double v = 2 * pi * j / nv;
          x = 1.3 + (0.8 + 0.3 * cos(v)) * cos(u);
          y = 0.3 * sin(v) - 0.6;
          z = (0.8 + 0.3 * cos(v)) * sin(u);
        }
        t.v[k][0] = (float)x, t.v[k][1] = (float)y, t.v[k][2] = (float)z;
        k++;
      }
  k = 0;
  for (int s = 0; s < 2; s++)
    for (int i = 0; i < nu; i++)
      for (int j = 0; j < nv; j++) {
        uint32_t a = (uint32_t)(s * nu * (nv + 1) + i * (nv + 1) + j);
        uint32_t b =
            (uint32_t)(s * nu * (nv + 1) + ((i + 1) % nu) * (nv + 1) + j);
        uint32_t f0[3] = {a, b, b + 1}, f1[3] = {a, b + 1, a + 1};
        memcpy(t.f[k++], f0, sizeof f0);
        memcpy(t.f[k++], f1, sizeof f1);
      }
  return t;
}

/* ---- The camera ------------------------------------------------------- */

typedef struct view {
  double o[3], dir[3], right[3], up[3];
  int w, h;
} view;

static void norm3(double v[3]) {
  double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int a = 0; a < 3; a++) v[a] /= l;
}

/* POV-Ray's perspective camera, left-handed: right = up x forward. */
static view make_camera(int w, int h) {
  view c = {{0, 3, -7}, {0, -2.7, 7}, {0}, {0}, w, h};
  norm3(c.dir);
  const double sky[3] = {0, 1, 0}, aspect = 16.0 / 9, angle = 50;
  c.right[0] = sky[1] * c.dir[2] - sky[2] * c.dir[1];
  c.right[1] = sky[2] * c.dir[0] - sky[0] * c.dir[2];
  c.right[2] = sky[0] * c.dir[1] - sky[1] * c.dir[0];
  norm3(c.right);
  c.up[0] = c.dir[1] * c.right[2] - c.dir[2] * c.right[1];
  c.up[1] = c.dir[2] * c.right[0] - c.dir[0] * c.right[2];
  c.up[2] = c.dir[0] * c.right[1] - c.dir[1] * c.right[0];
  double len = 0.5 * aspect / tan(angle * 3.14159265358979 / 360);
  for (int a = 0; a < 3; a++) c.dir[a] *= len, c.right[a] *= aspect;
  return c;
}

static void ray_dir(const view *c, int x, int y, double d[3]) {
  double u = (x + 0.5) / c->w - 0.5, v = 0.5 - (y + 0.5) / c->h;
  for (int a = 0; a < 3; a++) d[a] = c->dir[a] + u * c->right[a] + v * c->up[a];
}

/* ---- Tracing on threads ----------------------------------------------- */

typedef struct tracer {
  const char *name;
  void *scene;
  /* distance of the nearest hit along d (unit: |d|), INFINITY: none */
  double (*trace)(void *scene, const double o[3], const double d[3]);
} tracer;

typedef struct job {
  const tracer *t;
  const view *c;
  int *next_row; /* shared by the run's threads */
  float *dist;   /* w * h */
  double cpu;    /* the thread's processor time */
} job;

static double thread_cpu(void) {
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void *run_rows(void *arg) {
  job *j = arg;
  const view *c = j->c;
  double t0 = thread_cpu();
  for (;;) {
    int y = __atomic_fetch_add(j->next_row, 1, __ATOMIC_RELAXED);
    if (y >= c->h) break;
    for (int x = 0; x < c->w; x++) {
      double d[3];
      ray_dir(c, x, y, d);
      j->dist[(size_t)y * c->w + x] = (float)j->t->trace(j->t->scene, c->o, d);
    }
  }
  j->cpu = thread_cpu() - t0;
  return NULL;
}

/* A run's wall time and processor time (of its threads, summed). */
typedef struct timing {
  double wall, cpu;
} timing;

static void keep_best(timing *best, timing t) {
  best->wall = fmin(best->wall, t.wall);
  best->cpu = fmin(best->cpu, t.cpu);
}

/* Seconds to trace every ray on n threads. */
static timing trace_all(const tracer *t, const view *c, int n, float *dist) {
  pthread_t th[64];
  job jobs[64];
  if (n > 64) n = 64;
  int next_row = 0;
  double t0 = now();
  for (int k = 0; k < n; k++) {
    jobs[k] = (job){t, c, &next_row, dist, 0};
    if (k && pthread_create(&th[k], NULL, run_rows, &jobs[k]) != 0) {
      fprintf(stderr, "embree: cannot start a thread\n");
      exit(1);
    }
  }
  run_rows(&jobs[0]);
  for (int k = 1; k < n; k++) pthread_join(th[k], NULL);
  timing out = {now() - t0, 0};
  for (int k = 0; k < n; k++) out.cpu += jobs[k].cpu;
  return out;
}

/* ---- scry ------------------------------------------------------------- */

static double scry_trace(void *scene, const double o[3], const double d[3]) {
  ray r = {v3(o[0], o[1], o[2]), v3(d[0], d[1], d[2])};
  hit h;
  return object_intersect(scene, &r, 0, INFINITY, &h) ? h.t : INFINITY;
}

static object *scry_build(arena *a, const tris *t) {
  mesh_build *b = mesh_build_new();
  mesh_build_reserve(b, t->nv, 0, 0, t->nf);
  for (uint32_t i = 0; i < t->nv; i++)
    mesh_build_push_vertex(b, v3(t->v[i][0], t->v[i][1], t->v[i][2]));
  for (uint32_t i = 0; i < t->nf; i++) mesh_build_push_face(b, t->f[i]);
  uint32_t degenerate;
  object *o = mesh_finish(a, b, &degenerate);
  mesh_build_free(b);
  return o;
}

/* ---- Embree ----------------------------------------------------------- */

#ifdef HAVE_EMBREE
static double embree_trace(void *scene, const double o[3], const double d[3]) {
  struct RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  struct RTCRayHit rh;
  rh.ray.org_x = (float)o[0], rh.ray.org_y = (float)o[1];
  rh.ray.org_z = (float)o[2];
  rh.ray.dir_x = (float)d[0], rh.ray.dir_y = (float)d[1];
  rh.ray.dir_z = (float)d[2];
  rh.ray.tnear = 0, rh.ray.tfar = INFINITY, rh.ray.time = 0;
  rh.ray.mask = 0xFFFFFFFFu, rh.ray.id = 0, rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1((RTCScene)scene, &ctx, &rh);
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? INFINITY : rh.ray.tfar;
}

static RTCScene embree_build(RTCDevice dev, const tris *t) {
  RTCScene s = rtcNewScene(dev);
  RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  float *vb =
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                              3 * sizeof(float), t->nv);
  unsigned *ib =
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), t->nf);
  memcpy(vb, t->v, (size_t)t->nv * sizeof *t->v);
  memcpy(ib, t->f, (size_t)t->nf * sizeof *t->f);
  rtcCommitGeometry(g);
  rtcAttachGeometry(s, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(s);
  return s;
}
#endif

/* ---- main ------------------------------------------------------------- */

int main(int argc, char **argv) {
  long want = argc > 1 ? atol(argv[1]) : 1000000;
  int w = argc > 2 ? atoi(argv[2]) : 1920, h = argc > 3 ? atoi(argv[3]) : 1080;
  int threads = argc > 4 ? atoi(argv[4]) : 2;
  int reps = argc > 5 ? atoi(argv[5]) : 3;
  if (want < 8 || w < 1 || h < 1 || threads < 1 || reps < 1) {
    fprintf(stderr, "usage: embree [TRIS [W H [THREADS [REPS]]]]\n");
    return 2;
  }
  tris t = make_tris(want);
  view c = make_camera(w, h);
  size_t rays = (size_t)w * h;
  float *d_scry = xmalloc(rays * sizeof *d_scry);
  printf("%u triangles, %dx%d primary rays (%zu), nearest hit, single rays\n",
         t.nf, w, h, rays);

  arena a = {0};
  double t0 = now();
  object *o = scry_build(&a, &t);
  printf("== build\n  scry     %8.3f s\n", now() - t0);
#ifdef HAVE_EMBREE
  char cfg[32];
  snprintf(cfg, sizeof cfg, "threads=%d", threads);
  RTCDevice dev = rtcNewDevice(cfg);
  if (!dev) {
    fprintf(stderr, "embree: rtcNewDevice failed\n");
    return 1;
  }
  t0 = now();
  RTCScene es = embree_build(dev, &t);
  printf("  Embree   %8.3f s  (its own %d threads)\n", now() - t0, threads);
  float *d_emb = xmalloc(rays * sizeof *d_emb);
#endif

  tracer ts = {"scry", o, scry_trace};
  int counts[2] = {1, threads};
  for (int k = 0; k < (threads > 1 ? 2 : 1); k++) {
    int n = counts[k];
    printf("== trace, %d thread%s, best of %d\n", n, n == 1 ? "" : "s", reps);
    timing sec = {INFINITY, INFINITY};
#ifdef HAVE_EMBREE
    tracer te = {"Embree", es, embree_trace};
    timing sec_e = {INFINITY, INFINITY};
#endif
    /* the two in turn, so that a burst of other work on the machine
       falls on both alike */
    for (int r = 0; r < reps; r++) {
      keep_best(&sec, trace_all(&ts, &c, n, d_scry));
#ifdef HAVE_EMBREE
      keep_best(&sec_e, trace_all(&te, &c, n, d_emb));
#endif
    }
    printf("  scry     %8.3f s  %8.2f Mrays/s  (%.2f per processor-second)\n",
           sec.wall, rays / sec.wall / 1e6, rays / sec.cpu / 1e6);
#ifdef HAVE_EMBREE
    printf("  Embree   %8.3f s  %8.2f Mrays/s  (%.2f per processor-second)\n",
           sec_e.wall, rays / sec_e.wall / 1e6, rays / sec_e.cpu / 1e6);
    printf("  ratio    %8.2f  (scry rays/s / Embree rays/s; target >= 0.5); "
           "by processor time %.2f\n",
           sec_e.wall / sec.wall, sec_e.cpu / sec.cpu);
#endif
  }
#ifdef HAVE_EMBREE
  size_t hit_s = 0, hit_e = 0, differ = 0, far = 0;
  double worst = 0;
  for (size_t i = 0; i < rays; i++) {
    bool hs = isfinite(d_scry[i]), he = isfinite(d_emb[i]);
    hit_s += hs, hit_e += he;
    if (hs != he) {
      differ++;
    } else if (hs) {
      double e = fabs(d_scry[i] - d_emb[i]) / d_emb[i];
      if (e > worst) worst = e;
      far += e > 1e-4;
    }
  }
  printf("== agreement\n  rays hit: scry %zu, Embree %zu; hit by one only "
         "%zu; nearest hits more than 1e-4 apart (relative) %zu, the "
         "largest %.2g\n  (Embree traces in float, scry in double: grazing "
         "rays may find different triangles)\n",
         hit_s, hit_e, differ, far, worst);
  rtcReleaseScene(es);
  rtcReleaseDevice(dev);
  free(d_emb);
#else
  printf("(Embree not built in: scry alone)\n");
#endif
  free(d_scry);
  free(t.v);
  free(t.f);
  arena_free(&a);
  return 0;
}
