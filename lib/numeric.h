/* numeric.h: the quadratic's roots, shared by the kernels (not installed). */
#ifndef RC_NUMERIC_H
#define RC_NUMERIC_H

#include "internal.h"

int rc__quad_roots(xd A, xd B, xd C, xd disc, int kd, int sgn, int cz,
    xd t[2]);

int rc__quad_naive(double a, double b, double c, double disc,
    int stable_roots, double t[2]);
#endif
