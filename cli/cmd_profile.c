/* cmd_profile.c -- wheelrail profile generate|check. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
    "usage: wheelrail profile generate NAME [options] -o FILE\n"
    "       wheelrail profile check FILE [--kind wheel|rail] [--no-profile-check]\n"
    "\n"
    "generate: a standard profile from its published definition\n"
    "  NAME   S1002 (EN 13715 wheel), UIC60 = 60E1 (EN 13674-1 rail), UIC60-MB\n"
    "         (the Manchester benchmark's UIC60: R300/R80 join at +-10.5 mm), 54E1\n"
    "  --inclination 1:N       rail cant, 0 ... 1:5 (default 1:40; 0 for upright)\n"
    "  --flange-height MM      S1002 flange height h, 28 ... 32 (default 28)\n"
    "  --flange-thickness MM   S1002 flange thickness e, 28.5 ... 32.5 (default 32.5)\n"
    "  --step MM               sampling step along the curve, 0.001 ... 5 (default 0.2)\n"
    "  -o FILE                 output; the format follows the extension: .prw/.prr\n"
    "                          SIMPACK, .ban/.whl MiniProf, else a plain y_mm z_mm table\n"
    "check: read and validate a profile file (plain, SIMPACK, MiniProf) and print\n"
    "  its points, extent, highest point and, for rails, the width 14 mm below the top;\n"
    "  a file that does not look like a wheel or rail (extent, flange side, highest\n"
    "  point: docs/profiles.md) fails unless --no-profile-check; reader warnings\n"
    "  (e.g. unknown SIMPACK keys) are printed\n";

/* 1 when argv[*i] was a numeric option of generate (stored in g, in metres),
 * 0 when not, -1 on error.  The ranges are those wr_profile_generate accepts
 * (EN 13715's for S1002's flange; the sampling step), in mm. */
static int gen_number(int argc, char **argv, int *i, wr_profile_gen *g) {
  struct {
    const char *name;
    double *dst;
    cli_range range;
  } num[] = {
      {"--flange-height",
       &g->flange_height,
       {WR_S1002_FLANGE_HEIGHT_MIN * 1e3, WR_S1002_FLANGE_HEIGHT_MAX * 1e3, 1, 1, "mm"}},
      {"--flange-thickness",
       &g->flange_thickness,
       {WR_S1002_FLANGE_THICKNESS_MIN * 1e3, WR_S1002_FLANGE_THICKNESS_MAX * 1e3, 1, 1, "mm"}},
      {"--step",
       &g->ds,
       {WR_PROFILE_GEN_STEP_MIN * 1e3, WR_PROFILE_GEN_STEP_MAX * 1e3, 1, 1, "mm"}}};
  for (size_t k = 0; k < sizeof num / sizeof num[0]; ++k) {
    const char *v;
    int r = cli_opt(argc, argv, i, num[k].name, &v);
    double x;
    if (r != 0) {
      if (r < 0 || cli_number_in("profile generate", num[k].name, v, &num[k].range, &x)) {
        return -1;
      }
      *num[k].dst = x * 1e-3;
      return 1;
    }
  }
  return 0;
}

static int generate(int argc, char **argv) {
  const char *name = NULL, *out = NULL;
  wr_profile_gen g;
  wr_profile_gen_default(&g);
  for (int i = 1; i < argc; ++i) {
    const char *v;
    int r;
    if (cli_flag(argv, i, "--help") || cli_flag(argv, i, "-h")) {
      fputs(usage, stdout);
      return EXIT_OK;
    } else if ((r = cli_opt(argc, argv, &i, "-o", &v)) ||
               (r = cli_opt(argc, argv, &i, "--output", &v))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
      out = v;
    } else if ((r = cli_opt(argc, argv, &i, "--inclination", &v))) {
      if (r < 0 || cli_inclination("profile generate", v, &g.inclination)) {
        return EXIT_USAGE;
      }
    } else if ((r = gen_number(argc, argv, &i, &g))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
    } else if (argv[i][0] == '-') {
      return cli_usage_error("profile generate", "unknown option %s", argv[i]);
    } else if (name == NULL) {
      name = argv[i];
    } else {
      return cli_usage_error("profile generate", "unexpected argument %s", argv[i]);
    }
  }
  if (name == NULL) {
    return cli_usage_error("profile generate",
                           "which profile? (S1002, UIC60, UIC60-MB, 60E1, 54E1)");
  }
  if (out == NULL) {
    return cli_usage_error("profile generate", "missing -o FILE");
  }
  wr_error err;
  wr_error_clear(&err);
  wr_profile *p;
  if (wr_profile_generate(name, &g, &p, &err) != WR_OK) {
    return err.status == WR_EINVAL ? (cli_fail("profile generate", &err), EXIT_USAGE)
                                   : cli_fail("profile generate", &err);
  }
  wr_status st = wr_profile_write_as(p, out, &err);
  wr_profile_free(p);
  return st == WR_OK ? EXIT_OK : cli_fail("profile generate", &err);
}

static int check(int argc, char **argv) {
  const char *file = NULL;
  wr_profile_kind kind = WR_PROFILE_UNKNOWN;
  for (int i = 1; i < argc; ++i) {
    const char *v;
    int r;
    if (cli_flag(argv, i, "--help") || cli_flag(argv, i, "-h")) {
      fputs(usage, stdout);
      return EXIT_OK;
    } else if ((r = cli_opt(argc, argv, &i, "--kind", &v))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
      if (strcmp(v, "wheel") == 0) {
        kind = WR_PROFILE_WHEEL;
      } else if (strcmp(v, "rail") == 0) {
        kind = WR_PROFILE_RAIL;
      } else {
        return cli_usage_error("profile check", "--kind: wheel or rail, not \"%s\"", v);
      }
    } else if (cli_flag(argv, i, "--no-profile-check")) {
      cli_profile_unchecked = 1;
    } else if (argv[i][0] == '-') {
      return cli_usage_error("profile check", "unknown option %s", argv[i]);
    } else if (file == NULL) {
      file = argv[i];
    } else {
      return cli_usage_error("profile check", "unexpected argument %s (one file at a time)",
                             argv[i]);
    }
  }
  if (file == NULL) {
    return cli_usage_error("profile check", "which file?");
  }
  wr_error err;
  wr_error_clear(&err);
  wr_profile *p;
  if (cli_load_file(file, kind, &p, &err) != WR_OK) {
    return cli_fail("profile check", &err);
  }
  size_t n = wr_profile_npoints(p);
  const double *y = wr_profile_ydata(p), *z = wr_profile_zdata(p);
  double ymin = INFINITY, ymax = -INFINITY, zmin = INFINITY, zmax = -INFINITY;
  for (size_t i = 0; i < n; ++i) {
    ymin = fmin(ymin, y[i]);
    ymax = fmax(ymax, y[i]);
    zmin = fmin(zmin, z[i]);
    zmax = fmax(zmax, z[i]);
  }
  double hy, hz;
  wr_profile_highest(p, NULL, &hy, &hz);
  kind = wr_profile_get_kind(p);
  printf("%s: %s profile, %zu points, valid\n", file,
         kind == WR_PROFILE_WHEEL  ? "wheel"
         : kind == WR_PROFILE_RAIL ? "rail"
                                   : "unknown-kind",
         n);
  printf("  y from %.4f to %.4f mm, z from %.4f to %.4f mm, length %.4f mm\n", ymin * 1e3,
         ymax * 1e3, zmin * 1e3, zmax * 1e3, wr_profile_length(p) * 1e3);
  printf("  highest point (min z): y = %.4f mm, z = %.6f mm\n", hy * 1e3, hz * 1e3);
  if (kind == WR_PROFILE_RAIL) {
    double s[32];
    size_t nc;
    wr_profile_cross_z(p, hz + 0.014, s, 32, &nc);
    if (nc >= 2) {
      wr_profile_point a, b;
      wr_profile_eval(p, s[0], &a);
      wr_profile_eval(p, s[nc - 1], &b);
      printf("  14 mm below the top: y from %.4f to %.4f mm, width %.4f mm\n", a.y * 1e3, b.y * 1e3,
             (b.y - a.y) * 1e3);
    }
  } else if (kind == WR_PROFILE_WHEEL) {
    printf("  flange height (max z - z at y = 0): %.4f mm\n", zmax * 1e3);
  }
  wr_profile_free(p);
  return EXIT_OK;
}

int cmd_profile(int argc, char **argv) {
  if (argc < 2 || cli_flag(argv, 1, "--help") || cli_flag(argv, 1, "-h")) {
    fputs(usage, argc < 2 ? stderr : stdout);
    return argc < 2 ? EXIT_USAGE : EXIT_OK;
  }
  if (strcmp(argv[1], "generate") == 0) {
    return generate(argc - 1, argv + 1);
  }
  if (strcmp(argv[1], "check") == 0) {
    return check(argc - 1, argv + 1);
  }
  return cli_usage_error("profile", "unknown subcommand \"%s\" (generate, check)", argv[1]);
}
