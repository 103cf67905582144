/* plausible.c -- does a profile look like a wheel or a rail in the local
 * convention (wheelrail/profile.h)?  Files from other tools come in other
 * units (metres, or SIMPACK's units.len.f set for them), upside down, mirrored,
 * or are simply the other kind; the contact search then runs on them and
 * gives numbers that are wrong without any error (conicity 0.000001 for a
 * wheel in metres).  These checks catch such files with a message that says
 * what looks wrong.
 *
 * The tests, on the points (the spline's extremes lie within a few microns
 * of them):
 *   extent   the width in y is WR_PLAUSIBLE_MIN_WIDTH ... WR_PLAUSIBLE_MAX_WIDTH
 *            (real wheels are ~135 mm wide, rail heads ~70 mm, measured
 *            rails down to ~40 mm);
 *   wheel    the flange tip (largest z) lies on the flange side (y < 0) and
 *            inside the data: both ends at least WR_PLAUSIBLE_DROP below it
 *            (the flange back and the field side fall away from it);
 *   rail     the crown (smallest z, the highest point) lies inside the data,
 *            both ends at least WR_PLAUSIBLE_DROP below it, and within
 *            WR_PLAUSIBLE_RAIL_TOP_Y of the origin (which is at the highest
 *            point of the inclined rail; measured rails are a few mm off).
 * The thresholds are far from every real profile of ../shared/data/profiles
 * (S1002, EN 15302 wheels A/B/H/I and rail A, UIC60, 60E1, a worn wheel and
 * rail: tests/profile/test_plausible.c) and from every wrong form above. */
#include <math.h>
#include <stdio.h>

#include "core/internal.h"
#include "profile/profile_internal.h"

#define WR_PLAUSIBLE_MIN_WIDTH 20e-3  /* [m] */
#define WR_PLAUSIBLE_MAX_WIDTH 400e-3 /* [m] */
#define WR_PLAUSIBLE_DROP 1e-3        /* [m] */
#define WR_PLAUSIBLE_RAIL_TOP_Y 25e-3 /* [m] */

static const char *kind_name(wr_profile_kind k) {
  return k == WR_PROFILE_WHEEL ? "wheel" : k == WR_PROFILE_RAIL ? "rail" : "profile";
}

wr_status wr_profile_check_plausible(const wr_profile *p, wr_profile_kind kind, const char *file,
                                     wr_error *err) {
  if (p == NULL || p->n < 2) {
    return wr_error_set(err, WR_EINVAL, file, 0, "no profile to check");
  }
  if (kind == WR_PROFILE_UNKNOWN) {
    kind = p->kind;
  }
  const char *what = kind_name(kind);
  size_t n = p->n, imax = 0, imin = 0;
  for (size_t i = 1; i < n; ++i) {
    imax = p->z[i] > p->z[imax] ? i : imax;
    imin = p->z[i] < p->z[imin] ? i : imin;
  }
  double width = p->y[n - 1] - p->y[0]; /* stored y-increasing */
  if (width < WR_PLAUSIBLE_MIN_WIDTH) {
    return wr_error_set(err, WR_EPROFILE, file, 0,
                        "implausible %s: only %.4g mm wide (real ones are %.0f ... %.0f mm): "
                        "lengths in metres? profile files are read in mm (SIMPACK: as "
                        "units.len.f says)",
                        what, width * 1e3, WR_PLAUSIBLE_MIN_WIDTH * 1e3,
                        WR_PLAUSIBLE_MAX_WIDTH * 1e3);
  }
  if (width > WR_PLAUSIBLE_MAX_WIDTH) {
    return wr_error_set(err, WR_EPROFILE, file, 0,
                        "implausible %s: %.4g mm wide (real ones are %.0f ... %.0f mm): lengths "
                        "in microns, or a SIMPACK file with units.len.f = 1 (metres) holding mm?",
                        what, width * 1e3, WR_PLAUSIBLE_MIN_WIDTH * 1e3,
                        WR_PLAUSIBLE_MAX_WIDTH * 1e3);
  }
  double zlo = p->z[0] < p->z[n - 1] ? p->z[0] : p->z[n - 1];
  double zhi = p->z[0] > p->z[n - 1] ? p->z[0] : p->z[n - 1];
  if (kind == WR_PROFILE_WHEEL) {
    double ytip = p->y[imax], ztip = p->z[imax];
    if (!(ytip < 0.0)) {
      return wr_error_set(err, WR_EPROFILE, file, 0,
                          "implausible wheel: its largest z (the flange tip) is at y = %.4g mm, "
                          "not on the flange side y < 0: upside down (z must grow toward the "
                          "flange tip) or mirrored (flange at y < 0)?",
                          ytip * 1e3);
    }
    if (!(ztip - zhi >= WR_PLAUSIBLE_DROP)) {
      return wr_error_set(err, WR_EPROFILE, file, 0,
                          "implausible wheel: its largest z (y = %.4g mm, z = %.4g mm) is at an "
                          "end of the data, where a wheel's flange tip lies inside (flange back "
                          "and tread fall away from it): a rail profile, or upside down?",
                          ytip * 1e3, ztip * 1e3);
    }
  } else if (kind == WR_PROFILE_RAIL) {
    double ytop = p->y[imin], ztop = p->z[imin];
    if (!(zlo - ztop >= WR_PLAUSIBLE_DROP)) {
      return wr_error_set(err, WR_EPROFILE, file, 0,
                          "implausible rail: its highest point (smallest z; y = %.4g mm) is at an "
                          "end of the data, where a rail's crown lies inside: a wheel profile, or "
                          "upside down (z must point down)?",
                          ytop * 1e3);
    }
    if (!(fabs(ytop) <= WR_PLAUSIBLE_RAIL_TOP_Y)) {
      return wr_error_set(
          err, WR_EPROFILE, file, 0,
          "implausible rail: its highest point is at y = %.4g mm, more than %.0f mm "
          "from the origin (the rail's origin is at its highest point): a wheel "
          "profile, or shifted?",
          ytop * 1e3, WR_PLAUSIBLE_RAIL_TOP_Y * 1e3);
    }
  }
  return WR_OK;
}
