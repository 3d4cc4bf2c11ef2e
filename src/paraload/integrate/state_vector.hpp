// The current model's packed state (StateVector, pack, unpack, derivative)
// and its layout now live with the model, in dynamics/packed_state.hpp;
// this header stays for the files that include it under its old name.
#pragma once

#include "paraload/dynamics/packed_state.hpp"
