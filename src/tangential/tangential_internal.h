/* tangential_internal.h -- helpers shared by the tangential-contact sources
 * (not public). */
#ifndef WR_TANGENTIAL_INTERNAL_H
#define WR_TANGENTIAL_INTERNAL_H

#include "wheelrail/creep.h"

/* WR_EDOM unless G > 0 and nu finite (nu's range is checked by the table). */
wr_status wr_tang_check_material(const wr_material *m);

/* 1 when xi, eta, phi are finite. */
int wr_tang_creepage_ok(const wr_creepage *c);

/* Set all fields NaN (NULL is a no-op). */
void wr_tang_force_nan(wr_creep_force *out);

/* Kalker's linear law with given coefficients (no checks). */
void wr_tang_linear_eval(double a, double b, double G, const wr_kalker_coef *k,
                         const wr_creepage *c, wr_creep_force *out);

/* Common validation of the closed-form laws: pointers, a, b > 0, fn >= 0,
 * mu >= 0 finite, creepages finite, material; fills the coefficients.
 * Sets out NaN first. */
wr_status wr_tang_law_setup(double a, double b, double fn, const wr_material *m, double mu,
                            const wr_creepage *c, wr_creep_force *out, wr_kalker_coef *k);

#endif
