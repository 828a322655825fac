/* scry: renders a POV-Ray 3.7 scene file to a PNG image.
 *
 *   options -> parse (src/lang) -> scene -> render (src/render) -> PNG
 *
 * Exit status: 0 success; 1 the scene could not be read, parsed or
 * rendered, or the image not written; 2 a wrong command line. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/options.h"
#include "image/image.h"
#include "image/png.h"
#include "lang/diag.h"
#include "lang/lang.h"
#include "lang/srcfile.h"
#include "render/render.h"
#include "render/stats.h"
#include "scene/scene.h"
#include "util/arena.h"

enum { EXIT_SCENE = 1, EXIT_USAGE = 2 };

static bool is_dir(const char *p) {
  struct stat st;
  return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

static bool exists(const char *p) {
  return access(p, F_OK) == 0;
}

/* The scene name: the input's file name without folder and extension. */
static char *scene_name(const char *input) {
  const char *base = strrchr(input, '/');
  base = base ? base + 1 : input;
  char *name = xstrdup(base);
  char *dot = strrchr(name, '.');
  if (dot && dot != name) *dot = '\0';
  return name;
}

/* +O given or not, a folder or a file: where the PNG goes. */
static char *output_path(const options *o) {
  char *name = scene_name(o->input);
  char *out;
  if (!o->output || !*o->output) {
    out = xmalloc(strlen(name) + 5);
    sprintf(out, "%s.png", name);
  } else if (o->output[strlen(o->output) - 1] == '/' || is_dir(o->output)) {
    out = xmalloc(strlen(o->output) + strlen(name) + 6);
    sprintf(out, "%s%s%s.png", o->output,
            o->output[strlen(o->output) - 1] == '/' ? "" : "/", name);
  } else {
    out = xstrdup(o->output);
  }
  free(name);
  return out;
}

/* POV-Ray assumes .pov when the name has no extension and the file is
 * not there as given. */
static char *input_path(const char *input) {
  if (exists(input) ||
      strchr(strrchr(input, '/') ? strrchr(input, '/') : input, '.'))
    return xstrdup(input);
  char *p = xmalloc(strlen(input) + 5);
  sprintf(p, "%s.pov", input);
  if (exists(p)) return p;
  free(p);
  return xstrdup(input);
}

/* The include-scenes/ folder: installed, or the source tree's when scry
 * runs from its build folder without being installed. */
static const char *include_dir(void) {
  const char *env = getenv("SCRY_INCLUDE_DIR");
  if (env && *env) return env;
  if (is_dir(SCRY_INSTALL_INCLUDE_DIR)) return SCRY_INSTALL_INCLUDE_DIR;
  return SCRY_SOURCE_INCLUDE_DIR;
}

/* The parse's own figures. */
static void print_parse(double parse, const scene *s) {
  fprintf(stderr, "Parse time   %10.3f s\n", parse);
  if (s->n_templated)
    fprintf(stderr,
            "Templates    %10zu object statements taken from templates\n",
            s->n_templated);
}

static void print_times(double parse, const scene *s, const render_times *rt) {
  print_parse(parse, s);
  fprintf(stderr, "Build time   %10.3f s\n", rt->prepare);
  fprintf(stderr, "Render time  %10.3f s\n", rt->render);
}

/* The sampling the options ask for: --samples wins over +A. */
static render_aa aa_settings(const options *o) {
  render_aa aa = render_aa_default();
  aa.threshold = o->aa_threshold;
  aa.depth = o->aa_depth;
  aa.jitter = o->jitter ? o->jitter_amount : 0;
  aa.gamma = o->aa_gamma;
  if (o->sample_grid) {
    aa.method = RENDER_STRATIFIED;
    aa.grid = o->sample_grid;
  } else if (o->antialias) {
    aa.method = o->aa_method == 2 ? RENDER_RECURSIVE : RENDER_ADAPTIVE;
  }
  return aa;
}

static int render_and_write(const options *o, scene *s, const char *out,
                            double parse_time) {
  framebuf fb;
  if (!framebuf_init(&fb, o->width, o->height)) {
    diag_plain(DIAG_ERROR, "out of memory for a %dx%d image", o->width,
               o->height);
    return EXIT_SCENE;
  }
  render_options ro = {.width = o->width,
                       .height = o->height,
                       .threads = o->threads,
                       .progress = !o->quiet && isatty(STDERR_FILENO),
                       .aa = aa_settings(o),
                       .accel = o->accel == 1   ? WORLD_GRID
                                : o->accel == 2 ? WORLD_NONE
                                                : WORLD_BVH,
                       .first_hit = o->first_hit,
                       .aabb_only = o->aabb_only};
  render_stats st;
  render_times rt;
  render_scene(s, &ro, &fb, &st, &rt);
  image8 img;
  if (!image8_init(&img, o->width, o->height)) {
    framebuf_free(&fb);
    diag_plain(DIAG_ERROR, "out of memory");
    return EXIT_SCENE;
  }
  encoding enc = {s->gamma_on, s->assumed_gamma > 0 ? s->assumed_gamma : 1};
  framebuf_encode(&fb, &enc, &img);
  framebuf_free(&fb);
  int status = 0;
  if (o->file_output) {
    char err[1024];
    if (!png_write_rgb8(out, &img, err, sizeof err)) {
      diag_plain(DIAG_ERROR, "%s", err);
      status = EXIT_SCENE;
    }
  }
  image8_free(&img);
  if (o->stats) {
    print_times(parse_time, s, &rt);
    plan_print(&rt.plan, stderr);
    stats_print(stderr, &st);
  }
  return status;
}

/* One frame: the scene read with the animation values in lo, and unless
 * only parsing, rendered and written to out. */
static int run_frame(const options *o, const lang_options *lo,
                     const char *input, const char *out) {
  char err[1024];
  if (!o->parse_only && o->file_output &&
      !png_check_writable(out, err, sizeof err)) {
    diag_plain(DIAG_ERROR, "%s", err);
    return EXIT_SCENE;
  }
  int status = 0;
  scene s;
  scene_init(&s);
  double t0 = render_clock();
  bool ok = lang_parse_file(&s, input, lo);
  double parse_time = render_clock() - t0;
  if (!ok) {
    int n = diag_error_count();
    if (n > 0)
      fprintf(stderr, "scry: %d error%s; no image written\n", n,
              n == 1 ? "" : "s");
    status = EXIT_SCENE;
  } else if (!o->parse_only) {
    status = render_and_write(o, &s, out, parse_time);
  } else if (o->stats) {
    print_parse(parse_time, &s);
  }
  scene_free(&s);
  return status;
}

/* The file of frame n of an animation whose last frame is `last`: out
 * with n before its extension, padded to as many digits as `last` has
 * (POV-Ray's names: scene01.png ... scene10.png). */
static char *frame_path(const char *out, int n, int last) {
  int digits = snprintf(NULL, 0, "%d", last);
  const char *slash = strrchr(out, '/');
  const char *dot = strrchr(slash ? slash : out, '.');
  size_t stem = dot ? (size_t)(dot - out) : strlen(out);
  const char *ext = dot ? dot : "";
  char *p = xmalloc(stem + (size_t)digits + strlen(ext) + 16);
  sprintf(p, "%.*s%0*d%s", (int)stem, out, digits, n, ext);
  return p;
}

int main(int argc, char **argv) {
  mem_setup();
  options o;
  options_init(&o);
  if (options_parse(&o, argc, argv) != OPTIONS_OK) {
    fprintf(stderr, "try 'scry --help'\n");
    options_free(&o);
    return EXIT_USAGE;
  }
  if (o.help) {
    options_usage(stdout);
    options_free(&o);
    return 0;
  }
  if (o.version) {
    printf("scry %s\n", PACKAGE_VERSION);
    options_free(&o);
    return 0;
  }
  if (!o.input) {
    fprintf(stderr, "scry: error: no scene file given\ntry 'scry --help'\n");
    options_free(&o);
    return EXIT_USAGE;
  }
  char *input = input_path(o.input);
  char *out = output_path(&o);
  if (o.quiet) diag_set_quiet_warnings(true);
  int status = 0;
  lang_options lo;
  memset(&lo, 0, sizeof lo);
  lo.include_paths = (const char **)o.lib_paths;
  lo.n_include_paths = o.n_lib_paths;
  lo.io_paths = (const char **)o.io_paths;
  lo.n_io_paths = o.n_io_paths;
  lo.install_include_dir = include_dir();
  lo.declare_names = (const char **)o.declare_names;
  lo.declare_values = o.declare_values;
  lo.n_declares = o.n_declares;
  lo.loop_limit = o.loop_limit;
  lo.call_limit = o.call_limit;
  lo.image_width = o.width;
  lo.image_height = o.height;
  lo.dump_ast = o.dump_ast;
  lo.no_templates = o.no_templates;
  lo.dump_out = stdout;
  if (o.final_frame <= o.initial_frame) {
    /* one frame: clock is +K's, and clock_on says whether it was given */
    lo.clock_on = o.clock_set;
    lo.clock = o.clock_set ? o.clock : 0;
    status = run_frame(&o, &lo, input, out);
  } else {
    /* an animation, as POV-Ray numbers it: the clock from initial_clock
       at the first frame to final_clock at the last (cyclic: one step
       short of it), each frame read again and written to its own file */
    int span = o.final_frame - o.initial_frame + (o.cyclic ? 1 : 0);
    lo.clock_on = true;
    lo.initial_frame = o.initial_frame;
    lo.final_frame = o.final_frame + (o.cyclic ? 1 : 0); /* as POV-Ray */
    lo.initial_clock = o.initial_clock, lo.final_clock = o.final_clock;
    lo.clock_delta = (o.final_clock - o.initial_clock) / span;
    int first =
        o.subset_start > o.initial_frame ? o.subset_start : o.initial_frame;
    int last = o.subset_end && o.subset_end < o.final_frame ? o.subset_end
                                                            : o.final_frame;
    for (int f = first; f <= last && status == 0; f++) {
      lo.frame_number = f;
      lo.clock = o.initial_clock + (o.final_clock - o.initial_clock) *
                                       (double)(f - o.initial_frame) / span;
      char *path = frame_path(out, f, o.final_frame);
      status = run_frame(&o, &lo, input, path);
      free(path);
      srcfile_free_all(); /* a frame may write files the next one reads */
    }
  }
  srcfile_free_all();
  free(input);
  free(out);
  options_free(&o);
  return status;
}
