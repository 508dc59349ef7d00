#pragma once
#include <pybind11/pybind11.h>

namespace dancevo::bindings {

// Registers dance_evolution._core.InputError (a ValueError with .file and
// .problem) and translates dancevo::InputError into it.
void bind_errors(pybind11::module_& m);

}  // namespace dancevo::bindings
