/* scene.c: scene files (not yet implemented). */
#include <stdio.h>

#include "cli.h"

int
scene_main(int argc, char **argv)
{
	(void)argc;
	(void)argv;
	fputs("raycalc: scene: not implemented yet\n", stderr);
	return 2;
}
