#ifndef CATANA_CLI_VERSION_TEXT_H
#define CATANA_CLI_VERSION_TEXT_H
const char *catana_cli_version_text(void);
#endif
