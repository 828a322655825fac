/* Solid noise and turbulence as POV-Ray 3.7 computes them, to the same
 * bits: its lattice, hash, table of random numbers (measured from POV-Ray,
 * noise_table.c), blend and order of sums, its three generators, and its
 * octave sums (turbulence: octaves, omega, lambda).  The wave centres of
 * ripples and waves are POV-Ray's too: its vector noise at <i, 0, 0>.
 * The random numbers of cells, crackle, facets and black_hole's
 * uncertainty are POV-Ray's too (noise_cell_value, noise_cell_nucleus,
 * noise_cell_rands).
 *
 * All functions are pure and thread-safe; noise_init() fills the tables
 * once and is called by the first user (it is cheap). */
#ifndef SCRY_TEXTURE_NOISE_H
#define SCRY_TEXTURE_NOISE_H

#include <stdint.h>

#include "math/vec.h"

/* POV-Ray's noise generators (global_settings noise_generator): 1 the
 * original, 2 the original with its range corrected (the default since
 * 3.5), 3 Perlin's improved noise. */
enum {
  NOISE_ORIGINAL = 1,
  NOISE_RANGE_CORRECTED = 2,
  NOISE_PERLIN = 3,
};
#define NOISE_DEFAULT_GENERATOR NOISE_RANGE_CORRECTED

/* Turbulence: the sum of `octaves` noise values, each at lambda times the
 * frequency and omega times the amplitude of the one before.  amount is
 * the displacement of a turbulence warp (POV-Ray's defaults: 6, 0.5, 2). */
typedef struct turb_params {
  vec3 amount;
  int octaves;
  double omega, lambda;
} turb_params;

#define TURB_OCTAVES_DEFAULT 6
#define TURB_OMEGA_DEFAULT   0.5
#define TURB_LAMBDA_DEFAULT  2.0
/* POV-Ray clips octaves to this range (more would add nothing visible) */
#define TURB_OCTAVES_MIN 1
#define TURB_OCTAVES_MAX 10

void noise_init(void);

/* Scalar noise in [0, 1] for the given generator. */
double noise_value(vec3 p, int generator);
/* Vector noise, each component in about [-1, 1], mean 0 (DNoise). */
vec3 noise_vector(vec3 p);
/* Scalar turbulence (Turbulence in POV-Ray). */
double noise_turbulence(vec3 p, const turb_params *t, int generator);
/* Vector turbulence (DTurbulence), the displacement of turbulence. */
vec3 noise_dturbulence(vec3 p, const turb_params *t);

/* POV-Ray's random numbers of the cell patterns: the value of integer
 * cell <ix, iy, iz> (cells), and its nucleus, a point in it (crackle,
 * facets). */
double noise_cell_value(int ix, int iy, int iz);
vec3 noise_cell_nucleus(int ix, int iy, int iz);
/* the three numbers in [0, 1) the nucleus adds (black_hole's uncertainty
 * moves each repeated hole by them, as POV-Ray does) */
void noise_cell_rands(int ix, int iy, int iz, double r[3]);

/* POV-Ray's wave shapes, used by the wave forms and several patterns:
 * cycloidal(v) is sin(2 pi v) computed on v's fraction, quantised as
 * POV-Ray quantises it; the triangle wave goes 0 -> 1 -> 0 over each
 * unit. */
double noise_cycloidal(double v);
double noise_triangle_wave(double v);

/* ripples and waves: the wave centres (unit vectors) and their relative
 * frequencies, both POV-Ray's (global_settings number_of_waves, default
 * 10). */
#define NOISE_WAVES_DEFAULT 10
#define NOISE_WAVES_MAX     256
vec3 noise_wave_source(int i);
double noise_wave_frequency(int i);

/* POV-Ray's table of 267 random numbers (noise_table.c, measured by
 * tests/tools/noise-table.sh), and the entry of it that the lattice point
 * <x, y, z> starts at (0..255), for that tool. */
#define NOISE_TABLE_SIZE 267
extern const double noise_pov_table[NOISE_TABLE_SIZE];
int noise_lattice_entry(int x, int y, int z);

#endif
