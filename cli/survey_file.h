/* catana CLI: the survey file of `catana adjust` (issue 7): CSV rows
 * `span,dropper,height_mm` (spans and droppers numbered from 1 as in the
 * case, any subset, extra columns ignored), an optional header line naming
 * those three columns first, blank lines and '#' comment lines skipped.
 * Every message names the file, line, column and value:
 *   survey.csv: line 4, column 2 (dropper): 12 is not a dropper of span 3
 *   (it has 9)
 * Ownership: catana_survey_read fills *out with arrays it owns; release with
 * catana_survey_file_free (also after a failure). */
#ifndef CATANA_CLI_SURVEY_FILE_H
#define CATANA_CLI_SURVEY_FILE_H

#include <stddef.h>

#include <catana/section.h>
#include <catana/status.h>

typedef struct {
  size_t count;
  size_t *span;      /* 1-based, as in the file */
  size_t *dropper;   /* 1-based within its span */
  size_t *global;    /* 0-based dropper index of the section */
  double *height_mm; /* as in the file: above the registration height */
  size_t *line;      /* 1-based line of the row */
} catana_survey_file;

/* Read `path` against section `s`: CATANA_EINVAL with a message for a file
 * that cannot be read, a malformed number, a span or dropper that does not
 * exist, a dropper given twice, no rows; CATANA_ENOMEM. */
int catana_survey_read(const char *path, const catana_section *s,
                       catana_survey_file *out, catana_error *err);
void catana_survey_file_free(catana_survey_file *f);

#endif
