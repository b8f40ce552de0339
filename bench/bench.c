/* catana-bench: time per call of the span solver on the seed benchmark span,
 * median of many runs.  Usage: catana-bench [--quick]
 * Prints a Markdown table for BENCHMARKS.md. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>

#include <catana/catana.h>

#include "maintenance.h"
#include "seed_case.h"

typedef int (*bench_fn)(void *arg);

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Median over `samples` samples of the time per call, each sample timing
 * enough calls to last about `target_s` seconds. */
static double median_time_s(bench_fn fn, void *arg, int samples,
                            double target_s) {
  double t0 = now_s();
  if (fn(arg))
    return -1.0;
  double once = now_s() - t0;
  long reps = once > 0 ? (long)(target_s / once) : 1000;
  if (reps < 1)
    reps = 1;
  double *t = malloc((size_t)samples * sizeof *t);
  if (!t)
    return -1.0;
  for (int s = 0; s < samples; s++) {
    double a = now_s();
    for (long r = 0; r < reps; r++)
      fn(arg);
    t[s] = (now_s() - a) / (double)reps;
  }
  qsort(t, (size_t)samples, sizeof *t, cmp_double);
  double m = t[samples / 2];
  free(t);
  return m;
}

static int run_design(void *arg) {
  catana_design_result *r = NULL;
  int st = catana_design_solve((const catana_design_input *)arg, &r, NULL);
  catana_design_result_free(r);
  return st;
}

typedef struct {
  catana_span span;
  size_t count;
} modes_arg;

static int run_modes(void *arg) {
  modes_arg *a = arg;
  catana_modes *m = NULL;
  int st = catana_modes_compute(&a->span, a->count, &m, NULL);
  catana_modes_free(m);
  return st;
}

static void print_machine(void) {
  struct utsname u;
  char model[256] = "unknown CPU";
  FILE *f = fopen("/proc/cpuinfo", "r");
  if (f) {
    char line[512];
    while (fgets(line, sizeof line, f))
      if (strncmp(line, "model name", 10) == 0) {
        char *c = strchr(line, ':');
        if (c) {
          snprintf(model, sizeof model, "%s", c + 2);
          model[strcspn(model, "\n")] = 0;
        }
        break;
      }
    fclose(f);
  }
  uname(&u);
  printf("Machine: %s, %s %s, one core (catana-bench is single-threaded; "
         "OPENBLAS_NUM_THREADS=1 recommended)\n\n",
         model, u.sysname, u.machine);
}

static void row(const char *what, bench_fn fn, void *arg, int samples,
                double target_s) {
  double t = median_time_s(fn, arg, samples, target_s);
  if (t < 0)
    printf("| %s | failed |\n", what);
  else if (t < 1e-3)
    printf("| %s | %.2f us |\n", what, t * 1e6);
  else
    printf("| %s | %.3f ms |\n", what, t * 1e3);
  fflush(stdout);
}

/* A section of n copies of the seed span, flexible steady arms of
 * 2000 N/m, rigid messenger supports, inextensible droppers. */
typedef struct {
  catana_section section;
  catana_section_span *spans;
  catana_section_support *supports;
  int with_elasticity;
} section_arg;

static int section_arg_init(section_arg *a, size_t n, int elasticity) {
  memset(a, 0, sizeof *a);
  a->spans = calloc(n, sizeof *a->spans);
  a->supports = calloc(n + 1, sizeof *a->supports);
  if (!a->spans || !a->supports)
    return 1;
  catana_steady_arm sa = {CATANA_STEADY_ARM_FLEXIBLE, 2000.0, 0.0};
  a->section = seed_section(a->spans, a->supports, n, sa);
  a->with_elasticity = elasticity;

  return 0;
}

static void section_arg_free(section_arg *a) {
  free(a->spans);
  free(a->supports);
}

static int run_section(void *arg) {
  section_arg *a = arg;
  catana_section_design *d = NULL;
  int st = catana_section_design_solve(&a->section, &d, NULL);
  if (!st && a->with_elasticity) {
    catana_elasticity_options opt = {(a->section.span_count - 1) / 2, 100.0, 0.5};
    catana_elasticity_result *e = NULL;
    st = catana_section_elasticity(d, &opt, &e, NULL);
    catana_elasticity_result_free(e);
  }
  catana_section_design_free(d);
  return st;
}

int main(int argc, char **argv) {
  int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
  int samples = quick ? 5 : 21;
  double target = quick ? 0.02 : 0.1;
  print_machine();
  printf("| seed span (9 droppers), per call | median |\n|---|---|\n");
  catana_design_input rigid = seed_input(CATANA_STEADY_ARM_RIGID);
  catana_design_input flex = seed_input(CATANA_STEADY_ARM_FLEXIBLE);
  row("exact dropper forces + messenger + lengths, rigid steady arm", run_design,
      &rigid, samples, target);
  row("exact, flexible steady arm (bordered system)", run_design, &flex, samples,
      target);
  catana_design_input m100 = rigid, m2000 = rigid;
  m100.method = m2000.method = CATANA_METHOD_MODAL;
  m100.modes = 100;
  m2000.modes = 2000;
  row("modal N = 100 (modes of both wires included)", run_design, &m100,
      samples, target);
  row("modal N = 2000 (modes of both wires included)", run_design, &m2000,
      quick ? 3 : 7, target);
  catana_span cspan;
  catana_design_contact_span(&rigid, &cspan, NULL);
  modes_arg a100 = {cspan, 100}, a2000 = {cspan, 2000};
  row("100 modes of the clamped contact wire", run_modes, &a100, samples, target);
  row("2000 modes of the clamped contact wire", run_modes, &a2000,
      quick ? 3 : 7, target);

  printf("\n| coupled section model (exact elements), per call | median |\n|---|---|\n");
  section_arg one, ten, ten_e;
  if (section_arg_init(&one, 1, 0) || section_arg_init(&ten, 10, 0) ||
      section_arg_init(&ten_e, 10, 1))
    return 1;
  one.supports[0].steady_arm.model = one.supports[1].steady_arm.model =
      CATANA_STEADY_ARM_RIGID;
  row("one seed span, rigid steady arms (the span solver's answer)", run_section,
      &one, samples, target);
  row("10 spans: design", run_section, &ten, samples, target);
  row("10 spans: design + elasticity every 0.5 m over span 5 (111 stations, 100 N)",
      run_section, &ten_e, samples, target);
  section_arg_free(&one);
  section_arg_free(&ten);
  section_arg_free(&ten_e);
  printf("\n| spans | design time | per span |\n|---|---|---|\n");
  const size_t counts[4] = {1, 10, 30, 100};
  for (int i = 0; i < 4; i++) {
    section_arg sa;
    if (section_arg_init(&sa, counts[i], 0))
      return 1;
    double t = median_time_s(run_section, &sa, quick ? 3 : 9, target);
    printf("| %zu | %.3f ms | %.1f us |\n", counts[i], t * 1e3,
           t * 1e6 / (double)counts[i]);
    section_arg_free(&sa);
  }
  return bench_maintenance(quick);
}
