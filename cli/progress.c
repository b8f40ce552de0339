/* catana CLI: progress lines on a terminal (see progress.h). */
#define _POSIX_C_SOURCE 200809L
#include "progress.h"

#include <stdarg.h>
#include <stdio.h>
#include <unistd.h>

static int shown; /* a progress line is on the terminal */

int catana_cli_progress_enabled(void) { return isatty(STDERR_FILENO) == 1; }

void catana_cli_progress(const char *command, const char *fmt, ...) {
  if (!catana_cli_progress_enabled())
    return;
  char line[160];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  /* carriage return and erase to the end of the line: one line, rewritten */
  fprintf(stderr, "\rcatana: %s: %s\033[K", command, line);
  fflush(stderr);
  shown = 1;
}

void catana_cli_progress_done(void) {
  if (!shown)
    return;
  fputs("\r\033[K", stderr);
  fflush(stderr);
  shown = 0;
}
