/*
 * svg.h: --svg=FILE, the picture of one exercise (svg.c).  The
 * primitives' drawing hooks are in prim.h with the other hooks.
 */
#ifndef SVG_H
#define SVG_H

#include <stddef.h>

#include "cli.h"

/*
 * Draw the exercise ex (built and run with RC_NEED_EVERYTHING; its
 * primitive has an svg hook) into path: "-" is stdout; any other path
 * is written to a temporary file beside it and renamed, so that a
 * failed run leaves no partial file.  0, or -1 with a one-line message
 * in err.  The same exercise and options give the same bytes.
 */
int	svg_write(const struct exercise *ex, const struct opts *op,
	    const char *path, char *err, size_t n);

#endif
