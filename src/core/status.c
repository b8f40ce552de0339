#include <catana/status.h>
#include <catana/version.h>

const char *catana_strerror(int status) {
  switch (status) {
#define CATANA_STATUS_CASE(name, value, text)                                  \
  case name:                                                                   \
    return text;
    CATANA_STATUS_LIST(CATANA_STATUS_CASE)
#undef CATANA_STATUS_CASE
  default:
    return "unknown status";
  }
}

const char *catana_version(void) { return CATANA_VERSION; }
