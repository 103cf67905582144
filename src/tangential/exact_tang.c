/* exact_tang.c -- placeholder */
#include "normal/exact_internal.h"
const double *wr_exact_traction_x(const wr_exact *ws) { return ws->qx; }
