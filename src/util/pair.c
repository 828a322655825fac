#include "util/pair.h"

#include <pthread.h>

void run_pair(void *(*fn)(void *), void *a, void *b, bool two) {
  pthread_t thread;
  bool threaded = two && pthread_create(&thread, NULL, fn, b) == 0;
  fn(a);
  if (threaded)
    pthread_join(thread, NULL);
  else
    fn(b);
}
