#pragma once
// A planted violation, never compiled: config/, the bottom of lib/, includes
// sim/. architecture.layering_catches_violations runs check_layering.cmake
// on this tree and requires the failure to name this file.
#include "lib/sim/trajectory.hpp"
