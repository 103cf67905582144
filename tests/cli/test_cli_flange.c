/* test_cli_flange.c -- implausible positions: `wheelrail geometry` and
 * `wheelrail conicity` say when the wheelset stands on its flange tip or is
 * beyond the derailment limit (they reported such positions as status 0 and
 * nothing else), run as a program ($WHEELRAIL_BIN, set by CTest):
 *
 *  geometry  the flange column of every row equals the library's zone of that
 *            wheel (wr_geom_state.flange) at y = +-40 mm (tip), 8 mm (climb)
 *            and over -40 ... 0 mm; stderr counts the climb and tip positions
 *            as the library does; only tip positions: exit 1 saying derailed;
 *            a tread-only range prints nothing about the flange;
 *  conicity  amplitudes whose oscillation stays within the running range
 *            (S1002 / UIC60-MB 1:40: |y| <= 6.25 mm, the contact jumps over
 *            the flank's steepest part at 6.252 mm) keep their number, those
 *            reaching beyond it are nan and named on stderr (climb, tip),
 *            both methods; all amplitudes in the flange: exit 1; the --table
 *            file marks each position as the library does.
 *
 * Reference: the library's own zones (tests/geometry/test_flange.c checks
 * those against the S1002 profile sampled finely). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_run.h"
#include "testutil.h"
#include "wheelrail/geometry.h"
#include "wheelrail/tables.h"

/* The CLI's default geometry: generated S1002 on UIC60-MB, default options. */
static wr_geom *default_geom(void) {
  wr_profile *w = NULL, *r = NULL;
  wr_geom *g = NULL;
  wr_error err;
  if (wr_profile_generate("S1002", NULL, &w, &err) == WR_OK &&
      wr_profile_generate("UIC60-MB", NULL, &r, &err) == WR_OK) {
    wr_geom_alloc(w, w, r, r, NULL, NULL, NULL, &g, &err);
  }
  wr_profile_free(w);
  wr_profile_free(r);
  return g;
}

/* Every row of a geometry table against the library: its flange field is the
 * name of wr_geom_solve's zone of that wheel.  Rows checked in *rows; the
 * positions whose higher zone is climb / tip in cnt[]. */
static int table_agrees(wr_geom *g, const char *path, int *rows, int cnt[4]) {
  FILE *fp = fopen(path, "r");
  char line[2048];
  int ok = fp != NULL && fgets(line, sizeof line, fp) != NULL;
  double last_y = NAN;
  *rows = 0;
  memset(cnt, 0, 4 * sizeof *cnt);
  while (ok && fgets(line, sizeof line, fp) != NULL) {
    line[strcspn(line, "\r\n")] = '\0';
    double y = atof(line);
    const char *side = strchr(line, ',') ? strchr(strchr(line, ',') + 1, ',') + 1 : line;
    const char *flange = strrchr(line, ',') + 1;
    wr_geom_state st;
    wr_status s = wr_geom_solve(g, y * 1e-3, 0.0, &st);
    int k = strncmp(side, "left", 4) == 0 ? WR_LEFT : WR_RIGHT;
    ok = s == WR_OK && strcmp(flange, wr_flange_zone_name(st.flange[k])) == 0;
    if (y != last_y) {
      cnt[wr_geom_flange_worst(&st)]++;
      last_y = y;
    }
    ++*rows;
  }
  if (fp) {
    fclose(fp);
  }
  return ok;
}

static void check_geometry(wr_geom *g, const char *tmp) {
  char p[1200], what[1600], msg[200];
  int rows, cnt[4];
  snprintf(p, sizeof p, "%s/g40.csv", tmp);
  int rc = run("geometry --y-from -40 --y-to 40 --step 80 --no-plot -o '%s'", p);
  snprintf(what, sizeof what,
           "geometry at y = +-40 mm (both on the flange tip): exit 1, "
           "\"2 on the flange tip\", \"derailed\" [%.300s]",
           out);
  CHECK(what, rc == 1 && strstr(out, "2 on the flange tip") && strstr(out, "derailed"));
  CHECK("geometry at y = +-40 mm: the table is written, each row's flange = the library's zone",
        exists(p) && table_agrees(g, p, &rows, cnt) && rows == 4 && cnt[WR_FLANGE_TIP] == 2);

  snprintf(p, sizeof p, "%s/g8.csv", tmp);
  rc = run("geometry --y-from 8 --y-to 8 --step 1 --no-plot -o '%s'", p);
  snprintf(what, sizeof what,
           "geometry at y = 8 mm: exit 0, \"1 beyond the derailment limit "
           "(flange climb)\" [%.300s]",
           out);
  CHECK(what, rc == 0 && strstr(out, "1 beyond the derailment limit (flange climb), 0 on"));
  CHECK("geometry at y = 8 mm: right wheel climb, left none, as the library",
        table_agrees(g, p, &rows, cnt) && rows == 2 && cnt[WR_FLANGE_CLIMB] == 1);

  snprintf(p, sizeof p, "%s/gsweep.csv", tmp);
  rc = run("geometry --y-from -40 --y-to 0 --step 1 --no-plot -o '%s'", p);
  int agree = table_agrees(g, p, &rows, cnt);
  snprintf(msg, sizeof msg, "%d beyond the derailment limit (flange climb), %d on the flange tip",
           cnt[WR_FLANGE_CLIMB], cnt[WR_FLANGE_TIP]);
  snprintf(what, sizeof what,
           "geometry -40 ... 0 mm: exit 0 (some positions run), every row as "
           "the library, stderr \"%s\" (library: climb from 7, tip from 14 mm) [%.300s]",
           msg, out);
  CHECK(what, rc == 0 && agree && strstr(out, msg) && cnt[WR_FLANGE_CLIMB] == 7 &&
                  cnt[WR_FLANGE_TIP] == 27);

  snprintf(p, sizeof p, "%s/gtread.csv", tmp);
  rc = run("geometry --y-from -5 --y-to 5 --step 0.5 --no-plot -o '%s'", p);
  snprintf(what, sizeof what,
           "geometry -5 ... 5 mm (tread): exit 0, nothing about the flange "
           "[%.300s]",
           out);
  CHECK(what, rc == 0 && strstr(out, "flange") == NULL && table_agrees(g, p, &rows, cnt) &&
                  cnt[WR_FLANGE_NONE] == 21);
}

/* The tan_gamma_e column of a conicity CSV (n values at most). */
static int read_conicity(const char *path, double *tg, int n) {
  FILE *fp = fopen(path, "r");
  char line[256];
  int k = 0;
  if (fp == NULL || fgets(line, sizeof line, fp) == NULL) {
    return fp ? (fclose(fp), 0) : 0;
  }
  while (k < n && fgets(line, sizeof line, fp) != NULL) {
    const char *c = strchr(line, ',');
    tg[k++] = c ? strtod(c + 1, NULL) : -1.0;
  }
  fclose(fp);
  return k;
}

static void check_conicity(wr_geom *g, const char *tmp) {
  char p[1200], t[1200], what[1600];
  double tg[8];
  snprintf(p, sizeof p, "%s/c.csv", tmp);
  snprintf(t, sizeof t, "%s/c_dr.csv", tmp);
  int rc = run("conicity -o '%s' --table '%s'", p, t);
  int n = read_conicity(p, tg, 8);
  int finite = n == 6;
  for (int k = 0; k < n; ++k) {
    finite = finite && isfinite(tg[k]);
  }
  snprintf(what, sizeof what,
           "conicity 1 ... 6 mm (running range): exit 0, 6 numbers, nothing "
           "about the flange [%.300s]",
           out);
  CHECK(what, rc == 0 && finite && strstr(out, "flange") == NULL);

  rc = run("conicity --amplitudes 6.2,6.3,8 -o '%s' --table '%s'", p, t);
  n = read_conicity(p, tg, 8);
  snprintf(what, sizeof what,
           "conicity 6.2, 6.3, 8 mm: exit 0, 6.2 a number, 6.3 and 8 nan, "
           "stderr names them and the flange climb [%.300s]",
           out);
  CHECK(what, rc == 0 && n == 3 && isfinite(tg[0]) && isnan(tg[1]) && isnan(tg[2]) &&
                  strstr(out, "amplitude(s) 6.3, 8 mm") && strstr(out, "flange climb") &&
                  strstr(out, "y = -6.25 ... 6.25 mm"));
  /* the --table file: y_mm,delta_r_mm,flange as the library */
  FILE *fp = fopen(t, "r");
  char line[256];
  int rows = 0, ok = fp != NULL && fgets(line, sizeof line, fp) != NULL, climb = 0;
  ok = ok && strcmp(line, "y_mm,delta_r_mm,flange\n") == 0;
  for (int i = 0; ok && fgets(line, sizeof line, fp) != NULL; ++i) {
    line[strcspn(line, "\n")] = '\0';
    if (i % 50 == 0) { /* every 0.5 mm */
      wr_geom_state st;
      wr_geom_solve(g, atof(line) * 1e-3, 0.0, &st);
      ok = strcmp(strrchr(line, ',') + 1, wr_flange_zone_name(wr_geom_flange_worst(&st))) == 0;
      climb += wr_geom_flange_worst(&st) == WR_FLANGE_CLIMB;
      ++rows;
    }
  }
  if (fp) {
    fclose(fp);
  }
  CHECK(
      "conicity --table: header y_mm,delta_r_mm,flange, the flange column = the library's "
      "zones (climb rows among them)",
      ok && rows > 40 && climb > 0);

  rc = run("conicity --method regression --amplitudes 6,7 -o '%s'", p);
  n = read_conicity(p, tg, 8);
  snprintf(what, sizeof what, "conicity --method regression 6, 7 mm: exit 0, 7 nan [%.300s]", out);
  CHECK(what,
        rc == 0 && n == 2 && isfinite(tg[0]) && isnan(tg[1]) && strstr(out, "amplitude(s) 7 mm"));

  remove(p);
  rc = run("conicity --amplitudes 20,30 -o '%s'", p);
  snprintf(what, sizeof what,
           "conicity 20, 30 mm: exit 1, \"onto the flange tip\", "
           "\"every amplitude\", nothing written [%.300s]",
           out);
  CHECK(what, rc == 1 && access(p, F_OK) != 0 && strstr(out, "onto the flange tip") &&
                  strstr(out, "every amplitude"));
}

int main(void) {
  (void)write_file; /* cli_run.h's helper, not needed here */
  if (!find_bin()) {
    return 77;
  }
  const char *tmp = wr_test_tmpdir();
  wr_geom *g = default_geom();
  if (!CHECK("the CLI's default geometry", g != NULL)) {
    return wr_test_done();
  }
  check_geometry(g, tmp);
  check_conicity(g, tmp);
  run("geometry --help");
  CHECK("geometry --help explains the flange column", strstr(out, "flange column") != NULL);
  run("conicity --help");
  CHECK("conicity --help says what happens in the flange", strstr(out, "flange tip") != NULL);
  wr_geom_free(g);
  return wr_test_done();
}
