// Moved to paraload/input/input_error.hpp (the input schema, beneath the physics).
#pragma once

#include "paraload/input/input_error.hpp"
