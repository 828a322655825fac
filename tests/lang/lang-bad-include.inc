// Helper for error-missing-include-nested: names a file that is not there.
#declare BeforeMissing = 1;
#include "lang-not-there.inc"
