#pragma once
// How the studies print numbers in tables and evidence: a few significant
// digits, the same on every machine (printf %g rounding of a double).
#include "lib/config/number_text.hpp"
