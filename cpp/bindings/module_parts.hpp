#pragma once
// Each concern binds itself into the one module, from its own file.
#include <pybind11/pybind11.h>

namespace dancevo::bindings {

void bind_hearing(pybind11::module_& m);
void bind_population(pybind11::module_& m);
void bind_dance(pybind11::module_& m);
void bind_retarget(pybind11::module_& m);
void bind_figures(pybind11::module_& m);
void bind_grounding(pybind11::module_& m);

}  // namespace dancevo::bindings
