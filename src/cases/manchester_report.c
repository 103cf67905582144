/* manchester_report.c -- the Manchester benchmark's report.md
 * (wheelrail/manchester.h): every item of table 6.3 per sub-case and model,
 * one row per position; the title, the section heads, the failure lines, the
 * timing table and the computer the times were measured on. */
#include <math.h>
#include <stdio.h>

#include "cases/manchester_internal.h"

/* Report section of one sub-case and model. */
void mb_report_rows(FILE *rp, const wr_load *L, int step, wr_status st, wr_normal_model m) {
  const wr_geom_state *s = wr_load_state(L);
  wr_load_info info;
  wr_load_get_info(L, &info);
  fprintf(rp, "| %d | %.1f | %.1f | %.4f | %.4f | %.4f |", step, s->y * 1e3, s->yaw * 1e3,
          s->roll * 1e3, s->dz * 1e3, s->delta_r * 1e3);
  for (int k = 0; k < 2; ++k) {
    int any = 0;
    for (int j = 0; j < wr_load_count(L, k); ++j) {
      const wr_patch *p = wr_load_patch(L, k, j);
      if (!(p->fn > 0.0)) {
        continue;
      }
      const wr_contact_point *c = &s->c[k][j];
      fprintf(rp, "%s%d: w(%.2f, %.2f) r(%.2f, %.2f) %.0f mrad, %.0f N, %.1f mm², %s, p0 %.0f MPa",
              any ? "<br>" : " ", j + 1, c->y_wheel * 1e3, c->z_wheel * 1e3, c->y_rail * 1e3,
              c->z_rail * 1e3, c->angle * 1e3, p->fn, p->area * 1e6,
              p->elliptic ? "elliptic" : "non-elliptic", p->p0 * 1e-6);
      if (p->elliptic) {
        fprintf(rp, ", a/b %.3f", p->a / p->b);
      }
      if (c->x * 1e3 > 0.05 || c->x * 1e3 < -0.05) {
        fprintf(rp, ", x %.2f mm", c->x * 1e3);
      }
      any = 1;
    }
    fprintf(rp, "%s |", any ? "" : " —");
  }
  if (wr_is_error(st) || st == WR_NOCONTACT) {
    fprintf(rp, " %s |\n", wr_strerror(st));
  } else {
    fprintf(rp, " %s |\n",
            info.balance == WR_LOAD_FULL ? (m == WR_NORMAL_HERTZ ? "statics" : "full")
                                         : "vertical only");
  }
}

void mb_report_rows_a2(FILE *rp, const wr_load *L, int step, wr_status ls,
                       const wr_rolling_result *rr, wr_status rs) {
  const wr_geom_state *s = wr_load_state(L);
  fprintf(rp, "| %d | %.1f | %.1f | %.6f |", step, s->y * 1e3, s->yaw * 1e3, rr->omega);
  for (int k = 0; k < 2; ++k) {
    int any = 0;
    for (int j = 0; j < wr_load_count(L, k) && !wr_is_error(ls) && !wr_is_error(rs); ++j) {
      const wr_rolling_contact *c = &rr->c[k][j];
      if (c->status == WR_NOCONTACT || wr_is_error(c->status)) {
        continue;
      }
      fprintf(rp,
              "%s%d: xi %.3e, eta %.3e, phi %.4f; Fx %.0f, Fy %.0f N, Mz %.3f N m; track (%.0f, "
              "%.0f, %.0f) N",
              any ? "<br>" : " ", j + 1, c->creep.xi, c->creep.eta, c->creep.phi, c->f.fx, c->f.fy,
              c->f.mz, c->f_track[0], c->f_track[1], c->f_track[2]);
      any = 1;
    }
    if (!any) {
      fprintf(rp, " %s",
              wr_is_error(ls)   ? wr_strerror(ls)
              : wr_is_error(rs) ? wr_strerror(rs)
                                : "—");
    }
    fprintf(rp, " |");
  }
  fputc('\n', rp);
}

void mb_computer(FILE *rp, const char *machine) {
  fprintf(rp, "## Computer\n\n");
  fputs(machine != NULL ? machine : "* machine: not described (wr_mb_options.machine not set)\n",
        rp);
  fprintf(rp,
          "* timing: CPU time of the process for the repeated runs (clock_gettime"
          "(CLOCK_PROCESS_CPUTIME_ID)), profiles and set-up excluded\n\n");
}

/* The report's title: the benchmark's data, how to read the tables, and the
 * creep table's check when it was built (table may be NULL). */
void mb_report_header(FILE *rp, const wr_profile *wheel, const wr_profile *rail,
                      const wr_mb_options *o, const wr_creeptable *table,
                      const wr_creeptable_errstat *terr) {
  fprintf(rp, "# Manchester contact benchmark, case A\n\n");
  fprintf(rp,
          "Wheel **%s**, rail **%s** (both sides); tape circle radius %.1f mm at %.1f mm from the "
          "flange back; flange-back spacing %.1f mm; gauge %.2f mm at %.1f mm below the top; "
          "axle load %.0f N at the axle centre; E = %.3g Pa, nu = %.3g; rigid wheelset and track, "
          "elastic contact. Case A-2: forward speed %.3g m/s, lateral and yaw velocities zero, "
          "free rolling, mu = %.3g.\n\n",
          o->wheel_name ? o->wheel_name : wr_profile_name(wheel),
          o->rail_name ? o->rail_name : wr_profile_name(rail), o->ws.tape_radius * 1e3,
          o->ws.tape_offset * 1e3, o->ws.flange_back_spacing * 1e3, o->tr.gauge * 1e3,
          o->tr.gauge_depth * 1e3, o->load, o->E, o->nu, o->speed, o->mu);
  fprintf(rp,
          "Coordinate systems and signs: docs/conventions.md. Positions w(y, z) on the wheel and "
          "r(y, z) on the rail are the contact points in the benchmark's local systems (mm); the "
          "contact angle is positive when the normal leans toward the track centre; "
          "x is the lead of the contact point relative to the wheel centre. Contact 1 is the "
          "initial (rigid) contact point of that wheel, higher numbers secondary points; a "
          "non-Hertzian patch that reaches another point takes it in. Balance: *full* = vertical "
          "force and roll moment about the axle centre in equilibrium, *vertical only* = no "
          "roll-moment equilibrium exists (steep flange contact: see docs/manchester.md), roll "
          "from the rigid contact; *statics* = the rigid points' forces from the statics of the "
          "rigid wheelset. Hertz and multi-Hertz pressures are ellipsoidal (elliptic patches); "
          "the semi-Hertzian and Kik–Piotrowski pressures are semi-elliptic strip by strip "
          "(non-elliptic patches; plots `<case>_<model>_<side>_patches.png`); the exact model "
          "(Kalker's boundary elements on the half-space, uniform grid of square elements) "
          "solves the pressure element by element from the profiles' gap, with the same load "
          "sharing (its patches are summarised row by row: a, b are half the extent of the "
          "contact area). Case A-2: "
          "creepages xi, eta, phi [1/m] at the contact point in the patch system; creep forces "
          "Fx, Fy [N] and spin moment Mz [N m] on the wheel in the patch system, and Fx, Fy "
          "resolved in the track system; the tangential stress distribution with adhesion and "
          "slip areas is computed by FASTSIM (`<case>_<normal>_fastsim_traction.csv`, plots) and "
          "by the exact theory (`<case>_<normal>_exact_traction.csv`: Kalker's steady rolling "
          "on the patch's pressure, for the non-exact normal models their pressure sampled on "
          "the grid); the closed-form laws give forces only.\n\n");
  if (table) {
    fprintf(rp,
            "Creep table (USETAB/DUVOROL idea): built from FASTSIM 20×20 over a/b = %.2g ... "
            "%.3g; interpolation error against FASTSIM on %d off-grid points: max %.4f, rms "
            "%.4f of mu N (force), max %.4f of mu N sqrt(ab) (spin moment).\n\n",
            MB_TABLE_RATIO_MIN, MB_TABLE_RATIO_MAX, terr->npts, terr->max_f, terr->rms_f,
            terr->max_m);
  }
}

void mb_report_section(FILE *rp, const mb_combo *cb) {
  if (cb->t < 0) {
    fprintf(rp, "## %s, %s\n\n", wr_mb_case_name(cb->c), wr_normal_model_name(cb->m));
    fprintf(rp,
            "| step | y [mm] | yaw [mrad] | roll [mrad] | dz [mm] | Δr [mm] | left wheel | right "
            "wheel | balance |\n");
    fprintf(rp, "|---|---|---|---|---|---|---|---|---|\n");
  } else {
    fprintf(rp, "## %s, %s + %s\n\n", wr_mb_case_name(cb->c), wr_normal_model_name(cb->m),
            wr_creep_model_name((wr_creep_model)cb->t));
    fprintf(rp, "| step | y [mm] | yaw [mrad] | Omega [rad/s] | left wheel | right wheel |\n");
    fprintf(rp, "|---|---|---|---|---|---|\n");
  }
}

void mb_report_failures(FILE *rp, int failures) {
  fputc('\n', rp);
  if (failures) {
    fprintf(rp, "%d position(s) failed (status columns of the CSV).\n\n", failures);
  }
}

/* The rows of the timing table: every timed combination. */
static void timing_rows(FILE *rp, const mb_timings *tm) {
  for (int c = 0; c < WR_MB_NCASES; ++c) {
    for (int m = 0; m <= WR_NORMAL_EXACT; ++m) {
      for (int t = 0; t <= WR_CREEP_NMODELS; ++t) {
        double ms = tm->ms[c][m][t];
        if (isfinite(ms)) {
          fprintf(rp, "| %s | %s | %s | %.3f | %.1f |\n", wr_mb_case_name((wr_mb_case)c),
                  wr_normal_model_name((wr_normal_model)m),
                  t == 0 ? "—" : wr_creep_model_name((wr_creep_model)(t - 1)), ms,
                  ms / (1000.0 * WR_MB_NPOS) * 1e6);
        }
      }
    }
  }
}

void mb_report_timing(FILE *rp, const wr_mb_options *o, const mb_timings *tm) {
  fprintf(rp, "## Computational time for 1000 runs\n\n");
  if (o->timing_runs == 0) {
    fprintf(rp, "Not timed (timing runs 0: `--runs 0`).\n");
  } else {
    fprintf(rp,
            "Each run solves the sub-case's 21 positions in order (rigid contact search, then the "
            "loaded wheelset with the model); measured over %d runs and scaled to 1000 "
            "(combinations with an exact model: over %d runs; element size %.3g mm, rolling "
            "step %.3g mm).\n\n",
            o->timing_runs,
            o->exact_timing_runs < o->timing_runs ? o->exact_timing_runs : o->timing_runs,
            o->exact_element * 1e3,
            (o->exact_rolling_step > 0.0 ? o->exact_rolling_step : o->exact_element) * 1e3);
    fprintf(rp,
            "| sub-case | normal model | tangential model | time for 1000 runs [s] | per position "
            "[us] |\n|---|---|---|---|---|\n");
    timing_rows(rp, tm);
  }
  fputc('\n', rp);
}
