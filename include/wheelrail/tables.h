/* wheelrail/tables.h -- tables of contact geometry over a range of positions,
 * and their CSV form (units in the column names: mm, mrad, 1pm = 1/m).
 *
 *   wr_geom_table t;
 *   wr_geom_table_compute(g, -0.010, 0.010, 0.0001, 0.0, NULL, NULL, &t);
 *   wr_geom_table_write_csv(&t, "geometry.csv", &err);
 *   wr_geom_table_free(&t);
 */
#ifndef WHEELRAIL_TABLES_H
#define WHEELRAIL_TABLES_H

#include <stddef.h>
#include <stdio.h>

#include "wheelrail/geometry.h"
#include "wheelrail/status.h"

/* Progress and cancellation: called after each step with the steps done and
 * the total; a non-zero return stops the computation (WR_EINTR). */
typedef int (*wr_progress_fn)(void *user, size_t done, size_t total);

typedef struct wr_geom_table {
  size_t n;          /* positions */
  wr_geom_state *st; /* state at each position */
  wr_status *status; /* status of each position's solve */
} wr_geom_table;

/* Rigid contact at y = y_from, y_from + step, ... up to y_to (inclusive within
 * step/1e6) [m], at yaw [rad].  Positions that fail keep their status in the
 * table (the computation goes on); WR_EINTR when progress asked to stop,
 * WR_EDOM for a bad range, WR_ENOMEM. */
wr_status wr_geom_table_compute(wr_geom *g, double y_from, double y_to, double step, double yaw,
                                wr_progress_fn progress, void *user, wr_geom_table *out);

/* The same for explicit (y[i], yaw[i]) pairs. */
wr_status wr_geom_table_compute_list(wr_geom *g, const double *y, const double *yaw, size_t n,
                                     wr_progress_fn progress, void *user, wr_geom_table *out);

void wr_geom_table_free(wr_geom_table *t);

/* One row per contact point: y_mm, yaw_mrad, side, contact (1 = primary),
 * roll_mrad, dz_mm, x_mm, y_wheel_mm, z_wheel_mm, y_rail_mm, z_rail_mm,
 * angle_mrad, rolling_radius_mm, delta_r_mm, then gap_mm, x_track_mm,
 * y_track_mm, z_track_mm, theta_mrad, k_wheel_lat_1pm, k_wheel_roll_1pm,
 * k_rail_lat_1pm, status, flange.  status is the position's wr_status (0 =
 * WR_OK, also on a flange tip: the geometry is valid); flange is where that
 * wheel's primary contact lies on its flange (wr_flange_zone_name: none,
 * climb = beyond the derailment limit, tip, over).  A position that failed
 * has one row with side, the numbers and flange empty and its status.
 * Written atomically. */
wr_status wr_geom_table_write_csv(const wr_geom_table *t, const char *path, wr_error *err);

/* Write the CSV header / the rows of one state to an open stream (for drivers
 * that add columns of their own; see wr_geom_table_write_csv for the columns). */
void wr_geom_csv_header(FILE *fp);
void wr_geom_csv_rows(FILE *fp, const wr_geom_state *st, wr_status status);

/* The name of a wr_flange_zone in the tables: "none", "climb", "tip", "over";
 * "?" for a value that is none of them. */
const char *wr_flange_zone_name(int zone);

/* The higher of the two wheels' flange zones of a state (WR_FLANGE_NONE when
 * neither wheel is on its flange past the steepest point). */
wr_flange_zone wr_geom_flange_worst(const wr_geom_state *st);

#endif
