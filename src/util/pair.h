/* Two pieces of work at once, on this thread and one more. */
#ifndef SCRY_UTIL_PAIR_H
#define SCRY_UTIL_PAIR_H

#include <stdbool.h>

/* Runs fn(b) on a thread of its own while this one runs fn(a), and waits
 * for it; one after the other when `two` is false or no thread can be
 * made.  fn's result is not used. */
void run_pair(void *(*fn)(void *), void *a, void *b, bool two);

#endif
