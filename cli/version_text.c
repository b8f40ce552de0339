#include "version_text.h"

#include <stdio.h>

#include <catana/version.h>

const char *catana_cli_version_text(void) {
  static char text[256];
  snprintf(text, sizeof text,
           "catana %s\nCopyright (C) 2026 the catana developers. "
           "GPL-3.0-or-later.",
           catana_version());
  return text;
}
