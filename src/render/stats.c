#include "render/stats.h"

_Thread_local render_stats *stats_current;

void shape_count_test(shape_kind k, bool hit) {
  render_stats *s = stats_current;
  if (!s) return;
  s->tests[k]++;
  s->hits[k] += hit;
}

void stats_add(render_stats *sum, const render_stats *part) {
  for (int i = 0; i < RAY_KIND_COUNT; i++) sum->rays[i] += part->rays[i];
  for (int i = 0; i < SHAPE_KIND_COUNT; i++) {
    sum->tests[i] += part->tests[i];
    sum->hits[i] += part->hits[i];
  }
  sum->bbox_tests += part->bbox_tests;
  sum->volume_tests += part->volume_tests;
  sum->volume_misses += part->volume_misses;
  if (part->max_level > sum->max_level) sum->max_level = part->max_level;
}

static const char *const ray_names[RAY_KIND_COUNT] = {
#define RAY_NAME(id, name) name,
    RAY_KINDS(RAY_NAME)
#undef RAY_NAME
};

void stats_print(FILE *out, const render_stats *s) {
  fprintf(out, "Rays by kind:\n");
  for (int i = 0; i < RAY_KIND_COUNT; i++)
    fprintf(out, "  %-12s %14llu\n", ray_names[i],
            (unsigned long long)s->rays[i]);
  fprintf(out, "Intersection tests      tests          hits\n");
  for (int i = 0; i < SHAPE_KIND_COUNT; i++) {
    if (!s->tests[i]) continue;
    fprintf(out, "  %-12s %14llu %13llu\n", shape_kind_names[i],
            (unsigned long long)s->tests[i], (unsigned long long)s->hits[i]);
  }
  fprintf(out, "  %-12s %14llu\n", "Bounding box",
          (unsigned long long)s->bbox_tests);
  if (s->sphere_bounded || s->obb_bounded)
    fprintf(out,
            "  %-12s %14llu %13llu missed (%llu objects in spheres, %llu "
            "in oriented boxes)\n",
            "Object bound", (unsigned long long)s->volume_tests,
            (unsigned long long)s->volume_misses,
            (unsigned long long)s->sphere_bounded,
            (unsigned long long)s->obb_bounded);
}
