// The layering check's fixture: the physics including a run/ header, a
// relative include out of the folder, and an include of a folder no layer
// owns. cmake/check_layering.cmake must reject all three.
#pragma once

#include "../run/print_record.hpp"
#include "paraload/run/print_record.hpp"
#include "paraload/stray/thing.hpp"
