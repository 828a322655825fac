/* POV-Ray's linear congruential generator, as its rand() streams and its
 * noise tables step it: state * 1812433253 + 12345, modulo 2^32. */
#ifndef SCRY_MATH_POVRAND_H
#define SCRY_MATH_POVRAND_H

#include <stdint.h>

static inline uint32_t pov_lcg_step(uint32_t state) {
  return state * 1812433253U + 12345U;
}

/* The 15-bit number POV-Ray's tables take from the next state. */
static inline unsigned pov_lcg_next15(uint32_t *state) {
  *state = pov_lcg_step(*state);
  return (*state >> 16) & 0x7FFF;
}

#endif
