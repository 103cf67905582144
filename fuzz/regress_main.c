/* regress_main.c -- runs a fuzz harness on saved inputs without libFuzzer, so
 * that every reproducer ever found (fuzz/regressions/<harness>/) and the seed
 * corpus (fuzz/corpus/<harness>/) are checked by CTest in the normal build
 * with any compiler (and under ASan/UBSan with WR_SANITIZE).
 *
 *   fuzz_regress_<harness> DIR|FILE...
 *
 * Feeds every regular file (names starting with '.' skipped, in name order)
 * to LLVMFuzzerTestOneInput.  A broken contract or a crash ends the program
 * abnormally; exit 1 when no input was found (a missing directory is only
 * reported: git keeps no empty ones). */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz_common.h"

static int run_file(const char *path) {
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    fprintf(stderr, "regress: cannot open %s\n", path);
    return -1;
  }
  size_t cap = 1 << 16, n = 0;
  unsigned char *buf = malloc(cap);
  while (buf != NULL) {
    n += fread(buf + n, 1, cap - n, fp);
    if (n < cap) {
      break;
    }
    unsigned char *nb = realloc(buf, 2 * cap);
    if (nb == NULL) {
      free(buf);
      buf = NULL;
      break;
    }
    buf = nb;
    cap *= 2;
  }
  fclose(fp);
  if (buf == NULL) {
    fprintf(stderr, "regress: out of memory on %s\n", path);
    return -1;
  }
  LLVMFuzzerTestOneInput(buf, n);
  free(buf);
  return 0;
}

static int by_name(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every file of directory dir, in name order; the count, or -1. */
static int run_dir(const char *dir) {
  DIR *d = opendir(dir);
  if (d == NULL) {
    printf("regress: %s: no such directory (nothing saved there yet)\n", dir);
    return 0;
  }
  char **names = NULL;
  size_t n = 0, cap = 0;
  struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    if (e->d_name[0] == '.') {
      continue;
    }
    if (n == cap) {
      cap = cap ? 2 * cap : 64;
      char **nn = realloc(names, cap * sizeof *nn);
      if (nn == NULL) {
        break;
      }
      names = nn;
    }
    size_t len = strlen(dir) + strlen(e->d_name) + 2;
    if ((names[n] = malloc(len)) != NULL) {
      snprintf(names[n], len, "%s/%s", dir, e->d_name);
      ++n;
    }
  }
  closedir(d);
  qsort(names, n, sizeof *names, by_name);
  int count = 0;
  for (size_t i = 0; i < n; ++i) {
    struct stat st;
    if (stat(names[i], &st) == 0 && S_ISREG(st.st_mode)) {
      count += run_file(names[i]) == 0;
    }
    free(names[i]);
  }
  free(names);
  printf("regress: %s: %d inputs, contracts kept\n", dir, count);
  return count;
}

int main(int argc, char **argv) {
  int total = 0;
  for (int i = 1; i < argc; ++i) {
    struct stat st;
    if (stat(argv[i], &st) == 0 && S_ISREG(st.st_mode)) {
      total += run_file(argv[i]) == 0;
    } else {
      total += run_dir(argv[i]);
    }
  }
  printf("regress: %d inputs in all\n", total);
  return total > 0 ? 0 : 1;
}
