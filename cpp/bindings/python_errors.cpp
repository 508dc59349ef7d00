#include "bindings/python_errors.hpp"

#include "common/errors.hpp"

namespace py = pybind11;

namespace dancevo::bindings {

void bind_python_errors(py::module_& m) {
  // pybind11 2.10's documented pattern: the exception type lives as long as the module.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const InputError& error) {
      // An instance that carries the file and the problem apart, so that the
      // add-on can word its report without parsing the message.
      py::object exception = py::reinterpret_borrow<py::object>(input_error.ptr())(error.what());
      exception.attr("file") = error.file().string();
      exception.attr("problem") = error.problem();
      PyErr_SetObject(input_error.ptr(), exception.ptr());
    }
  });
}

}  // namespace dancevo::bindings
