// Moved to paraload/input/validation.hpp (the input schema, beneath the physics).
#pragma once

#include "paraload/input/validation.hpp"
