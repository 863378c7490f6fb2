/* optimize.c - placeholder until the feature lands. */
#include "status.h"
