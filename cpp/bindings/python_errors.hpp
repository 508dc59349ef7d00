#pragma once
// C++ errors as Python exceptions: the core's dancevo::InputError (bad input,
// cpp/common/errors.hpp) becomes dance_evolution._core.InputError. pybind11
// itself turns std::invalid_argument into ValueError and std::out_of_range
// into IndexError.
#include <pybind11/pybind11.h>

namespace dancevo::bindings {

// Registers dance_evolution._core.InputError (a ValueError with .file and
// .problem) and translates dancevo::InputError into it.
void bind_python_errors(pybind11::module_& m);

}  // namespace dancevo::bindings
