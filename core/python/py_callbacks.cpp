// py_callbacks.cpp — the batched controller and the observers, calling into Python.
#include "python/py_callbacks.h"

#include <cstring>
#include <string>

namespace swarmsim::python {

PyController::PyController(py::object controller, py::object sensors, int robots)
    : control_(controller.attr("control")),
      sensors_(std::move(sensors)),
      actuators_(std::vector<py::ssize_t>{robots, 2}),
      robots_(robots) {}

void PyController::control(const World& world, float* actuators) {
  py::gil_scoped_acquire gil;
  // a fresh zeroed buffer each step: what the controller leaves is what it asks for
  float* buffer = actuators_.mutable_data();
  const size_t count = 2 * static_cast<size_t>(robots_);
  std::memset(buffer, 0, count * sizeof(float));
  py::object returned = control_(sensors_, actuators_, world.iteration());
  if (!returned.is_none() && !returned.is(actuators_)) {
    // a returned array instead of the filled one: robots x 2 numbers, as float32
    auto speeds = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(returned);
    if (!speeds || speeds.ndim() != 2 || speeds.shape(0) != robots_ || speeds.shape(1) != 2) {
      throw py::value_error("control() returned " +
                            std::string(py::str(returned.get_type().attr("__name__"))) +
                            " but expected None or an array of shape (" +
                            std::to_string(robots_) + ", 2)");
    }
    std::memcpy(actuators, speeds.data(), count * sizeof(float));
    return;
  }
  std::memcpy(actuators, buffer, count * sizeof(float));
}

PyObserver::PyObserver(py::object observer) : observer_(std::move(observer)) {
  onStart_ = method("on_start");
  onConsume_ = method("on_consume");
  onCarry_ = method("on_carry");
  onStep_ = method("on_step");
  onEpoch_ = method("on_epoch");
  onEnd_ = method("on_end");
  if (onStart_.is_none() && onConsume_.is_none() && onCarry_.is_none() && onStep_.is_none() &&
      onEpoch_.is_none() && onEnd_.is_none()) {
    throw py::type_error("observer " + std::string(py::repr(observer_)) +
                         " has none of on_start, on_step, on_epoch, on_consume, on_carry, "
                         "on_end");
  }
}

// the bound method NAME, or None when the observer has none
py::object PyObserver::method(const char* name) const {
  return py::hasattr(observer_, name) ? observer_.attr(name) : py::object(py::none());
}

void PyObserver::onStart(WorldView&) {
  if (onStart_.is_none()) return;
  py::gil_scoped_acquire gil;
  onStart_(sim_);
}

void PyObserver::onConsume(const Consumption& event) {
  if (onConsume_.is_none()) return;
  py::gil_scoped_acquire gil;
  onConsume_(event);
}

void PyObserver::onCarry(const CarryEvent& event) {
  if (onCarry_.is_none()) return;
  py::gil_scoped_acquire gil;
  onCarry_(event);
}

void PyObserver::onStep(WorldView&) {
  if (onStep_.is_none()) return;
  py::gil_scoped_acquire gil;
  onStep_(sim_);
}

void PyObserver::onEpoch(WorldView&, int64_t epoch) {
  if (onEpoch_.is_none()) return;
  py::gil_scoped_acquire gil;
  onEpoch_(sim_, epoch);
}

void PyObserver::onEnd(WorldView&) {
  if (onEnd_.is_none()) return;
  py::gil_scoped_acquire gil;
  onEnd_(sim_);
}

}  // namespace swarmsim::python
