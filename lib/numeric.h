/* numeric.h: exact expansions and the quadratic, shared by the kernels (not installed). */
#ifndef RC_NUMERIC_H
#define RC_NUMERIC_H

#include "internal.h"

/* Capacity of an exact expansion; a longer one gives up (-1). */
#define RC_EXP_MAX 600

/* e += a*b exactly; returns the new length or -1. */
int rc__exp_add_prod(double *e, int n, double a, double b);
/* e += sign*f (sign is +1 or -1); returns the new length or -1. */
int rc__exp_add(double *e, int n, const double *f, int m, double sign);
/* h = e*f; returns the length of h or -1. */
int rc__exp_mul(const double *e, int n, const double *f, int m, double *h);
/* The value of an expansion, as an xd. */
xd rc__exp_to_xd(const double *e, int n);
/* Sign of an expansion (its largest component). */
int rc__exp_sign(const double *e, int n);

int rc__quad_roots(xd A, xd B, xd C, xd disc, int kd, int sgn, int cz,
    xd t[2]);



int rc__quad_naive(double a, double b, double c, double disc,
    int stable_roots, double t[2]);
#endif
