#ifndef CATANA_CLI_VERSION_TEXT_H
#define CATANA_CLI_VERSION_TEXT_H
/* "catana X.Y.Z" (the library's catana_version()) and the licence line. */
const char *catana_cli_version_text(void);
#endif
