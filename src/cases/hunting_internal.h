/* cases/hunting_internal.h -- helpers shared by the hunting case's sources (not public). */
#ifndef WR_CASES_HUNTING_INTERNAL_H
#define WR_CASES_HUNTING_INTERNAL_H

#include "wheelrail/hunting.h"

/* wr_hunting_model_coef() without the range checks, for models already checked
 * (the solver's copy): the providers call it at every right-hand side. */
void wr_hunting_coef_fast(const wr_hunting_model *m, wr_hunting_coef *c);

#endif
