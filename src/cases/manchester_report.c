/* manchester_report.c -- the Manchester benchmark's report.md
 * (wheelrail/manchester.h): every item of table 6.3 per sub-case and model,
 * one row per position, and the computer the times were measured on. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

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
    fprintf(rp, " %s |\n", info.balance == WR_LOAD_FULL ? (m == WR_NORMAL_HERTZ ? "statics" : "full")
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
      fprintf(rp, "%s%d: xi %.3e, eta %.3e, phi %.4f; Fx %.0f, Fy %.0f N, Mz %.3f N m; track (%.0f, %.0f, %.0f) N",
              any ? "<br>" : " ", j + 1, c->creep.xi, c->creep.eta, c->creep.phi, c->f.fx, c->f.fy,
              c->f.mz, c->f_track[0], c->f_track[1], c->f_track[2]);
      any = 1;
    }
    if (!any) {
      fprintf(rp, " %s", wr_is_error(ls) ? wr_strerror(ls) : wr_is_error(rs) ? wr_strerror(rs) : "—");
    }
    fprintf(rp, " |");
  }
  fputc('\n', rp);
}

void mb_computer(FILE *rp) {
  char cpu[256] = "unknown";
  long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
  FILE *fp = fopen("/proc/cpuinfo", "r");
  if (fp) {
    char line[512];
    while (fgets(line, sizeof line, fp)) {
      if (strncmp(line, "model name", 10) == 0) {
        char *c = strchr(line, ':');
        if (c) {
          c += 2;
          c[strcspn(c, "\n")] = '\0';
          snprintf(cpu, sizeof cpu, "%s", c);
        }
        break;
      }
    }
    fclose(fp);
  }
  double mem = NAN;
  fp = fopen("/proc/meminfo", "r");
  if (fp) {
    char line[256];
    while (fgets(line, sizeof line, fp)) {
      long kb;
      if (sscanf(line, "MemTotal: %ld kB", &kb) == 1) {
        mem = (double)kb / (1024.0 * 1024.0);
        break;
      }
    }
    fclose(fp);
  }
  fprintf(rp, "## Computer\n\n");
  fprintf(rp, "* CPU: %s, %ld logical cores online; runs use one core (single thread)\n", cpu, ncpu);
  fprintf(rp, "* RAM: %.1f GiB\n", mem);
  fprintf(rp, "* program: wheelrail (C11 library and command-line tool), compiled with %s, flags \"%s\"\n",
#ifdef WR_COMPILER_ID
          WR_COMPILER_ID,
#else
          "unknown",
#endif
#ifdef WR_COMPILE_FLAGS
          WR_COMPILE_FLAGS
#else
          ""
#endif
  );
  fprintf(rp, "* timing: CPU time of the process for the repeated runs (clock_gettime"
              "(CLOCK_PROCESS_CPUTIME_ID)), profiles and set-up excluded\n\n");
}
