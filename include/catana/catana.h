/* catana: statics of railway overhead contact lines.  One include for all. */
#ifndef CATANA_CATANA_H
#define CATANA_CATANA_H

#include <catana/deflection.h>
#include <catana/design.h>
#include <catana/modes.h>
#include <catana/section.h>
#include <catana/span.h>
#include <catana/status.h>
#include <catana/thermal.h>
#include <catana/version.h>

#endif
