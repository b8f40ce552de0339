#include "core/error.h"

#include <stdarg.h>
#include <stdio.h>

int catana_fail(catana_error *err, int status, const char *fmt, ...) {
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
  }
  return status;
}
