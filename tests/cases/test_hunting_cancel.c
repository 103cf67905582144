/* test_hunting_cancel.c -- what the reliability requirements ask of the hunting case's
 * library side (wheelrail/hunting.h, integrate.h):
 *
 *  - a cancel request is asked every step: after N looks it stops
 *    wr_ode_advance, wr_hunting_sim_advance, _run, _stream,
 *    wr_hunting_logdec_at and wr_hunting_limit_cycle with WR_EINTR within
 *    one step ("interrupted at t = ..."), and _init goes on afterwards;
 *  - wr_hunting_sim_stream hands over the same samples as _run, bit for bit,
 *    and a sink's status stops it;
 *  - rtol below WR_HUNTING_RTOL_MIN (1e-300) is refused;
 *  - the model check refuses physically meaningless values naming the key
 *    (mass 1e-300 kg, 1e300 N/m), the built-in models pass;
 *  - the writers quote text fields per RFC 4180 (a model name with a comma,
 *    a quote and a newline stays one field of one row in every table) and
 *    refuse other control bytes without writing a file. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "testutil.h"
#include "wheelrail/hunting.h"
#include "wheelrail/integrate.h"

/* A cancel request that answers yes from its limit-th look on. */
typedef struct {
  long looks, limit;
} canceller;

static int cancel_after(void *ud) {
  canceller *c = ud;
  return ++c->looks > c->limit;
}

static int decay(double t, const double *x, double *dxdt, void *ud) {
  (void)t;
  (void)ud;
  dxdt[0] = -x[0];
  return WR_ODE_OK;
}

static void test_ode_cancel(void) {
  wr_ode *o;
  CHECK_STATUS("alloc", wr_ode_alloc(1, decay, NULL, &o), WR_OK);
  canceller c = {0, 5};
  CHECK_STATUS("set cancel", wr_ode_set_cancel(o, cancel_after, &c), WR_OK);
  CHECK_STATUS("set cancel NULL handle", wr_ode_set_cancel(NULL, cancel_after, &c), WR_EINVAL);
  double x0 = 1.0;
  wr_ode_init(o, 0.0, &x0);
  wr_ode_stats st;
  CHECK_STATUS("advance: interrupted", wr_ode_advance(o, 1e3, NULL), WR_EINTR);
  wr_ode_get_stats(o, &st);
  CHECK("interrupted after 5 steps (6 looks)", st.nsteps == 5 && c.looks == 6);
  CHECK("message says interrupted",
        strstr(wr_ode_last_error(o)->msg, "interrupted at t =") != NULL);
  CHECK_STATUS("advance after the interrupt: _init first", wr_ode_advance(o, 1e3, NULL), WR_EINVAL);
  wr_ode_set_cancel(o, NULL, NULL);
  wr_ode_init(o, 0.0, &x0);
  CHECK_STATUS("no cancel: runs to the end", wr_ode_advance(o, 10.0, NULL), WR_OK);
  wr_ode_free(o);
}

static void test_sim_cancel(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("C", &m);
  wr_hunting_sim *s;
  CHECK_STATUS("create", wr_hunting_sim_create(&m, wr_hunting_contact_flange, NULL, &s), WR_OK);
  CHECK_STATUS("set cancel NULL sim", wr_hunting_sim_set_cancel(NULL, NULL, NULL), WR_EINVAL);
  canceller c = {0, 100};
  CHECK_STATUS("set cancel", wr_hunting_sim_set_cancel(s, cancel_after, &c), WR_OK);
  const double x0[4] = {1e-3, 0, 0, 0};
  wr_hunting_sim_init(s, 60.0, x0);
  CHECK_STATUS("advance 1e4 s: interrupted", wr_hunting_sim_advance(s, 1e4, NULL), WR_EINTR);
  wr_hunting_stats st;
  wr_hunting_sim_get_stats(s, &st);
  CHECK("  within one step of the 101st look (100 steps)", st.nsteps == 100 && st.t < 1e4);
  CHECK("  message", strstr(wr_hunting_sim_last_error(s)->msg, "interrupted") != NULL);
  /* the stepper is rebuilt: the request stays */
  CHECK_STATUS("set max peaks (a new integrator)", wr_hunting_sim_set_max_peaks(s, 64), WR_OK);
  c.looks = 0;
  wr_hunting_decay_opts o;
  wr_hunting_decay_opts_default(&o);
  o.t_end = 1e4;
  double d;
  CHECK_STATUS("logdec_at: interrupted", wr_hunting_logdec_at(s, 60.0, &o, &d), WR_EINTR);
  c.looks = 0;
  wr_hunting_cycle cy;
  CHECK_STATUS("limit cycle: interrupted",
               wr_hunting_limit_cycle(s, 80.0, NULL, 1e4, 1e4, 2e-3, &cy), WR_EINTR);
  c.looks = 0;
  static wr_hunting_sample buf[64];
  size_t n = 0;
  wr_hunting_sim_init(s, 60.0, x0);
  CHECK_STATUS("run: interrupted", wr_hunting_sim_run(s, 1e4, 0.05, buf, 64, &n), WR_EINTR);
  CHECK("  samples up to the interrupt kept", n > 0 && n < 64);
  c.looks = 0;
  c.limit = 1L << 40;
  wr_hunting_sim_init(s, 60.0, x0);
  CHECK_STATUS("a request that never says yes: runs", wr_hunting_sim_advance(s, 2.0, NULL), WR_OK);
  wr_hunting_sim_free(s);
}

/* A sink that keeps the samples, refusing from the `limit`-th on. */
typedef struct {
  wr_hunting_sample *buf;
  size_t n, limit;
} keeper;

static wr_status keep(const wr_hunting_sample *smp, void *ud) {
  keeper *k = ud;
  if (k->n >= k->limit) {
    return WR_EIO;
  }
  k->buf[k->n++] = *smp;
  return WR_OK;
}

/* Every value of two samples equal bit for bit (not the struct padding). */
static int same_sample(const wr_hunting_sample *a, const wr_hunting_sample *b) {
  int same = memcmp(&a->t, &b->t, sizeof a->t) == 0 && memcmp(a->x, b->x, sizeof a->x) == 0 &&
             memcmp(&a->f.fy, &b->f.fy, sizeof a->f.fy) == 0 &&
             memcmp(&a->f.mz, &b->f.mz, sizeof a->f.mz) == 0;
  for (int w = 0; w < 2; ++w) {
    const wr_hunting_wheel *p = &a->f.wheel[w], *q = &b->f.wheel[w];
    const double u[11] = {p->fn,  p->fx, p->fy,        p->mz,        p->xi,      p->eta,
                          p->phi, p->r,  p->fy_flange, p->fn_flange, p->fy_total};
    const double v[11] = {q->fn,  q->fx, q->fy,        q->mz,        q->xi,      q->eta,
                          q->phi, q->r,  q->fy_flange, q->fn_flange, q->fy_total};
    same = same && memcmp(u, v, sizeof u) == 0 && p->flange == q->flange;
  }
  return same;
}

static void test_stream(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("C", &m);
  wr_hunting_sim *s;
  wr_hunting_sim_create(&m, wr_hunting_contact_flange, NULL, &s);
  const double x0[4] = {8e-3, 0, 0, 0};
  static wr_hunting_sample a[401], b[401];
  size_t na = 0, nb = 0;
  wr_hunting_sim_init(s, 80.0, x0);
  CHECK_STATUS("run", wr_hunting_sim_run(s, 2.0, 5e-3, a, 401, &na), WR_OK);
  keeper k = {b, 0, 401};
  wr_hunting_sim_init(s, 80.0, x0);
  CHECK_STATUS("stream", wr_hunting_sim_stream(s, 2.0, 5e-3, keep, &k, &nb), WR_OK);
  CHECK("stream: 401 samples as _run", na == 401 && nb == 401 && k.n == 401);
  int same = 1, flange = 0;
  for (size_t i = 0; i < 401; ++i) {
    same = same && same_sample(&a[i], &b[i]);
    flange |= a[i].f.wheel[0].flange | a[i].f.wheel[1].flange;
  }
  CHECK("stream: the same samples bit for bit, in flange contact", same && flange);
  k.n = 0;
  k.limit = 10;
  wr_hunting_sim_init(s, 80.0, x0);
  CHECK_STATUS("a sink's error stops the stream",
               wr_hunting_sim_stream(s, 2.0, 5e-3, keep, &k, &nb), WR_EIO);
  CHECK("  10 samples handed over", nb == 10);
  CHECK_STATUS("stream without a sink", wr_hunting_sim_stream(s, 2.0, 5e-3, NULL, &k, &nb),
               WR_EINVAL);
  wr_hunting_sim_init(s, 80.0, x0);
  CHECK_STATUS("run into no room", wr_hunting_sim_run(s, 2.0, 5e-3, a, 3, &na), WR_ERANGE);
  CHECK("  3 samples", na == 3);
  CHECK_STATUS("rtol 1e-300 refused", wr_hunting_sim_set_tolerances(s, 1e-300, 1e-7, 1e-6),
               WR_EDOM);
  CHECK_STATUS("rtol at the minimum",
               wr_hunting_sim_set_tolerances(s, WR_HUNTING_RTOL_MIN, 1e-7, 1e-6), WR_OK);
  wr_hunting_sim_free(s);
}

static void test_model_ranges(void) {
  const char *names[3] = {"A", "B", "C"};
  wr_hunting_model m;
  wr_error err;
  for (int i = 0; i < 3; ++i) {
    wr_hunting_model_builtin(names[i], &m);
    CHECK_STATUS("built-in model passes the check", wr_hunting_model_check(&m, &err), WR_OK);
  }
  wr_hunting_model_builtin("B", &m);
  m.m = 1e-300;
  CHECK_STATUS("mass 1e-300 kg refused", wr_hunting_model_check(&m, &err), WR_EDOM);
  CHECK("  message names mass and the range",
        strstr(err.msg, "mass = 1e-300") && strstr(err.msg, "kg"));
  wr_hunting_model_builtin("B", &m);
  m.k1y = 1e300;
  CHECK_STATUS("k1y 1e300 N/m refused", wr_hunting_model_check(&m, &err), WR_EDOM);
  CHECK("  message names k1y", strstr(err.msg, "k1y") != NULL);
  wr_hunting_model_builtin("B", &m);
  m.a = 1.0;
  CHECK_STATUS("a 1 m semi-axis refused", wr_hunting_model_check(&m, &err), WR_EDOM);
}

static int file_is(const char *path, const char *want) {
  char *buf = wr_test_read_file(path);
  int same = buf != NULL && strcmp(buf, want) == 0;
  free(buf);
  return same;
}

static void test_writers_quote(void) {
  char path[1200];
  const char *tmp = wr_test_tmpdir();
  const char *evil = "B, \"soft\"\nx,y";
  wr_error err;
  snprintf(path, sizeof path, "%s/logdec_q.csv", tmp);
  double V[2] = {50.0 / 3.6, 60.0 / 3.6}, d[2] = {0.5, NAN};
  CHECK_STATUS("logdec.csv with a comma, quote and newline in the name",
               wr_hunting_logdec_write(path, evil, "linear", V, d, 2, &err), WR_OK);
  CHECK("  one quoted field per row (RFC 4180)",
        file_is(path,
                "model,contact,speed_kmh,logdec\n"
                "\"B, \"\"soft\"\"\nx,y\",linear,50,0.5\n"
                "\"B, \"\"soft\"\"\nx,y\",linear,60,nan\n"));
  wr_hunting_critical_row row = {"", "logdec-linear", 65.0};
  snprintf(row.model, sizeof row.model, "%s", evil);
  snprintf(path, sizeof path, "%s/critical_q.csv", tmp);
  CHECK_STATUS("critical.csv", wr_hunting_critical_write(path, &row, 1, &err), WR_OK);
  CHECK("  quoted", file_is(path,
                            "model,method,critical_speed_kmh\n"
                            "\"B, \"\"soft\"\"\nx,y\",logdec-linear,234\n"));
  wr_hunting_cycle cy = {60.0 / 3.6, 7e-3, 1e-3, 2.0, 1e4, 5e3, 1, {0, 0, 0, 0}};
  snprintf(path, sizeof path, "%s/cycles_q.csv", tmp);
  CHECK_STATUS("cycles.csv", wr_hunting_cycles_write(path, evil, &cy, 1, &err), WR_OK);
  CHECK("  quoted", file_is(path,
                            "model,speed_kmh,y_amp_mm,psi_amp_mrad,freq_Hz,fy_max_kN,"
                            "fy_flange_max_kN,flange\n\"B, \"\"soft\"\"\nx,y\",60,7,1,2,10,5,1\n"));
  wr_hunting_model m;
  wr_hunting_model_builtin("B", &m);
  wr_hunting_modes md;
  wr_hunting_linear_modes(&m, 50.0, &md);
  snprintf(path, sizeof path, "%s/damping_q.csv", tmp);
  CHECK_STATUS("damping.csv", wr_hunting_damping_write(path, evil, &md, 1, &err), WR_OK);
  FILE *fp = fopen(path, "r");
  char line[256] = "";
  if (fp) {
    fgets(line, sizeof line, fp);
    fgets(line, sizeof line, fp);
    fclose(fp);
  }
  CHECK("  quoted", strcmp(line, "\"B, \"\"soft\"\"\n") == 0);
  snprintf(path, sizeof path, "%s/ctl.csv", tmp);
  CHECK_STATUS("a name with an ESC byte refused",
               wr_hunting_logdec_write(path, "B\x1b", "linear", V, d, 2, &err), WR_EINVAL);
  CHECK("  no file, message names the field", access(path, F_OK) != 0 && strstr(err.msg, "model"));
  CHECK_STATUS(
      "  in critical.csv too",
      wr_hunting_critical_write(path, &(wr_hunting_critical_row){"B\x01", "x", 1.0}, 1, &err),
      WR_EINVAL);
  CHECK_STATUS("  in cycles.csv too", wr_hunting_cycles_write(path, "B\x7f", &cy, 1, &err),
               WR_EINVAL);
  CHECK_STATUS("  in damping.csv too", wr_hunting_damping_write(path, "B\x02", &md, 1, &err),
               WR_EINVAL);
  CHECK_STATUS("contact name refused too",
               wr_hunting_logdec_write(path, "B", "l\x03", V, d, 2, &err), WR_EINVAL);
  CHECK_STATUS("logdec without arrays", wr_hunting_logdec_write(path, "B", "l", NULL, d, 2, &err),
               WR_EINVAL);
  CHECK("still no file", access(path, F_OK) != 0);
}

int main(void) {
  gsl_set_error_handler_off();
  test_ode_cancel();
  test_sim_cancel();
  test_stream();
  test_model_ranges();
  test_writers_quote();
  return wr_test_done();
}
