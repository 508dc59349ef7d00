// dance_evolution._core: the C++ core as the Blender add-on sees it.
#include <pybind11/pybind11.h>

#include "bindings/module_parts.hpp"
#include "bindings/python_errors.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "Dance Evolution's compiled core: hearing, NEAT dancers, motion.";
  m.attr("__version__") = DANCEVO_VERSION;
  // The add-on checks this before anything else, and refuses to register when
  // it is not the version it was written for.
  m.attr("ABI_VERSION") = 1;
  dancevo::bindings::bind_python_errors(m);
  dancevo::bindings::bind_hearing(m);
  dancevo::bindings::bind_population(m);
  dancevo::bindings::bind_dance(m);
  dancevo::bindings::bind_retarget(m);
  dancevo::bindings::bind_figures(m);
  dancevo::bindings::bind_grounding(m);
}
