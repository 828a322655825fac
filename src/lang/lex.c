/* Decoding of number, name and string tokens from the file text. */
#include "lang/lex.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Powers of ten exactly representable in a double (10^22 is the largest),
 * for Clinger's fast path. */
static const double exact_pow10[] = {
    1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* Mantissas up to 2^53 are exact in a double. */
#define EXACT_MANTISSA (1ULL << 53)

/* A decimal literal with at most 19 significant digits and a small
 * exponent is converted exactly by one multiplication or division
 * (Clinger 1990); anything else goes to strtod, which is correctly
 * rounded.  Both give the double nearest to the literal. */
/* isdigit without the locale's table (lex_number is most of reading a
 * mesh2's numbers). */
static inline bool digit(char c) {
  return (unsigned char)(c - '0') < 10;
}

static const uint64_t pow10_u64[] = {1,      10,      100,      1000,     10000,
                                     100000, 1000000, 10000000, 100000000};

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
/* SWAR ("SIMD within a register") on the 8 bytes at s, the first in the
 * lowest byte: how many of them, from the first, are digits (0 to 8), and
 * the value of those digits in *val. */
#define ONES 0x0101010101010101ULL
static inline int digits8(const char *s, uint64_t *val) {
  uint64_t w;
  memcpy(&w, s, 8);
  uint64_t x = w ^ (ONES * '0'); /* a digit's byte is now its value */
  /* bit 7 of a byte is set when it is not 0-9: 0x76 takes 10 and more
     over 0x7f (within the byte, from its low 7 bits), and a byte that
     had bit 7 set keeps it */
  uint64_t not_digit =
      (((x & (ONES * 0x7f)) + ONES * 0x76) | x) & (ONES * 0x80);
  int k = not_digit ? __builtin_ctzll(not_digit) / 8 : 8;
  if (k == 0) {
    *val = 0;
    return 0;
  }
  /* the k digits moved up to the high bytes: the number 0...0d1..dk,
     with d1, the most significant, in the lowest of them */
  uint64_t v = x << (8 * (8 - k));
  /* pairs, then fours, then all eight: each lane's high half is the
     next digits, less significant, and no lane overflows (99, 9999) */
  v = (v * 10 + (v >> 8)) & 0x00ff00ff00ff00ffULL;
  v = (v * 100 + (v >> 16)) & 0x0000ffff0000ffffULL;
  v = (v * 10000 + (v >> 32)) & 0xffffffffULL;
  *val = v;
  return k;
}
#else
static inline int digits8(const char *s, uint64_t *val) {
  uint64_t v = 0;
  int k = 0;
  for (; k < 8 && digit(s[k]); k++) v = v * 10 + (uint64_t)(s[k] - '0');
  *val = v;
  return k;
}
#endif

/* The digits at s, added to *mant: their number.  Only for the first 19
 * digits of a literal, which cannot overflow it (more wrap around, and
 * the caller reads the literal again).  Reads up to 8 bytes past the
 * last digit (LEX_NUMBER_PAD). */
static inline int add_digits(const char *s, uint64_t *mant) {
  uint64_t m = *mant, v;
  int n = 0, k;
  do {
    k = digits8(s + n, &v);
    m = m * pow10_u64[k] + v;
    n += k;
  } while (k == 8);
  *mant = m;
  return n;
}

/* The exponent part at s, if there is one: adds it to *exp10 and returns
 * its end (else s). */
static const char *exponent(const char *s, int *exp10) {
  if (*s != 'e' && *s != 'E') return s;
  const char *e = s + 1;
  int sign = 1, ev = 0;
  if (*e == '+' || *e == '-') sign = *e++ == '-' ? -1 : 1;
  if (!digit(*e)) return s;
  for (; digit(*e); e++)
    if (ev < 10000) ev = ev * 10 + (*e - '0');
  *exp10 += sign * ev;
  return e;
}

/* The literal at p when it has more than 19 digits: converted exactly
 * while at most 19 of them are significant (leading zeros are not),
 * else by strtod. */
static double long_number(const char *p, size_t *len) {
  const char *s = p;
  uint64_t mant = 0;
  int digits = 0, exp10 = 0;
  bool exact = true;
  for (; digit(*s); s++) {
    if (digits < 19) {
      mant = mant * 10 + (uint64_t)(*s - '0');
      if (mant) digits++;
    } else {
      exact = false;
    }
  }
  if (*s == '.') {
    for (s++; digit(*s); s++) {
      if (digits < 19) {
        mant = mant * 10 + (uint64_t)(*s - '0');
        if (mant) digits++;
        exp10--;
      } else {
        exact = false;
      }
    }
  }
  s = exponent(s, &exp10);
  if (len) *len = (size_t)(s - p);
  if (exact && mant < EXACT_MANTISSA && exp10 >= -22 && exp10 <= 22) {
    double m = (double)mant;
    return exp10 >= 0 ? m * exact_pow10[exp10] : m / exact_pow10[-exp10];
  }
  return strtod(p, NULL);
}

/* Most literals have at most 19 digits in all, which the mantissa holds
 * without a check per digit (a mesh2's lists are millions of them); a
 * longer one is read again by long_number. */
double lex_number(const char *p, size_t *len) {
  uint64_t mant = 0;
  int n = add_digits(p, &mant), exp10 = 0;
  const char *s = p + n;
  if (*s == '.') {
    int frac = n < 19 ? add_digits(s + 1, &mant) : 20;
    n += frac;
    exp10 = -frac;
    s += 1 + frac;
  }
  if (n > 19) return long_number(p, len);
  s = exponent(s, &exp10);
  if (len) *len = (size_t)(s - p);
  if (mant < EXACT_MANTISSA && exp10 >= -22 && exp10 <= 22) {
    double m = (double)mant;
    return exp10 >= 0 ? m * exact_pow10[exp10] : m / exact_pow10[-exp10];
  }
  return strtod(p, NULL);
}

size_t lex_ident_len(const char *p) {
  size_t n = 0;
  while (isalnum((unsigned char)p[n]) || p[n] == '_') n++;
  return n;
}

/* POV-Ray's escapes: \n \t \r \f \b \a \v \\ \" \'.  A backslash before any
 * other character is an error in POV-Ray 3.7 as well. */
static int escape(char c) {
  switch (c) {
  case 'n': return '\n';
  case 't': return '\t';
  case 'r': return '\r';
  case 'f': return '\f';
  case 'b': return '\b';
  case 'a': return '\a';
  case 'v': return '\v';
  case '\\': return '\\';
  case '"': return '"';
  case '\'': return '\'';
  default: return -1;
  }
}

long lex_string(const char *p, char *out, size_t *literal_len, size_t *bad) {
  const char *s = p + 1;
  long n = 0;
  long result = 0;
  while (*s && *s != '"') {
    if (*s == '\\') {
      int c = escape(s[1]);
      if (c < 0 && result == 0) {
        *bad = (size_t)(s - p);
        result = -1;
      }
      out[n++] = (char)(c < 0 ? s[1] : c);
      s += 2;
    } else {
      out[n++] = *s++;
    }
  }
  out[n] = '\0';
  *literal_len = (size_t)(s - p) + (*s == '"');
  return result < 0 ? -1 : n;
}
