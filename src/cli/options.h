/* The command line: POV-Ray's switches (+W640 +H480 +Oout.png +Lpath ...),
 * INI files and INI options (Width=640), and GNU long options for the same
 * things.  A command line written for povray works for scry. */
#ifndef SCRY_CLI_OPTIONS_H
#define SCRY_CLI_OPTIONS_H

#include <stdbool.h>
#include <stdio.h>

#define OPTIONS_DEFAULT_WIDTH  800
#define OPTIONS_DEFAULT_HEIGHT 600

typedef struct options {
  char *input;
  char *output;
  int width, height;
  int threads;
  /* animation, POV-Ray's +K switches: the clock of one frame (+K, Clock),
   * or the frames of an animation (+KFI +KFF, Initial_Frame
   * Final_Frame) with the clock going from +KI to +KF (Initial_Clock
   * Final_Clock), +KC cyclic, +SF +EF a subset of the frames (0: all) */
  bool clock_set;
  double clock, initial_clock, final_clock;
  int initial_frame, final_frame, subset_start, subset_end;
  bool cyclic;
  /* anti-aliasing as POV-Ray 3.7 reads it: +A[t] Antialias
   * Antialias_Threshold (0..1), +AM Sampling_Method (1 or 2), +R
   * Antialias_Depth (1..9), +J[amount] Jitter Jitter_Amount (0..1], +AG
   * Antialias_Gamma */
  bool antialias;
  double aa_threshold;
  int aa_method, aa_depth;
  bool jitter;
  double jitter_amount;
  double aa_gamma;
  /* --samples N: n for n x n samples per pixel (N rounded up to n*n);
   * 0 without */
  int sample_grid;
  char **lib_paths;
  int n_lib_paths;
  /* more folders #fopen may use (--io-path) */
  char **io_paths;
  int n_io_paths;
  char **declare_names;
  double *declare_values;
  int n_declares;
  long loop_limit;
  long call_limit; /* --max-calls */
  bool quiet, stats, parse_only, dump_ast, no_templates;
  bool help, version;
  bool file_output; /* +F / -F */
  /* --accel: 0 the bounding hierarchy, 1 a uniform grid, 2 none */
  int accel;
  bool first_hit; /* --first-hit: a first-hit buffer for camera rays */
  /* --aabb-only: objects bounded by their boxes alone (accel/bound.h) */
  bool aabb_only;
} options;

/* Outcome of reading the command line. */
typedef enum options_status {
  OPTIONS_OK,
  OPTIONS_USAGE_ERROR, /* reported; exit status 2 */
} options_status;

void options_init(options *o);
void options_free(options *o);
options_status options_parse(options *o, int argc, char **argv);
void options_usage(FILE *out);

#endif
