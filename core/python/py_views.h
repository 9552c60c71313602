// py_views.h — read-only, zero-copy NumPy views of the engine's state.
//
// Each array points into the run's flat arrays (core/world/world.h), which are sized once
// when the world is built and never move; the array holds the run alive, so it stays valid
// memory for as long as it lives. Arrays are not writeable, and NumPy refuses to make them
// so (their base is no buffer): nothing they expose can change the engine.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>

#include "sim/run.h"

namespace swarmsim::python {

namespace py = pybind11;

// types.SimpleNamespace(x, y, heading, energy, status, translation, rotation, ground_colour,
// ground_zone, carrying, colour): robots
py::object robotViews(const std::shared_ptr<Run>& run);
// types.SimpleNamespace(x, y, type, alive, carrier): tokens
py::object tokenViews(const std::shared_ptr<Run>& run);
// types.SimpleNamespace(distance, kind, type, index: robots x rays; range; ground_colour,
// ground_zone, carrying: per robot): the last readings
py::object sensorViews(const std::shared_ptr<Run>& run);

}  // namespace swarmsim::python
