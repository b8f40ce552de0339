#include "version_text.h"

#include <catana/version.h>

const char *catana_cli_version_text(void) {
  return "catana " CATANA_VERSION
         "\nCopyright (C) 2026 the catana developers. GPL-3.0-or-later.";
}
