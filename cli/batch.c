/* batch.c: --batch (not yet implemented). */
#include <stdio.h>

#include "cli.h"

int
batch_main(int prim, const struct input *base, const struct opts *op)
{
	(void)prim;
	(void)base;
	(void)op;
	fputs("raycalc: --batch: not implemented yet\n", stderr);
	return 2;
}
