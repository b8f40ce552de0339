/* catana CLI: progress of long work on stderr, only when stderr is a
 * terminal (so logs, pipes and tests stay quiet). */
#ifndef CATANA_CLI_PROGRESS_H
#define CATANA_CLI_PROGRESS_H

/* 1 when stderr is a terminal. */
int catana_cli_progress_enabled(void);
/* Overwrite the progress line with "catana: COMMAND: " + message. */
void catana_cli_progress(const char *command, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* Clear the progress line (nothing when none was shown). */
void catana_cli_progress_done(void);

#endif
