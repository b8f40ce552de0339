/* Private: filling a catana_error. */
#ifndef CATANA_CORE_ERROR_H
#define CATANA_CORE_ERROR_H

#include <catana/status.h>

/* Writes the formatted message into err (if not NULL) and returns status. */
int catana_fail(catana_error *err, int status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
