/* exact.c: exact answers (not yet implemented; see exact.h). */
#include "exact.h"

typedef int exact_placeholder;
