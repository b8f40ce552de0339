/* What the section-model tests share (test-only: it uses cmocka's
 * fail_msg; include after <cmocka.h>): a section of seed spans with room
 * for its arrays, and design/analysis calls that fail the test with the
 * library's message. */
#ifndef CATANA_TESTS_SECTION_CASE_H
#define CATANA_TESTS_SECTION_CASE_H

#include <string.h>

#include <catana/catana.h>

#include "seed_case.h"

#define SECTION_CASE_MAX_SPANS 12

typedef struct {
  catana_section sec;
  catana_section_span spans[SECTION_CASE_MAX_SPANS];
  catana_section_support supports[SECTION_CASE_MAX_SPANS + 1];
} section_case;

/* n copies of the seed span (method.md section 3), every steady arm `sa`. */
static inline void section_case_seed(section_case *c, size_t n,
                                     catana_steady_arm sa) {
  memset(c, 0, sizeof *c);
  c->sec = seed_section(c->spans, c->supports, n, sa);
}

static inline catana_section_design *design_ok(const catana_section *s) {
  catana_section_design *d = NULL;
  catana_error err = {{0}};
  int st = catana_section_design_solve(s, &d, &err);
  if (st != CATANA_OK)
    fail_msg("section design failed: %s: %s", catana_strerror(st), err.message);
  return d;
}

static inline catana_section_state *analyse_ok(const catana_section_design *d,
                                               const catana_section_load *ld) {
  catana_section_state *st = NULL;
  catana_error err = {{0}};
  int rc = catana_section_analyse(d, ld, &st, &err);
  if (rc != CATANA_OK)
    fail_msg("analysis failed: %s: %s", catana_strerror(rc), err.message);
  return st;
}

#endif
