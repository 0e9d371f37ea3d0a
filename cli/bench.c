/* bench.c: raycalc bench (not yet implemented). */
#include <stdio.h>

#include "cli.h"

int
bench_main(int argc, char **argv)
{
	(void)argc;
	(void)argv;
	fputs("raycalc: bench: not implemented yet\n", stderr);
	return 2;
}
