// Helper for error-include-recursive: includes itself without end.
#include "lang-self.inc"
