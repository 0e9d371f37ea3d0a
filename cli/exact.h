/*
 * exact.h: exact answers for exam-style input (issue 6): rational
 * arithmetic and simplified square roots.  Not yet implemented.
 */
#ifndef EXACT_H
#define EXACT_H
#endif
