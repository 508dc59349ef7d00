#pragma once
// Handing C++ results to numpy without copying: the vector moves into a
// capsule that the array keeps alive, so the memory is freed with the array.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <vector>

namespace dancevo::bindings {

template <typename T>
pybind11::array_t<T> to_numpy(std::vector<T>&& values, std::vector<pybind11::ssize_t> shape) {
  auto owner = std::make_unique<std::vector<T>>(std::move(values));
  T* data = owner->data();
  pybind11::capsule free_when_done(owner.get(),
                                   [](void* p) { delete static_cast<std::vector<T>*>(p); });
  owner.release();  // the capsule owns it now
  return pybind11::array_t<T>(shape, data, free_when_done);
}

}  // namespace dancevo::bindings
