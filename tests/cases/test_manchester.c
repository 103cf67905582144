/* test_manchester.c -- the Manchester benchmark driver, case A-1
 * (wheelrail/manchester.h; [MCB-Spec] sec. 6.1, tables 6.2 and 6.3).
 *
 * wr_mb_run with the defaults (A1.1 and A1.2, hertz, multi-hertz, semi-hertz,
 * kik-piotrowski, S1002 / UIC60-MB generated) and timing_runs = 2 into a
 * scratch directory, then the outputs read back:
 *  - every file exists (<case>_<model>.csv, _patches.csv, wheel.txt, rail.txt,
 *    report.md), no temporary (*.tmp.*) is left;
 *  - the CSV header begins with exactly the columns of the benchmark outputs
 *    (table 6.3 as [MCB-Spec] lists them), each once; 21 steps per file, at the
 *    positions of table 6.2;
 *  - the rows against physics and their own definitions: the vertical
 *    components fn cos(angle) of each step add up to the axle load, a/b and
 *    p0 = 3 fn / (2 pi a b) of Hertz ellipses, a_over_b empty exactly where
 *    elliptic = 0, rolling radius = 460 mm + z_wheel, delta_r = r_left - r_right
 *    of the primary points, the strips of _patches.csv integrate to fn;
 *  - report.md: one section per sub-case x model with 21 rows, the timing
 *    table with a row each, the computer lines;
 *  - progress: monotone, ends at done == total;
 *  - interrupted via the progress callback: WR_EINTR, no report.md, no
 *    temporary, the unfinished CSV absent;
 *  - output failures: parent path a file, a read-only directory (not as
 *    root: root writes anyway), report.md that cannot be replaced: WR_EIO
 *    with a message naming the path;
 *  - option errors (WR_EDOM), case names and positions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "testutil.h"
#include "wheelrail/manchester.h"

#define WR_PI 3.14159265358979323846

static const char *const required[] = {"case",       "model",     "step",       "y_mm",
                                       "yaw_mrad",   "side",      "contact",    "roll_mrad",
                                       "dz_mm",      "x_mm",      "y_wheel_mm", "z_wheel_mm",
                                       "y_rail_mm",  "z_rail_mm", "angle_mrad", "rolling_radius_mm",
                                       "delta_r_mm", "fn_N",      "area_mm2",   "a_mm",
                                       "b_mm",       "a_over_b",  "p0_MPa",     "elliptic"};
#define NREQ ((int)(sizeof required / sizeof required[0]))
static const char *const models[4] = {"hertz", "multi-hertz", "semi-hertz", "kik-piotrowski"};
static const char *const cases[2] = {"A1.1", "A1.2"};

/* ---- small file helpers ---- */

static int exists(const char *dir, const char *name) {
  char path[2048];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return access(path, F_OK) == 0;
}

typedef struct text {
  char **line;
  int n;
} text;

static text read_text(const char *dir, const char *name) {
  char path[2048];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  text t = {NULL, 0};
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    return t;
  }
  char buf[8192];
  int cap = 0;
  while (fgets(buf, sizeof buf, fp)) {
    buf[strcspn(buf, "\r\n")] = '\0';
    if (t.n == cap) {
      cap = cap ? 2 * cap : 256;
      t.line = realloc(t.line, (size_t)cap * sizeof *t.line);
    }
    t.line[t.n] = malloc(strlen(buf) + 1);
    strcpy(t.line[t.n++], buf);
  }
  fclose(fp);
  return t;
}

static void free_text(text *t) {
  for (int i = 0; i < t->n; ++i) {
    free(t->line[i]);
  }
  free(t->line);
  t->line = NULL;
  t->n = 0;
}

/* Split a CSV line (no quoting in these files) into at most max fields, in a copy. */
static int split(const char *line, char *copy, size_t ncopy, char **f, int max) {
  snprintf(copy, ncopy, "%s", line);
  int n = 0;
  char *p = copy;
  while (n < max) {
    f[n++] = p;
    char *c = strchr(p, ',');
    if (c == NULL) {
      break;
    }
    *c = '\0';
    p = c + 1;
  }
  return n;
}

static int col(char **hdr, int nh, const char *name) {
  for (int i = 0; i < nh; ++i) {
    if (strcmp(hdr[i], name) == 0) {
      return i;
    }
  }
  return -1;
}

/* ---- progress callbacks ---- */

typedef struct prog {
  size_t last, total, stop_at;
  int calls, monotone;
} prog;

static int on_progress(void *user, size_t done, size_t total) {
  prog *p = user;
  p->monotone &= done >= p->last && (p->total == 0 || total == p->total);
  p->last = done;
  p->total = total;
  p->calls++;
  return p->stop_at && done >= p->stop_at;
}

/* ---- the checks of one CSV ---- */

static void check_csv(const char *dir, int c, int m, double W) {
  char name[256], what[400];
  snprintf(name, sizeof name, "%s_%s.csv", cases[c], models[m]);
  text t = read_text(dir, name);
  snprintf(what, sizeof what, "%s: readable, header and rows", name);
  if (!CHECK(what, t.n > 1)) {
    free_text(&t);
    return;
  }
  char hcopy[4096], *h[64];
  int nh = split(t.line[0], hcopy, sizeof hcopy, h, 64);
  int prefix = nh >= NREQ, once = 1;
  for (int i = 0; i < NREQ && prefix; ++i) {
    prefix = strcmp(h[i], required[i]) == 0;
  }
  for (int i = 0; i < nh; ++i) {
    for (int j = i + 1; j < nh; ++j) {
      once &= strcmp(h[i], h[j]) != 0;
    }
  }
  snprintf(what, sizeof what,
           "%s: header begins with the %d required columns in order, each once "
           "(%d more after them)",
           name, NREQ, nh - NREQ);
  CHECK(what, prefix && once);
  int istep = col(h, nh, "step"), iy = col(h, nh, "y_mm"), iyaw = col(h, nh, "yaw_mrad");
  int iside = col(h, nh, "side"), icon = col(h, nh, "contact"), izw = col(h, nh, "z_wheel_mm");
  int iang = col(h, nh, "angle_mrad"), irr = col(h, nh, "rolling_radius_mm");
  int idr = col(h, nh, "delta_r_mm"), ifn = col(h, nh, "fn_N"), iarea = col(h, nh, "area_mm2");
  int ia = col(h, nh, "a_mm"), ib = col(h, nh, "b_mm"), iab = col(h, nh, "a_over_b");
  int ip0 = col(h, nh, "p0_MPa"), iell = col(h, nh, "elliptic"), ist = col(h, nh, "status");
  if (!prefix) {
    free_text(&t);
    return;
  }
  int seen[WR_MB_NPOS] = {0}, fields_ok = 1, names_ok = 1, pos_ok = 1, ab_empty_ok = 1;
  int status_ok = 1;
  double vert[WR_MB_NPOS] = {0}, sumfn[WR_MB_NPOS] = {0}, rr1[WR_MB_NPOS][2], dr[WR_MB_NPOS];
  double w_ab = 0.0, w_p0 = 0.0, w_area = 0.0, w_rr = 0.0;
  for (int k = 0; k < WR_MB_NPOS; ++k) {
    rr1[k][0] = rr1[k][1] = dr[k] = NAN;
  }
  for (int r = 1; r < t.n; ++r) {
    char copy[4096], *f[64];
    int nf = split(t.line[r], copy, sizeof copy, f, 64);
    if (nf != nh) {
      fields_ok = 0;
      continue;
    }
    names_ok &= strcmp(f[0], cases[c]) == 0 && strcmp(f[1], models[m]) == 0 &&
                (strcmp(f[iside], "left") == 0 || strcmp(f[iside], "right") == 0);
    int k = atoi(f[istep]);
    if (k < 0 || k >= WR_MB_NPOS) {
      pos_ok = 0;
      continue;
    }
    seen[k] = 1;
    double y, yaw;
    wr_mb_position((wr_mb_case)c, k, &y, &yaw);
    pos_ok &= fabs(atof(f[iy]) - y * 1e3) < 1e-9 && fabs(atof(f[iyaw]) - yaw * 1e3) < 1e-9;
    status_ok &= ist < 0 || strcmp(f[ist], "0") == 0;
    int ell = strcmp(f[iell], "1") == 0;
    ab_empty_ok &= (f[iab][0] == '\0') == !ell && (ell || strcmp(f[iell], "0") == 0);
    double fn = atof(f[ifn]), a = atof(f[ia]), b = atof(f[ib]);
    vert[k] += fn * cos(atof(f[iang]) * 1e-3);
    sumfn[k] += fn;
    if (ell) {
      w_ab = fmax(w_ab, fabs(atof(f[iab]) - a / b) / (a / b));
      w_p0 = fmax(w_p0, fabs(atof(f[ip0]) - 1.5 * fn / (WR_PI * a * b)) / atof(f[ip0]));
      w_area = fmax(w_area, fabs(atof(f[iarea]) - WR_PI * a * b) / atof(f[iarea]));
    }
    w_rr = fmax(w_rr, fabs(atof(f[irr]) - (460.0 + atof(f[izw]))));
    int sd = strcmp(f[iside], "right") == 0;
    if (strcmp(f[icon], "1") == 0) {
      rr1[k][sd] = atof(f[irr]);
    }
    dr[k] = atof(f[idr]);
  }
  int all = 1;
  double w_vert = 0.0, w_dr = 0.0;
  for (int k = 0; k < WR_MB_NPOS; ++k) {
    all &= seen[k];
    w_vert = fmax(w_vert, fabs(vert[k] - W) / W);
    if (isfinite(rr1[k][0]) && isfinite(rr1[k][1])) {
      w_dr = fmax(w_dr, fabs(dr[k] - (rr1[k][0] - rr1[k][1])));
    }
  }
  snprintf(what, sizeof what, "%s: every row has the header's %d fields", name, nh);
  CHECK(what, fields_ok);
  snprintf(what, sizeof what, "%s: case, model, side columns", name);
  CHECK(what, names_ok);
  snprintf(what, sizeof what, "%s: steps 0..20 all present (21 positions), y and yaw of table 6.2",
           name);
  CHECK(what, all && pos_ok);
  snprintf(what, sizeof what, "%s: every position solved (status 0)", name);
  CHECK(what, status_ok);
  snprintf(what, sizeof what, "%s: a_over_b empty exactly where elliptic = 0", name);
  CHECK(what, ab_empty_ok);
  snprintf(what, sizeof what,
           "%s: per step, sum fn cos(angle) = axle load (equilibrium 1e-6 W; "
           "printed to 9 digits): max rel. error",
           name);
  CHECK_NEAR(what, w_vert, 0.0, 2e-6);
  snprintf(what, sizeof what,
           "%s: rolling radius = 460 mm + z_wheel [mm] (radius printed to 9 digits: "
           "6 decimals, 5e-7)",
           name);
  CHECK_NEAR(what, w_rr, 0.0, 1e-6);
  snprintf(what, sizeof what,
           "%s: delta_r = r_left - r_right of the primary points [mm] (two "
           "radii rounded to 5e-7 each)",
           name);
  CHECK_NEAR(what, w_dr, 0.0, 1.5e-6);
  if (m <= 1) {
    snprintf(what, sizeof what,
             "%s: Hertz ellipses: a_over_b = a/b, area = pi a b, "
             "p0 = 3 fn / (2 pi a b) (9 printed digits): max rel. error",
             name);
    CHECK_NEAR(what, fmax(w_ab, fmax(w_area, w_p0)), 0.0, 1e-7);
  }
  free_text(&t);

  /* the strips of _patches.csv integrate to the patch force: pi/2 pm l du */
  snprintf(name, sizeof name, "%s_%s_patches.csv", cases[c], models[m]);
  t = read_text(dir, name);
  snprintf(what, sizeof what,
           "%s: header case,model,step,side,contact,u_mm,du_mm,xl_mm,xr_mm,"
           "pmax_MPa",
           name);
  CHECK(what,
        t.n > 1 &&
            strcmp(t.line[0], "case,model,step,side,contact,u_mm,du_mm,xl_mm,xr_mm,pmax_MPa") == 0);
  double sumf[WR_MB_NPOS] = {0};
  for (int r = 1; r < t.n; ++r) {
    char copy[1024], *f[16];
    if (split(t.line[r], copy, sizeof copy, f, 16) != 10) {
      continue;
    }
    int k = atoi(f[2]);
    if (k >= 0 && k < WR_MB_NPOS) {
      double l = 0.5 * (atof(f[8]) - atof(f[7]));
      sumf[k] += 0.5 * WR_PI * atof(f[9]) * l * atof(f[6]); /* MPa mm^2 = N */
    }
  }
  free_text(&t);
  double w_int = 0.0;
  for (int k = 0; k < WR_MB_NPOS; ++k) {
    w_int = fmax(w_int, fabs(sumf[k] - sumfn[k]) / sumfn[k]);
  }
  /* strip models: the patch is its strips (exact up to the 6 printed
   * digits); Hertz: 48 strips across the ellipse, midpoint rule ~2e-4 */
  snprintf(what, sizeof what,
           "%s: strips integrate to the step's total fn of the CSV: max rel. "
           "error",
           name);
  CHECK_NEAR(what, w_int, 0.0, m <= 1 ? 1e-3 : 1e-5);
}

static void check_report(const char *dir, int runs) {
  text t = read_text(dir, "report.md");
  if (!CHECK("report.md readable", t.n > 0)) {
    return;
  }
  char what[300];
  for (int c = 0; c < 2; ++c) {
    for (int m = 0; m < 4; ++m) {
      char sect[128], trow[128];
      snprintf(sect, sizeof sect, "## %s, %s", cases[c], models[m]);
      snprintf(trow, sizeof trow, "| %s | %s | — | ", cases[c], models[m]);
      int found = -1, rows = 0, timing = 0;
      for (int i = 0; i < t.n; ++i) {
        if (strcmp(t.line[i], sect) == 0) {
          found = i;
        }
        if (strncmp(t.line[i], trow, strlen(trow)) == 0) {
          double s, us;
          timing +=
              sscanf(t.line[i] + strlen(trow), "%lf | %lf |", &s, &us) == 2 && s > 0.0 && us > 0.0;
        }
      }
      for (int i = found + 1; found >= 0 && i < t.n && strncmp(t.line[i], "## ", 3) != 0; ++i) {
        int step;
        rows += sscanf(t.line[i], "| %d |", &step) == 1;
      }
      snprintf(what, sizeof what, "report.md: section \"%s\" with 21 position rows (got %d)", sect,
               rows);
      CHECK(what, found >= 0 && rows == WR_MB_NPOS);
      snprintf(what, sizeof what, "report.md: timing row for %s, %s (positive times)", cases[c],
               models[m]);
      CHECK(what, timing == 1);
    }
  }
  int timing_sect = 0, computer = 0, cpu = 0, ram = 0, prog_line = 0, tline = 0, over = 0;
  char over_s[64];
  snprintf(over_s, sizeof over_s, "measured over %d runs", runs);
  for (int i = 0; i < t.n; ++i) {
    timing_sect += strcmp(t.line[i], "## Computational time for 1000 runs") == 0;
    computer += strcmp(t.line[i], "## Computer") == 0;
    cpu += strncmp(t.line[i], "* CPU: ", 7) == 0;
    ram += strncmp(t.line[i], "* RAM: ", 7) == 0;
    prog_line += strncmp(t.line[i], "* program: ", 11) == 0;
    tline += strncmp(t.line[i], "* timing: ", 10) == 0;
    over += strstr(t.line[i], over_s) != NULL;
  }
  CHECK("report.md: the timing section (table 6.3: time for 1000 runs), once", timing_sect == 1);
  snprintf(what, sizeof what, "report.md: says the times were %s", over_s);
  CHECK(what, over == 1);
  int given = 0;
  for (int i = 0; i < t.n; ++i) {
    given += strcmp(t.line[i], "* CPU: test CPU, 2 logical cores online") == 0;
  }
  CHECK("report.md: computer section with CPU, RAM, program and timing lines (table 6.3)",
        computer == 1 && cpu == 1 && ram == 1 && prog_line == 1 && tline == 1);
  CHECK("report.md: the caller's machine description printed as given", given == 1);
  free_text(&t);
}

int main(void) {
  wr_error err;
  wr_profile *w = NULL, *r = NULL;
  if (!wr_test_benchmark_profiles(&w, &r)) {
    return wr_test_done();
  }
  const char *tmp = wr_test_tmpdir();
  char dir[1024];

  /* ---- names and positions ---- */
  {
    wr_mb_case c;
    CHECK("case names", strcmp(wr_mb_case_name(WR_MB_A11), "A1.1") == 0 &&
                            strcmp(wr_mb_case_name(WR_MB_A12), "A1.2") == 0 &&
                            strcmp(wr_mb_case_name(WR_MB_NCASES), "unknown") == 0);
    CHECK_STATUS("parse A1.2", wr_mb_case_parse("A1.2", &c), WR_OK);
    CHECK("  -> WR_MB_A12", c == WR_MB_A12);
    CHECK_STATUS("parse A3.1 -> WR_EINVAL", wr_mb_case_parse("A3.1", &c), WR_EINVAL);
    double y, yaw;
    wr_mb_position(WR_MB_A12, 20, &y, &yaw);
    CHECK("A1.2 step 20: y = 10 mm, yaw = -24 mrad (table 6.2: all negative)",
          fabs(y - 0.010) < 1e-15 && fabs(yaw + 0.024) < 1e-15);
    wr_mb_position(WR_MB_A11, 7, &y, &yaw);
    CHECK("A1.1 step 7: y = 3.5 mm, no yaw", fabs(y - 0.0035) < 1e-15 && yaw == 0.0);
  }

  /* ---- the full run ---- */
  wr_mb_options o;
  wr_mb_options_default(&o);
  CHECK(
      "defaults: A1.1, A1.2, A2.1, A2.2, all five normal and seven tangential models, 20 kN, E = "
      "2.1e11, nu = 0.28, "
      "V = 2 m/s, mu = 0.3, 1000 runs",
      o.cases == 15u && o.normal == 31u && o.tangential == 127u && o.load == 20e3 &&
          o.E == 2.1e11 && o.nu == 0.28 && o.speed == 2.0 && o.mu == 0.3 && o.timing_runs == 1000 &&
          o.exact_timing_runs == 20 && o.exact_element == 0.2e-3 && o.exact_rolling_step == 0.0 &&
          o.machine == NULL);
  /* the caller describes the machine (the CLI reads it: cli/machine.c) */
  o.machine =
      "* CPU: test CPU, 2 logical cores online\n* RAM: 1.0 GiB\n* program: wheelrail test\n";
  o.cases = 3u;   /* case A-1 here; case A-2 has its own checks */
  o.normal = 15u; /* the exact model has its own checks */
  o.timing_runs = 2;
  snprintf(dir, sizeof dir, "%s/mb", tmp);
  prog pg = {0, 0, 0, 0, 1};
  if (CHECK_STATUS("wr_mb_run, defaults, 2 timing runs",
                   wr_mb_run(w, r, &o, dir, on_progress, &pg, &err), WR_OK)) {
    size_t total = 2 * 4 * WR_MB_NPOS * (1 + 2);
    CHECK("progress: monotone, same total, ends at done = total = 2 x 4 x 21 x 3",
          pg.monotone && pg.last == total && pg.total == total);
    int all = exists(dir, "wheel.txt") && exists(dir, "rail.txt") && exists(dir, "report.md");
    for (int c = 0; c < 2; ++c) {
      for (int m = 0; m < 4; ++m) {
        char name[256];
        snprintf(name, sizeof name, "%s_%s.csv", cases[c], models[m]);
        all &= exists(dir, name);
        snprintf(name, sizeof name, "%s_%s_patches.csv", cases[c], models[m]);
        all &= exists(dir, name);
      }
    }
    CHECK("all files exist: 8 CSV, 8 patch CSV, wheel.txt, rail.txt, report.md", all);
    CHECK("no temporary (*.tmp.*) left", wr_test_count_tmp(dir) == 0);
    for (int c = 0; c < 2; ++c) {
      for (int m = 0; m < 4; ++m) {
        check_csv(dir, c, m, o.load);
      }
    }
    check_report(dir, 2);
  }

  /* ---- a selection: only those files ---- */
  {
    wr_mb_options s;
    wr_mb_options_default(&s);
    s.cases = 1u << WR_MB_A12;
    s.normal = 1u << WR_NORMAL_SEMI_HERTZ;
    s.timing_runs = 0;
    snprintf(dir, sizeof dir, "%s/sel", tmp);
    CHECK_STATUS("wr_mb_run, A1.2 semi-hertz only, no timing",
                 wr_mb_run(w, r, &s, dir, NULL, NULL, &err), WR_OK);
    CHECK("  writes A1.2_semi-hertz.csv, not A1.1_* nor other models",
          exists(dir, "A1.2_semi-hertz.csv") && !exists(dir, "A1.1_semi-hertz.csv") &&
              !exists(dir, "A1.2_hertz.csv"));
    text t = read_text(dir, "report.md");
    int sect = 0, trows = 0;
    for (int i = 0; i < t.n; ++i) {
      sect += strncmp(t.line[i], "## A1.", 6) == 0;
      trows += strncmp(t.line[i], "| A1.", 5) == 0;
    }
    CHECK("  report.md: one section, no timing rows (0 runs)", sect == 1 && trows == 0);
    int undescribed = 0, cpu = 0;
    for (int i = 0; i < t.n; ++i) {
      undescribed += strncmp(t.line[i], "* machine: not described", 24) == 0;
      cpu += strncmp(t.line[i], "* CPU: ", 7) == 0;
    }
    CHECK(
        "  report.md: no machine given -> \"not described\", no CPU line (the library reads none)",
        undescribed == 1 && cpu == 0);
    free_text(&t);
  }

  /* ---- case A-2: multi-Hertz and exact normal, FASTSIM and exact creep ---- */
  {
    wr_mb_options s;
    wr_mb_options_default(&s);
    s.cases = (1u << WR_MB_A21) | (1u << WR_MB_A22);
    s.normal = (1u << WR_NORMAL_MULTI_HERTZ) | (1u << WR_NORMAL_EXACT);
    s.tangential = (1u << WR_CREEP_FASTSIM) | (1u << WR_CREEP_EXACT);
    s.timing_runs = 0;
    snprintf(dir, sizeof dir, "%s/a2", tmp);
    CHECK_STATUS("wr_mb_run, A2.1 + A2.2, multi-hertz/exact x fastsim/exact",
                 wr_mb_run(w, r, &s, dir, NULL, NULL, &err), WR_OK);
    static const char *const a2c[2] = {"A2.1", "A2.2"}, *const nm[2] = {"multi-hertz", "exact"},
                             *const tm[2] = {"fastsim", "exact"};
    const char *a2cols[] = {"omega_rad_s", "xi",    "eta",        "phi_1pm",    "fx_N",
                            "fy_N",        "mz_Nm", "fx_track_N", "fy_track_N", "fz_track_N"};
    for (int c = 0; c < 2; ++c) {
      for (int m = 0; m < 2; ++m) {
        /* per row: forces of the two creep models on the same patches */
        double fxs[2][WR_MB_NPOS][2][4], fys[2][WR_MB_NPOS][2][4];
        memset(fxs, 0, sizeof fxs);
        memset(fys, 0, sizeof fys);
        for (int t = 0; t < 2; ++t) {
          char name[256], what[400];
          snprintf(name, sizeof name, "%s_%s_%s_traction.csv", a2c[c], nm[m], tm[t]);
          snprintf(what, sizeof what, "%s written", name);
          CHECK(what, exists(dir, name));
          snprintf(name, sizeof name, "%s_%s_%s.csv", a2c[c], nm[m], tm[t]);
          text tx = read_text(dir, name);
          snprintf(what, sizeof what, "%s: readable", name);
          if (!CHECK(what, tx.n > 1)) {
            free_text(&tx);
            continue;
          }
          char hcopy[4096], *h[64];
          int nh = split(tx.line[0], hcopy, sizeof hcopy, h, 64), have = 1;
          for (size_t i = 0; i < sizeof a2cols / sizeof a2cols[0]; ++i) {
            have &= col(h, nh, a2cols[i]) >= 0;
          }
          snprintf(what, sizeof what, "%s: the A-2 columns", name);
          CHECK(what, have);
          int istep = col(h, nh, "step"), iside = col(h, nh, "side"), icon = col(h, nh, "contact");
          int ifn = col(h, nh, "fn_N"), ifx = col(h, nh, "fx_N"), ify = col(h, nh, "fy_N");
          int itx = col(h, nh, "fx_track_N"), ity = col(h, nh, "fy_track_N"),
              itz = col(h, nh, "fz_track_N"), iang = col(h, nh, "angle_mrad");
          double wsat = 0.0, wrot = 0.0;
          int rows = 0;
          for (int rr = 1; rr < tx.n && have; ++rr) {
            char copy[4096], *f[64];
            if (split(tx.line[rr], copy, sizeof copy, f, 64) != nh) {
              continue;
            }
            double fn = atof(f[ifn]), fx = atof(f[ifx]), fy = atof(f[ify]);
            if (!(fn > 0.0)) {
              continue;
            }
            rows++;
            wsat = fmax(wsat, hypot(fx, fy) / (s.mu * fn) - 1.0);
            double ft = sqrt(pow(atof(f[itx]), 2) + pow(atof(f[ity]), 2) + pow(atof(f[itz]), 2));
            wrot = fmax(wrot, fabs(ft - hypot(fx, fy)));
            int st = atoi(f[istep]), sd = strcmp(f[iside], "right") == 0, cn = atoi(f[icon]) - 1;
            if (st >= 0 && st < WR_MB_NPOS && cn >= 0 && cn < 4 && fabs(atof(f[iang])) < 200.0) {
              fxs[t][st][sd][cn] = fx;
              fys[t][st][sd][cn] = fy;
            }
          }
          /* FASTSIM bounds every element's traction by mu p, so the total
           * by mu times its own quadrature of the pressure (within 0.5 % of fn) */
          snprintf(what, sizeof what, "%s: %d loaded rows, |(fx, fy)| <= mu fn (%s)", name, rows,
                   t == 0 ? "0.5 %" : "1e-6");
          CHECK(what, rows >= 2 * WR_MB_NPOS && wsat <= (t == 0 ? 5e-3 : 1e-6));
          snprintf(what, sizeof what,
                   "%s: the track-system force has the patch force's magnitude [N]", name);
          CHECK_NEAR(what, wrot, 0.0, 1e-3);
          free_text(&tx);
        }
        /* the primary tread patches (contact angle < 0.2 rad): exact and
         * FASTSIM within 0.15 mu N; in flange contact the spin is large
         * (phi sqrt(ab) ~ 5) and FASTSIM's lateral spin force is 20-30 % low
         * against the exact theory, a known limitation of the simplified
         * theory, not checked here */
        double d = 0.0;
        for (int st = 0; st < WR_MB_NPOS; ++st) {
          for (int sd = 0; sd < 2; ++sd) {
            d = fmax(d, hypot(fxs[0][st][sd][0] - fxs[1][st][sd][0],
                              fys[0][st][sd][0] - fys[1][st][sd][0]));
          }
        }
        char what[200];
        snprintf(what, sizeof what,
                 "%s %s: exact vs FASTSIM creep force on the primary patches [N]", a2c[c], nm[m]);
        CHECK_NEAR(what, d, 0.0, 0.15 * s.mu * 0.5 * s.load * 1.7);
      }
    }
  }

  /* ---- interrupted ---- */
  {
    wr_mb_options s;
    wr_mb_options_default(&s);
    s.timing_runs = 2;
    snprintf(dir, sizeof dir, "%s/intr", tmp);
    /* hertz, A1.1 takes ticks 1 .. 63; stop inside multi-hertz's first pass */
    prog p = {0, 0, 80, 0, 1};
    CHECK_STATUS("interrupted at progress 80 -> WR_EINTR",
                 wr_mb_run(w, r, &s, dir, on_progress, &p, &err), WR_EINTR);
    CHECK("  the error report says WR_EINTR", err.status == WR_EINTR);
    CHECK("  no report.md", !exists(dir, "report.md"));
    CHECK("  no temporary (*.tmp.*) left", wr_test_count_tmp(dir) == 0);
    CHECK("  the unfinished A1.1_multi-hertz.csv and its patches absent",
          !exists(dir, "A1.1_multi-hertz.csv") && !exists(dir, "A1.1_multi-hertz_patches.csv"));
    CHECK("  nothing of the later models/cases",
          !exists(dir, "A1.1_semi-hertz.csv") && !exists(dir, "A1.2_hertz.csv"));
    snprintf(dir, sizeof dir, "%s/intr2", tmp);
    p = (prog){0, 0, 30, 0, 1}; /* inside hertz's timing runs */
    CHECK_STATUS("interrupted during the timing runs -> WR_EINTR",
                 wr_mb_run(w, r, &s, dir, on_progress, &p, &err), WR_EINTR);
    CHECK("  no report.md, no temporary", !exists(dir, "report.md") && wr_test_count_tmp(dir) == 0);
  }

  /* ---- output failures ---- */
  {
    wr_mb_options s;
    wr_mb_options_default(&s);
    s.cases = 1u << WR_MB_A11;
    s.normal = 1u << WR_NORMAL_HERTZ;
    s.timing_runs = 0;
    char file[1100], bad[1200], msg[1400];
    snprintf(file, sizeof file, "%s/plainfile", tmp);
    FILE *fp = fopen(file, "w");
    fputs("x\n", fp);
    fclose(fp);
    snprintf(bad, sizeof bad, "%s/sub", file);
    wr_error_clear(&err);
    CHECK_STATUS("output dir whose parent is a file -> WR_EIO",
                 wr_mb_run(w, r, &s, bad, NULL, NULL, &err), WR_EIO);
    wr_error_format(&err, msg, sizeof msg);
    printf("     message: %s\n", msg);
    CHECK("  the message names the path", strstr(msg, "plainfile") != NULL);

    /* report.md cannot be replaced: a directory of that name (fails for root too) */
    snprintf(dir, sizeof dir, "%s/blocked", tmp);
    snprintf(bad, sizeof bad, "%s/report.md/keep", dir);
    mkdir(dir, 0777);
    snprintf(file, sizeof file, "%s/report.md", dir);
    mkdir(file, 0777);
    fp = fopen(bad, "w");
    if (fp) {
      fclose(fp);
    }
    wr_error_clear(&err);
    CHECK_STATUS("report.md is a non-empty directory: cannot rename over it -> WR_EIO",
                 wr_mb_run(w, r, &s, dir, NULL, NULL, &err), WR_EIO);
    wr_error_format(&err, msg, sizeof msg);
    printf("     message: %s\n", msg);
    CHECK("  the message names report.md", strstr(msg, "report.md") != NULL);
    CHECK("  no temporary left", wr_test_count_tmp(dir) == 0);

    if (geteuid() != 0) {
      snprintf(dir, sizeof dir, "%s/readonly", tmp);
      mkdir(dir, 0777);
      chmod(dir, 0555);
      wr_error_clear(&err);
      CHECK_STATUS("read-only output directory -> WR_EIO",
                   wr_mb_run(w, r, &s, dir, NULL, NULL, &err), WR_EIO);
      wr_error_format(&err, msg, sizeof msg);
      printf("     message: %s\n", msg);
      CHECK("  the message names the directory", strstr(msg, "readonly") != NULL);
      snprintf(bad, sizeof bad, "%s/sub", dir);
      CHECK_STATUS("a new directory inside a read-only one -> WR_EIO",
                   wr_mb_run(w, r, &s, bad, NULL, NULL, &err), WR_EIO);
      chmod(dir, 0755);
    } else {
      printf("     (running as root: permissions do not stop root, read-only case skipped)\n");
    }
  }

  /* ---- option errors ---- */
  {
    wr_mb_options s;
    wr_mb_options_default(&s);
    snprintf(dir, sizeof dir, "%s/opt", tmp);
    s.E = -1.0;
    CHECK_STATUS("E < 0 -> WR_EDOM", wr_mb_run(w, r, &s, dir, NULL, NULL, &err), WR_EDOM);
    wr_mb_options_default(&s);
    s.nu = 0.5;
    CHECK_STATUS("nu = 0.5 -> WR_EDOM", wr_mb_run(w, r, &s, dir, NULL, NULL, &err), WR_EDOM);
    wr_mb_options_default(&s);
    s.load = 0.0;
    CHECK_STATUS("load 0 -> WR_EDOM", wr_mb_run(w, r, &s, dir, NULL, NULL, &err), WR_EDOM);
    wr_mb_options_default(&s);
    s.timing_runs = -1;
    CHECK_STATUS("timing_runs < 0 -> WR_EDOM", wr_mb_run(w, r, &s, dir, NULL, NULL, &err), WR_EDOM);
    CHECK("  nothing written", !exists(dir, "report.md") && !exists(dir, "wheel.txt"));
    CHECK_STATUS("a rail as the wheel -> WR_EINVAL (wr_geom_alloc)",
                 wr_mb_run(r, r, NULL, dir, NULL, NULL, &err), WR_EINVAL);
  }

  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
