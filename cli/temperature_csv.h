/* catana CLI: a temperature history from a CSV file (issue 6,
 * `catana thermal --temperature FILE.csv`).
 *
 * A header line naming the columns time_h and temperature_C (in any order,
 * other columns ignored), then one row per point: time in h, strictly
 * increasing, temperature in C, both finite (temperatures within
 * [-100, 100] C).  Blank lines are skipped; CRLF line ends are accepted.
 * Messages name the file, the line, the column, the value and what is
 * allowed.  On success *time_h and *temperature_C are new arrays of *count
 * values, the caller frees them; on failure they are NULL. */
#ifndef CATANA_CLI_TEMPERATURE_CSV_H
#define CATANA_CLI_TEMPERATURE_CSV_H

#include <stddef.h>

#include <catana/status.h>

#define CATANA_TEMPERATURE_CSV_MAX_ROWS ((size_t)10000000)
#define CATANA_TEMPERATURE_CSV_MIN_C (-100.0)
#define CATANA_TEMPERATURE_CSV_MAX_C 100.0

/* CATANA_EINVAL with a message for bad content, CATANA_ENOMEM. */
int catana_temperature_csv_parse(const char *text, const char *source,
                                 size_t *count, double **time_h,
                                 double **temperature_C, catana_error *err);
/* Read `path` whole (at most 256 MiB) and parse it. */
int catana_temperature_csv_read(const char *path, size_t *count,
                                double **time_h, double **temperature_C,
                                catana_error *err);

#endif
