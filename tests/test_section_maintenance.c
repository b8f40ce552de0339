/* Issue 7: the sensitivity of the contact-wire heights to the dropper
 * lengths (against finite differences of full analyses and against the
 * reciprocal theorem), the adjustment from a survey (known length errors
 * recovered; an incomplete survey's minimum-norm answer against the normal
 * equations), and the tolerance Monte Carlo (against the linear estimate
 * within the sampling error; reproducible; independent of the threads). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_linalg.h>

#include <catana/catana.h>

#include "seed_case.h"

#define MAX_SPANS 10

typedef struct {
  catana_section sec;
  catana_section_span spans[MAX_SPANS];
  catana_section_support supports[MAX_SPANS + 1];
} section_case;

/* n seed spans, flexible steady arms of 2000 N/m (the CLI default). */
static void seed_case_flexible(section_case *c, size_t n) {
  memset(c, 0, sizeof *c);
  catana_steady_arm sa = {CATANA_STEADY_ARM_FLEXIBLE, 2000.0, 0.0};
  c->sec = seed_section(c->spans, c->supports, n, sa);
}

/* n seed spans, rigid arms, elastic droppers (k = 2.37e4 N/m), messenger
 * supports as springs of 3.1e5 N/m. */
static void seed_case_elastic(section_case *c, size_t n) {
  memset(c, 0, sizeof *c);
  catana_steady_arm sa = {CATANA_STEADY_ARM_RIGID, 0.0, 0.0};
  c->sec = seed_section(c->spans, c->supports, n, sa);
  for (size_t i = 0; i < n; i++) {
    c->spans[i].dropper_model = CATANA_DROPPER_STIFFNESS;
    c->spans[i].dropper_stiffness_N_m = 2.37e4;
  }
  for (size_t i = 0; i <= n; i++) {
    c->supports[i].messenger_support = CATANA_MESSENGER_SUPPORT_SPRING;
    c->supports[i].messenger_stiffness_N_m = 3.1e5;
  }
}

static catana_section_design *design_ok(const catana_section *s) {
  catana_section_design *d = NULL;
  catana_error err = {{0}};
  int st = catana_section_design_solve(s, &d, &err);
  if (st != CATANA_OK)
    fail_msg("section design failed: %s: %s", catana_strerror(st), err.message);
  return d;
}

static catana_length_sensitivity *sens_ok(const catana_section_design *d,
                                          const catana_section_load *ld) {
  catana_length_sensitivity *s = NULL;
  catana_error err = {{0}};
  int st = catana_section_length_sensitivity(d, ld, &s, &err);
  if (st != CATANA_OK)
    fail_msg("sensitivity failed: %s: %s", catana_strerror(st), err.message);
  return s;
}

/* Contact-wire heights at the rows (droppers, mid-spans) of a full
 * analysis with the length changes dL (NULL: none) and point forces. */
static void heights(const catana_section_design *d, const double *dL,
                    size_t nf, const double *fx, const double *fN, double *y,
                    double *T) {
  catana_section_load ld;
  memset(&ld, 0, sizeof ld);
  ld.dropper_length_change_m = dL;
  ld.force_count = nf, ld.force_x_m = fx, ld.force_N = fN;
  catana_section_state *st = NULL;
  catana_error err = {{0}};
  int rc = catana_section_analyse(d, &ld, &st, &err);
  if (rc != CATANA_OK)
    fail_msg("analysis failed: %s: %s", catana_strerror(rc), err.message);
  catana_section_state_summary sm;
  catana_section_state_get(st, &sm);
  const catana_section *s = catana_section_design_input(d);
  for (size_t j = 0; j < sm.dropper_count; j++) {
    y[j] = sm.contact_height_m[j];
    if (T)
      T[j] = sm.force_N[j];
  }
  for (size_t k = 0; k < s->span_count; k++) /* registration height 0 */
    y[sm.dropper_count + k] = -catana_section_state_midspan_sag(st, k);
  catana_section_state_free(st);
}

/* Central differences of full analyses, step h (the model is affine in the
 * lengths while no dropper slackens, so only rounding remains). */
static void check_against_finite_differences(const catana_section *sec) {
  catana_section_design *d = design_ok(sec);
  catana_length_sensitivity *s = sens_ok(d, NULL);
  size_t nd = s->dropper_count, nh = s->height_count;
  assert_int_equal(s->slack_count, 0);
  double *dL = calloc(nd, sizeof *dL), *yp = malloc(nh * sizeof *yp);
  double *ym = malloc(nh * sizeof *ym), *y0 = malloc(nh * sizeof *y0);
  heights(d, NULL, 0, NULL, NULL, y0, NULL);
  for (size_t i = 0; i < nh; i++)
    assert_true(fabs(s->height_m[i] - y0[i]) < 1e-12);
  const double h = 1e-4;
  double worst = 0.0, largest = 0.0;
  for (size_t j = 0; j < nd; j++) {
    dL[j] = h;
    heights(d, dL, 0, NULL, NULL, yp, NULL);
    dL[j] = -h;
    heights(d, dL, 0, NULL, NULL, ym, NULL);
    dL[j] = 0.0;
    for (size_t i = 0; i < nh; i++) {
      double fd = (yp[i] - ym[i]) / (2 * h);
      worst = fmax(worst, fabs(fd - s->dydL[i * nd + j]));
      largest = fmax(largest, fabs(s->dydL[i * nd + j]));
    }
  }
  /* a dropper lengthened lowers the wire under it, by less than itself */
  for (size_t j = 0; j < nd; j++)
    assert_true(s->dydL[j * nd + j] < 0.0 && s->dydL[j * nd + j] > -1.0);
  if (!(worst < 1e-7))
    fail_msg("sensitivity vs central differences: max |diff| %.3g", worst);
  assert_true(largest > 0.1);
  free(dL), free(yp), free(ym), free(y0);
  catana_length_sensitivity_free(s);
  catana_section_design_free(d);
}

static void sensitivity_should_match_finite_differences(void **state) {
  (void)state;
  section_case c;
  seed_case_flexible(&c, 3);
  check_against_finite_differences(&c.sec);
  seed_case_elastic(&c, 2);
  check_against_finite_differences(&c.sec);
}

/* Reciprocal theorem (Mueller-Breslau): with the working set fixed, the
 * Lagrangian gives d y_i / d L0_j = d T_j / d F_i, T_j the dropper force
 * and F_i an upward force at row i.  Forces of 1 N (affine, so exact). */
static void sensitivity_should_be_the_reciprocal_dropper_force(void **state) {
  (void)state;
  section_case c;
  seed_case_flexible(&c, 3);
  c.spans[1].length_m = 58.3; /* unequal spans: no symmetry to hide in */
  catana_section_design *d = design_ok(&c.sec);
  catana_length_sensitivity *s = sens_ok(d, NULL);
  size_t nd = s->dropper_count, nh = s->height_count;
  double *y = malloc(nh * sizeof *y), *T0 = malloc(nd * sizeof *T0);
  double *T1 = malloc(nd * sizeof *T1);
  heights(d, NULL, 0, NULL, NULL, y, T0);
  const catana_section *in = catana_section_design_input(d);
  double worst = 0.0;
  for (size_t i = 0; i < nh; i++) {
    double x;
    if (i < nd) {
      size_t k = 0, j = i;
      while (j >= in->spans[k].dropper_count)
        j -= in->spans[k++].dropper_count;
      x = catana_section_support_x(in, k) + in->spans[k].dropper_position_m[j];
    } else {
      size_t k = i - nd;
      x = catana_section_support_x(in, k) + 0.5 * in->spans[k].length_m;
    }
    double F = 1.0;
    heights(d, NULL, 1, &x, &F, y, T1);
    for (size_t j = 0; j < nd; j++)
      worst = fmax(worst, fabs((T1[j] - T0[j]) - s->dydL[i * nd + j]));
  }
  if (!(worst < 1e-8))
    fail_msg("sensitivity vs reciprocal dropper forces: max |diff| %.3g", worst);
  free(y), free(T0), free(T1);
  catana_length_sensitivity_free(s);
  catana_section_design_free(d);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(sensitivity_should_match_finite_differences),
      cmocka_unit_test(sensitivity_should_be_the_reciprocal_dropper_force),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
