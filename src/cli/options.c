#include "cli/options.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "util/arena.h"

/* POV-Ray nests INI files at most ten deep. */
#define INI_MAX_DEPTH 10

/* Anti-aliasing limits and defaults, POV-Ray 3.7's (its manual, "Anti-
 * Aliasing Options", and what it prints for out-of-range values). */
#define AA_DEFAULT_THRESHOLD 0.3
#define AA_MAX_THRESHOLD     1.0 /* larger thresholds act as 1 */
#define AA_DEFAULT_DEPTH     3
#define AA_MIN_DEPTH         1
#define AA_MAX_DEPTH         9
#define AA_DEFAULT_GAMMA     2.5
#define JITTER_MAX_AMOUNT    1.0 /* larger amounts act as 1 */
/* --samples: at most 64 x 64 samples per pixel */
#define SAMPLES_MAX_GRID 64

void options_init(options *o) {
  memset(o, 0, sizeof *o);
  o->width = OPTIONS_DEFAULT_WIDTH;
  o->height = OPTIONS_DEFAULT_HEIGHT;
  o->aa_threshold = AA_DEFAULT_THRESHOLD;
  o->aa_method = 1;
  o->aa_depth = AA_DEFAULT_DEPTH;
  o->jitter = true;
  o->jitter_amount = 1.0;
  o->aa_gamma = AA_DEFAULT_GAMMA;
  o->file_output = true;
  o->initial_frame = o->final_frame = 1;
  o->final_clock = 1;
}

void options_free(options *o) {
  free(o->input);
  free(o->output);
  for (int i = 0; i < o->n_lib_paths; i++) free(o->lib_paths[i]);
  free(o->lib_paths);
  for (int i = 0; i < o->n_io_paths; i++) free(o->io_paths[i]);
  free(o->io_paths);
  for (int i = 0; i < o->n_declares; i++) free(o->declare_names[i]);
  free(o->declare_names);
  free(o->declare_values);
  memset(o, 0, sizeof *o);
}

/* Where an option came from, for messages: "+W" on the command line or
 * "file.ini:12". */
typedef struct origin {
  const char *file;
  int line;
} origin;

static void report(const origin *at, const char *fmt, const char *a,
                   const char *b, bool warning) {
  if (at && at->file)
    fprintf(stderr, "%s:%d: %s: ", at->file, at->line,
            warning ? "warning" : "error");
  else
    fprintf(stderr, "scry: %s: ", warning ? "warning" : "error");
  fprintf(stderr, fmt, a, b);
  fputc('\n', stderr);
}

static bool bad(const origin *at, const char *fmt, const char *a,
                const char *b) {
  report(at, fmt, a, b, false);
  return false;
}

static void warn(const origin *at, const char *fmt, const char *a,
                 const char *b) {
  report(at, fmt, a, b, true);
}

static void set_string(char **dst, const char *s) {
  free(*dst);
  *dst = xstrdup(s);
}

/* A value with matching quotes around it loses them. */
static char *unquote(char *s) {
  size_t n = strlen(s);
  if (n >= 2 && (s[0] == '"' || s[0] == '\'') && s[n - 1] == s[0]) {
    s[n - 1] = '\0';
    return s + 1;
  }
  return s;
}

static bool parse_int(const origin *at, const char *what, const char *s,
                      int min, int *out) {
  char *end;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (*s == '\0' || *end != '\0' || errno || v < min || v > 1000000)
    return bad(at, "%s needs a whole number of at least 1, not '%s'", what, s);
  *out = (int)v;
  return true;
}

static bool parse_double(const origin *at, const char *what, const char *s,
                         double *out) {
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  if (*s == '\0' || *end != '\0' || errno)
    return bad(at, "%s needs a number, not '%s'", what, s);
  *out = v;
  return true;
}

/* A frame number: a whole number (0 or more). */
static bool parse_frame(const origin *at, const char *what, const char *s,
                        int *out) {
  char *end;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (*s == '\0' || *end != '\0' || errno || v < 0 || v > 100000000)
    return bad(at, "%s needs a frame number (0 or more), not '%s'", what, s);
  *out = (int)v;
  return true;
}

static bool parse_int_range(const origin *at, const char *what, const char *s,
                            int min, int max, int *out) {
  char *end;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (*s == '\0' || *end != '\0' || errno || v < min || v > max) {
    char msg[160];
    if (max == min + 1)
      snprintf(msg, sizeof msg, "%s needs %d or %d", what, min, max);
    else
      snprintf(msg, sizeof msg, "%s needs a whole number from %d to %d", what,
               min, max);
    return bad(at, "%s, not '%s'", msg, s);
  }
  *out = (int)v;
  return true;
}

/* +A<t>, -A<t>, Antialias_Threshold.  POV-Ray 3.7 takes a threshold
 * above 1 as 1 (so does scry, with a warning); a negative one is an
 * error here. */
static bool parse_threshold(const origin *at, const char *what, const char *s,
                            double *out) {
  double t;
  if (!parse_double(at, what, s, &t)) return false;
  if (t < 0)
    return bad(at, "%s needs a threshold of 0 or more, not '%s'", what, s);
  if (t > AA_MAX_THRESHOLD) {
    warn(at, "%s: threshold %s is taken as 1, as POV-Ray 3.7 does", what, s);
    t = AA_MAX_THRESHOLD;
  }
  *out = t;
  return true;
}

/* +J<amount>, -J<amount>, Jitter_Amount: an amount of 0 or less turns
 * jitter off (POV-Ray's rule); one above 1 is taken as 1, as POV-Ray
 * 3.7 does. */
static bool parse_jitter_amount(options *o, const origin *at, const char *what,
                                const char *s) {
  double a;
  if (!parse_double(at, what, s, &a)) return false;
  if (a > JITTER_MAX_AMOUNT) {
    warn(at, "%s: jitter amount %s is taken as 1, as POV-Ray 3.7 does", what,
         s);
    a = JITTER_MAX_AMOUNT;
  }
  if (a <= 0)
    o->jitter = false;
  else
    o->jitter_amount = a;
  return true;
}

/* +AG, Antialias_Gamma: the gamma colours are compared with. */
static bool parse_aa_gamma(const origin *at, const char *what, const char *s,
                           double *out) {
  double g;
  if (!parse_double(at, what, s, &g)) return false;
  if (!(g > 0)) return bad(at, "%s needs a gamma above 0, not '%s'", what, s);
  *out = g;
  return true;
}

/* --samples N: the smallest n x n grid with at least N samples. */
static bool parse_samples(options *o, const char *s) {
  int v;
  if (!parse_int_range(NULL, "--samples", s, 1,
                       SAMPLES_MAX_GRID * SAMPLES_MAX_GRID, &v))
    return false;
  int n = 1;
  while (n * n < v) n++;
  if (n * n != v) {
    char msg[96];
    snprintf(msg, sizeof msg, "%d (%dx%d)", n * n, n, n);
    warn(NULL, "--samples %s is not a square number; taking %s", s, msg);
  }
  o->sample_grid = n;
  return true;
}

static bool parse_bool(const char *s) {
  return !strcasecmp(s, "true") || !strcasecmp(s, "yes") ||
         !strcasecmp(s, "on") || !strcmp(s, "1");
}

/* Adds a folder to a list (without a trailing '/', once). */
static void add_path(char ***list, int *n_list, const char *p) {
  size_t n = strlen(p);
  while (n > 1 && p[n - 1] == '/') n--;
  char *path = xmalloc(n + 1);
  memcpy(path, p, n);
  path[n] = '\0';
  for (int i = 0; i < *n_list; i++)
    if (!strcmp((*list)[i], path)) {
      free(path);
      return;
    }
  *list = xrealloc(*list, (size_t)(*n_list + 1) * sizeof **list);
  (*list)[(*n_list)++] = path;
}

static void add_lib_path(options *o, const char *p) {
  add_path(&o->lib_paths, &o->n_lib_paths, p);
}

/* Declare=NAME=FLOAT */
static bool add_declare(options *o, const origin *at, const char *spec) {
  const char *eq = strchr(spec, '=');
  if (!eq || eq == spec)
    return bad(at, "Declare needs NAME=VALUE, not '%s'%s", spec, "");
  char *name = xmalloc((size_t)(eq - spec) + 1);
  memcpy(name, spec, (size_t)(eq - spec));
  name[eq - spec] = '\0';
  bool ident = !isdigit((unsigned char)name[0]);
  for (char *p = name; *p; p++)
    if (!(isalnum((unsigned char)*p) || *p == '_')) ident = false;
  if (!ident) {
    bool r = bad(at, "Declare: '%s' is not an identifier%s", name, "");
    free(name);
    return r;
  }
  double v;
  if (!parse_double(at, "Declare", eq + 1, &v)) {
    free(name);
    return false;
  }
  o->declare_names =
      xrealloc(o->declare_names, (size_t)(o->n_declares + 1) * sizeof(char *));
  o->declare_values =
      xrealloc(o->declare_values, (size_t)(o->n_declares + 1) * sizeof(double));
  o->declare_names[o->n_declares] = name;
  o->declare_values[o->n_declares] = v;
  o->n_declares++;
  return true;
}

/* +F[type][bits]: scry writes PNG only. */
static bool set_file_type(options *o, const origin *at, const char *t,
                          bool on) {
  o->file_output = on;
  if (!*t) return true;
  if (toupper((unsigned char)t[0]) != 'N')
    return bad(at,
               "output file type '%s' is not supported; scry writes PNG (N)%s",
               t, "");
  if (t[1] && strcmp(t + 1, "8") != 0)
    warn(at, "PNG bit depth '%s' is not supported; writing 8 bits%s", t + 1,
         "");
  return true;
}

static bool ini_file(options *o, const char *spec, int depth,
                     const origin *from);

/* One +X / -X switch (letters are case-insensitive; the value follows with
 * no space). */
static bool parse_switch(options *o, const char *arg, const origin *at) {
  bool on = arg[0] == '+';
  const char *s = arg + 1;
  char c0 = (char)toupper((unsigned char)s[0]);
  char c1 = s[0] ? (char)toupper((unsigned char)s[1]) : 0;
  const char *v1 = s[0] ? s + 1 : s, *v2 = s[0] && s[1] ? s + 2 : v1;
  if (c0 == 'W' && c1 == 'T') return parse_int(at, "+WT", v2, 1, &o->threads);
  if (c0 == 'A' && c1 == 'M')
    return parse_int_range(at, "+AM", v2, 1, 2, &o->aa_method);
  if (c0 == 'A' && c1 == 'G')
    return parse_aa_gamma(at, "+AG", v2, &o->aa_gamma);
  if (c0 == 'M' && c1 == 'V') {
    warn(at, "+MV is ignored: use #version in the scene%s%s", "", "");
    return true;
  }
  if (c0 == 'K') {
    char c2 = c1 ? (char)toupper((unsigned char)s[2]) : 0;
    const char *v3 = c1 && s[2] ? s + 3 : v2;
    if (c1 == 'F' && c2 == 'I')
      return parse_frame(at, "+KFI", v3, &o->initial_frame);
    if (c1 == 'F' && c2 == 'F')
      return parse_frame(at, "+KFF", v3, &o->final_frame);
    if (c1 == 'I') return parse_double(at, "+KI", v2, &o->initial_clock);
    if (c1 == 'F') return parse_double(at, "+KF", v2, &o->final_clock);
    if (c1 == 'C') {
      o->cyclic = on;
      return true;
    }
    o->clock_set = true;
    return parse_double(at, "+K", v1, &o->clock);
  }
  if (c0 == 'S' && c1 == 'F')
    return parse_frame(at, "+SF", v2, &o->subset_start);
  if (c0 == 'E' && c1 == 'F') return parse_frame(at, "+EF", v2, &o->subset_end);
  if (c0 == 'U' && c1 == 'A') {
    if (on) warn(at, "alpha output (+UA) is not supported%s%s", "", "");
    return true;
  }
  switch (c0) {
  case 'I': set_string(&o->input, v1); return true;
  case 'O': set_string(&o->output, v1); return true;
  case 'W': return parse_int(at, "+W", v1, 1, &o->width);
  case 'H': return parse_int(at, "+H", v1, 1, &o->height);
  case 'L': add_lib_path(o, v1); return true;
  case 'A':
    o->antialias = on;
    return *v1 ? parse_threshold(at, on ? "+A" : "-A", v1, &o->aa_threshold)
               : true;
  case 'R':
    if (isalpha((unsigned char)c1)) break; /* +RP, +RS, +RF...: not depth */
    return parse_int_range(at, "+R", v1, AA_MIN_DEPTH, AA_MAX_DEPTH,
                           &o->aa_depth);
  case 'J':
    o->jitter = on;
    return *v1 ? parse_jitter_amount(o, at, on ? "+J" : "-J", v1) : true;
  case 'F': return set_file_type(o, at, v1, on);
  case 'V': o->stats = on; return true;
  case 'D':
  case 'P':
  case 'X':
  case 'Q':
  case 'G':
  case 'B':
  case 'C':
  case 'E':
  case 'S':
  case 'Z':
  case 'N':
  case 'T':
  case 'Y':
    return true; /* display, pause, quality, streams... no effect here */
  }
  warn(at, "unknown switch '%s' ignored%s", arg, "");
  return true;
}

typedef enum ini_key {
  INI_INPUT,
  INI_OUTPUT,
  INI_WIDTH,
  INI_HEIGHT,
  INI_ANTIALIAS,
  INI_AA_THRESHOLD,
  INI_AA_DEPTH,
  INI_AA_METHOD,
  INI_JITTER,
  INI_JITTER_AMOUNT,
  INI_AA_GAMMA,
  INI_LIBRARY_PATH,
  INI_FILE_TYPE,
  INI_TO_FILE,
  INI_VERBOSE,
  INI_CLOCK,
  INI_INITIAL_FRAME,
  INI_FINAL_FRAME,
  INI_INITIAL_CLOCK,
  INI_FINAL_CLOCK,
  INI_CYCLIC,
  INI_SUBSET_START,
  INI_SUBSET_END,
  INI_THREADS,
  INI_DECLARE,
  INI_IGNORED,
} ini_key;

static const struct {
  const char *name;
  ini_key key;
} ini_keys[] = {
    {"Input_File_Name", INI_INPUT},
    {"Output_File_Name", INI_OUTPUT},
    {"Width", INI_WIDTH},
    {"Height", INI_HEIGHT},
    {"Antialias", INI_ANTIALIAS},
    {"Antialias_Threshold", INI_AA_THRESHOLD},
    {"Antialias_Depth", INI_AA_DEPTH},
    {"Sampling_Method", INI_AA_METHOD},
    {"Jitter", INI_JITTER},
    {"Jitter_Amount", INI_JITTER_AMOUNT},
    {"Antialias_Gamma", INI_AA_GAMMA},
    {"Library_Path", INI_LIBRARY_PATH},
    {"Output_File_Type", INI_FILE_TYPE},
    {"Output_to_File", INI_TO_FILE},
    {"Verbose", INI_VERBOSE},
    {"Clock", INI_CLOCK},
    {"Initial_Frame", INI_INITIAL_FRAME},
    {"Final_Frame", INI_FINAL_FRAME},
    {"Initial_Clock", INI_INITIAL_CLOCK},
    {"Final_Clock", INI_FINAL_CLOCK},
    {"Cyclic_Animation", INI_CYCLIC},
    {"Subset_Start_Frame", INI_SUBSET_START},
    {"Subset_End_Frame", INI_SUBSET_END},
    {"Work_Threads", INI_THREADS},
    {"Declare", INI_DECLARE},
    /* accepted, with no effect on a file render */
    {"Display", INI_IGNORED},
    {"Pause_When_Done", INI_IGNORED},
    {"Quality", INI_IGNORED},
    {"Bounding", INI_IGNORED},
    {"Bounding_Threshold", INI_IGNORED},
    {"Display_Gamma", INI_IGNORED},
    {"File_Gamma", INI_IGNORED},
    {"Bits_Per_Color", INI_IGNORED},
    {"Render_Block_Size", INI_IGNORED},
    {"Test_Abort", INI_IGNORED},
    {"Test_Abort_Count", INI_IGNORED},
    {"All_Console", INI_IGNORED},
    {"Debug_Console", INI_IGNORED},
    {"Fatal_Console", INI_IGNORED},
    {"Render_Console", INI_IGNORED},
    {"Statistic_Console", INI_IGNORED},
    {"Warning_Console", INI_IGNORED},
    {"Warning_Level", INI_IGNORED},
    {"Preview_Start_Size", INI_IGNORED},
    {"Preview_End_Size", INI_IGNORED},
    {"Draw_Vistas", INI_IGNORED},
    {"Light_Buffer", INI_IGNORED},
    {"Vista_Buffer", INI_IGNORED},
    {"Split_Unions", INI_IGNORED},
    {"Remove_Bounds", INI_IGNORED},
    {"Create_Ini", INI_IGNORED},
    {"Continue_Trace", INI_IGNORED},
    {"Output_File_Buffer", INI_IGNORED},
    {"Histogram_Type", INI_IGNORED},
};

static bool ini_option(options *o, const char *key, char *value,
                       const origin *at) {
  value = unquote(value);
  for (size_t i = 0; i < sizeof ini_keys / sizeof *ini_keys; i++) {
    if (strcasecmp(key, ini_keys[i].name) != 0) continue;
    switch (ini_keys[i].key) {
    case INI_INPUT: set_string(&o->input, value); return true;
    case INI_OUTPUT: set_string(&o->output, value); return true;
    case INI_WIDTH: return parse_int(at, "Width", value, 1, &o->width);
    case INI_HEIGHT: return parse_int(at, "Height", value, 1, &o->height);
    case INI_ANTIALIAS: o->antialias = parse_bool(value); return true;
    case INI_AA_THRESHOLD:
      return parse_threshold(at, "Antialias_Threshold", value,
                             &o->aa_threshold);
    case INI_AA_DEPTH:
      return parse_int_range(at, "Antialias_Depth", value, AA_MIN_DEPTH,
                             AA_MAX_DEPTH, &o->aa_depth);
    case INI_AA_METHOD:
      return parse_int_range(at, "Sampling_Method", value, 1, 2, &o->aa_method);
    case INI_JITTER: o->jitter = parse_bool(value); return true;
    case INI_JITTER_AMOUNT:
      return parse_jitter_amount(o, at, "Jitter_Amount", value);
    case INI_AA_GAMMA:
      return parse_aa_gamma(at, "Antialias_Gamma", value, &o->aa_gamma);
    case INI_LIBRARY_PATH: add_lib_path(o, value); return true;
    case INI_FILE_TYPE: return set_file_type(o, at, value, o->file_output);
    case INI_TO_FILE: o->file_output = parse_bool(value); return true;
    case INI_VERBOSE: o->stats = parse_bool(value); return true;
    case INI_CLOCK:
      o->clock_set = true;
      return parse_double(at, "Clock", value, &o->clock);
    case INI_INITIAL_FRAME:
      return parse_frame(at, "Initial_Frame", value, &o->initial_frame);
    case INI_FINAL_FRAME:
      return parse_frame(at, "Final_Frame", value, &o->final_frame);
    case INI_INITIAL_CLOCK:
      return parse_double(at, "Initial_Clock", value, &o->initial_clock);
    case INI_FINAL_CLOCK:
      return parse_double(at, "Final_Clock", value, &o->final_clock);
    case INI_CYCLIC: o->cyclic = parse_bool(value); return true;
    case INI_SUBSET_START:
      return parse_frame(at, "Subset_Start_Frame", value, &o->subset_start);
    case INI_SUBSET_END:
      return parse_frame(at, "Subset_End_Frame", value, &o->subset_end);
    case INI_THREADS:
      return parse_int(at, "Work_Threads", value, 1, &o->threads);
    case INI_DECLARE: return add_declare(o, at, value);
    case INI_IGNORED: return true;
    }
  }
  warn(at, "unknown option '%s' ignored%s", key, "");
  return true;
}

/* KEY=VALUE: an INI option on the command line or in a file. */
static bool key_value(options *o, char *arg, const origin *at) {
  char *eq = strchr(arg, '=');
  *eq = '\0';
  char *key = arg, *value = eq + 1;
  size_t n = strlen(key);
  while (n && isspace((unsigned char)key[n - 1])) key[--n] = '\0';
  while (isspace((unsigned char)*value)) value++;
  n = strlen(value);
  while (n && isspace((unsigned char)value[n - 1])) value[--n] = '\0';
  return ini_option(o, key, value, at);
}

/* A line of an INI file: an option, switches, or the name of another INI
 * file; text after ';' is a comment. */
static bool ini_line(options *o, char *line, int depth, const origin *at) {
  char *semi = strchr(line, ';');
  if (semi) *semi = '\0';
  char *s = line;
  while (isspace((unsigned char)*s)) s++;
  size_t n = strlen(s);
  while (n && isspace((unsigned char)s[n - 1])) s[--n] = '\0';
  if (!*s) return true;
  if (*s == '+' || *s == '-') {
    bool ok = true;
    for (char *tok = strtok(s, " \t"); tok; tok = strtok(NULL, " \t"))
      ok = parse_switch(o, tok, at) && ok;
    return ok;
  }
  if (strchr(s, '=')) return key_value(o, s, at);
  return ini_file(o, s, depth + 1, at);
}

/* "file.ini", "file.ini[Section]", or "file" (".ini" assumed). */
static bool ini_file(options *o, const char *spec, int depth,
                     const origin *from) {
  if (depth > INI_MAX_DEPTH)
    return bad(from, "INI files nested more than 10 deep at '%s'%s", spec, "");
  char *path = xstrdup(spec), *section = NULL;
  char *br = strchr(path, '[');
  if (br && path[strlen(path) - 1] == ']') {
    *br = '\0';
    section = br + 1;
    section[strlen(section) - 1] = '\0';
  }
  FILE *fp = fopen(path, "r");
  if (!fp && !strchr(path, '.')) {
    char *with = xmalloc(strlen(path) + 5);
    sprintf(with, "%s.ini", path);
    free(path);
    path = with;
    section = NULL; /* the bracket, if any, was in the old buffer */
    fp = fopen(path, "r");
  }
  if (!fp) {
    bool r = bad(from, "cannot read INI file '%s': %s", path, strerror(errno));
    free(path);
    return r;
  }
  char line[4096];
  origin at = {path, 0};
  bool active = section == NULL, ok = true;
  while (fgets(line, sizeof line, fp)) {
    at.line++;
    char *s = line;
    while (isspace((unsigned char)*s)) s++;
    if (*s == '[') {
      char *end = strchr(s, ']');
      if (end) *end = '\0';
      active = section && !strcasecmp(s + 1, section);
      continue;
    }
    if (active) ok = ini_line(o, line, depth, &at) && ok;
  }
  fclose(fp);
  free(path);
  return ok;
}

static bool ends_with(const char *s, const char *suffix) {
  size_t n = strlen(s), m = strlen(suffix);
  return n >= m && !strcasecmp(s + n - m, suffix);
}

/* GNU long options.  Returns the number of arguments used (1 or 2), or 0
 * after an error. */
static int long_option(options *o, int argc, char **argv, int i) {
  const char *arg = argv[i] + 2;
  const char *eq = strchr(arg, '=');
  size_t n = eq ? (size_t)(eq - arg) : strlen(arg);
  static const char *const with_value[] = {
      "output",  "width",   "height",  "include-path", "threads",  "max-loop",
      "declare", "io-path", "samples", "accel",        "max-calls"};
  bool needs = false;
  for (size_t k = 0; k < sizeof with_value / sizeof *with_value; k++)
    if (strlen(with_value[k]) == n && !strncmp(arg, with_value[k], n))
      needs = true;
  const char *value = NULL;
  int used = 1;
  if (needs) {
    if (eq) {
      value = eq + 1;
    } else if (i + 1 < argc) {
      value = argv[i + 1];
      used = 2;
    } else {
      bad(NULL, "--%s needs a value%s", arg, "");
      return 0;
    }
  } else if (eq) {
    bad(NULL, "--%.*s takes no value", arg, "");
    return 0;
  }
#define IS(name) (strlen(name) == n && !strncmp(arg, name, n))
  bool ok = true;
  if (IS("output"))
    set_string(&o->output, value);
  else if (IS("width"))
    ok = parse_int(NULL, "--width", value, 1, &o->width);
  else if (IS("height"))
    ok = parse_int(NULL, "--height", value, 1, &o->height);
  else if (IS("include-path"))
    add_lib_path(o, value);
  else if (IS("io-path"))
    add_path(&o->io_paths, &o->n_io_paths, value);
  else if (IS("threads"))
    ok = parse_int(NULL, "--threads", value, 1, &o->threads);
  else if (IS("samples"))
    ok = parse_samples(o, value);
  else if (IS("accel")) {
    static const char *const kinds[] = {"bvh", "grid", "none"};
    o->accel = -1;
    for (int k = 0; k < 3; k++)
      if (!strcmp(value, kinds[k])) o->accel = k;
    ok = o->accel >= 0 ||
         bad(NULL, "--accel takes bvh, grid or none, not '%s'", value, "");
  } else if (IS("declare"))
    ok = add_declare(o, NULL, value);
  else if (IS("max-loop")) {
    int v;
    ok = parse_int(NULL, "--max-loop", value, 1, &v);
    o->loop_limit = v;
  } else if (IS("max-calls")) {
    int v;
    ok = parse_int(NULL, "--max-calls", value, 1, &v);
    o->call_limit = v;
  } else if (IS("quiet"))
    o->quiet = true;
  else if (IS("stats"))
    o->stats = true;
  else if (IS("parse-only"))
    o->parse_only = true;
  else if (IS("first-hit"))
    o->first_hit = true;
  else if (IS("aabb-only"))
    o->aabb_only = true;
  else if (IS("dump-ast"))
    o->dump_ast = true;
  else if (IS("no-templates"))
    o->no_templates = true;
  else if (IS("help"))
    o->help = true;
  else if (IS("version"))
    o->version = true;
  else {
    bad(NULL, "unknown option '%s' (try --help)", argv[i], "");
    return 0;
  }
#undef IS
  return ok ? used : 0;
}

options_status options_parse(options *o, int argc, char **argv) {
  bool ok = true;
  for (int i = 1; i < argc; i++) {
    char *arg = argv[i];
    if (arg[0] == '-' && arg[1] == '-' && arg[2]) {
      int used = long_option(o, argc, argv, i);
      if (!used) return OPTIONS_USAGE_ERROR;
      i += used - 1;
    } else if ((arg[0] == '+' || arg[0] == '-') && arg[1]) {
      ok = parse_switch(o, arg, NULL) && ok;
    } else if (strchr(arg, '=')) {
      char *copy = xstrdup(arg);
      ok = key_value(o, copy, NULL) && ok;
      free(copy);
    } else if (ends_with(arg, ".ini") || strchr(arg, '[')) {
      ok = ini_file(o, arg, 1, NULL) && ok;
    } else if (o->input && strcmp(o->input, arg) != 0) {
      /* POV-Ray takes the last one silently; two names are a mistake
         (`scry -o out.png scene.pov` names out.png as a scene) */
      ok = bad(NULL,
               "two scene files named, '%s' and '%s': scry renders one "
               "(+O<file> or --output FILE names the image)",
               o->input, arg);
    } else {
      set_string(&o->input, arg);
    }
  }
  if (!ok) return OPTIONS_USAGE_ERROR;
  return OPTIONS_OK;
}

void options_usage(FILE *out) {
  fputs(
      "usage: scry [options] SCENE\n"
      "\n"
      "Renders a POV-Ray 3.7 scene to a PNG image (SCENE's name with .png,\n"
      "in the current folder, unless +O says otherwise).\n"
      "\n"
      "POV-Ray switches and INI options (a povray command line works as it "
      "is):\n"
      "  +I<file>        scene file (Input_File_Name)\n"
      "  +O<file>        output PNG (Output_File_Name)\n"
      "  +W<n> +H<n>     image width and height (Width, Height); default "
      "800x600\n"
      "  +A[<t>] -A      anti-aliasing on (threshold t, default 0.3) or off\n"
      "                  (Antialias, Antialias_Threshold)\n"
      "  +AM<n>          sampling method (Sampling_Method): 1 resamples "
      "pixels\n"
      "                  that differ from their left or upper neighbour on an\n"
      "                  n x n grid; 2 subdivides pixels from their corners\n"
      "  +R<n>           anti-aliasing depth 1..9, default 3 "
      "(Antialias_Depth)\n"
      "  +J[<a>] -J      jitter samples (amount a, 0..1, default 1) or not\n"
      "                  (Jitter, Jitter_Amount); the same image on every run\n"
      "  +AG<g>          gamma of the colour comparison, default 2.5\n"
      "                  (Antialias_Gamma)\n"
      "  +L<path>        add an include folder (Library_Path); repeatable\n"
      "  +WT<n>          worker threads (Work_Threads); default one per core\n"
      "  +K<c>           the clock of one frame (Clock); clock_on is 1\n"
      "  +KFI<n> +KFF<n> an animation's first and last frames (Initial_Frame,\n"
      "                  Final_Frame), written as NAME01.png...; +KI<c> "
      "+KF<c>\n"
      "                  its clock at them (Initial_Clock, Final_Clock, "
      "default\n"
      "                  0 and 1), +KC cyclic (Cyclic_Animation), +SF<n> "
      "+EF<n>\n"
      "                  a subset of the frames (Subset_Start/End_Frame)\n"
      "  +V -V           print statistics (Verbose)\n"
      "  +D -D +FN       accepted: no display; PNG output\n"
      "  Declare=N=V     declare the float N with value V\n"
      "  FILE.ini        read options from an INI file (FILE.ini[Section])\n"
      "\n"
      "GNU options:\n"
      "  --output FILE          --width N      --height N\n"
      "  --include-path DIR     --threads N    --declare N=V\n"
      "  --samples N            N samples per pixel on a jittered square grid\n"
      "                         with a box filter, for reference images; N is\n"
      "                         rounded up to a square (10 takes 16); "
      "replaces\n"
      "                         +A\n"
      "  --io-path DIR          let #fopen use files in DIR too (repeatable)\n"
      "  --accel bvh|grid|none  find hits with the bounding hierarchy\n"
      "                         (default), a uniform grid, or by testing\n"
      "                         every object (to measure the others)\n"
      "  --first-hit            test camera rays only against the objects\n"
      "                         whose boxes cover their part of the image\n"
      "  --aabb-only            bound each object by its box alone, without\n"
      "                         the sphere or oriented box chosen for it (to\n"
      "                         measure them)\n"
      "  --quiet                no progress, no warnings\n"
      "  --stats                parse, build and render times; rays and tests\n"
      "  --parse-only           check the scene and exit\n"
      "  --dump-ast             print each statement's tree as it is "
      "evaluated\n"
      "  --no-templates         read every object statement token by token,\n"
      "                         also in loops and macros (to check that the\n"
      "                         templates change nothing)\n"
      "  --max-loop N           iterations allowed to one #while or #for\n"
      "  --max-calls N          macro calls allowed in one scene (default\n"
      "                         20000000)\n"
      "  --help, --version\n"
      "\n"
      "Exit status: 0 on success, 1 when the scene cannot be read, parsed or\n"
      "rendered or the image cannot be written, 2 for a wrong command line.\n",
      out);
}
