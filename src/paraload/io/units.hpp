// Moved to paraload/input/units.hpp (the input schema, beneath the physics).
#pragma once

#include "paraload/input/units.hpp"
