// py_callbacks.h — Python objects the engine calls: a batched controller and observers.
//
// The engine steps with the GIL released; each call into Python takes it back for the call.
// A Python exception thrown by a callback unwinds out of the step as py::error_already_set.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "sim/simulation.h"

namespace swarmsim::python {

namespace py = pybind11;

// an object with control(sensors, actuators, iteration): once per step, every robot's
// readings in SENSORS (a namespace of robots x rays arrays) and ACTUATORS a zeroed
// (robots x 2) float32 array of speeds to fill (translation px/iteration, rotation
// degrees/iteration); a returned array (robots x 2) is taken instead
class PyController final : public SwarmController {
 public:
  PyController(py::object controller, py::object sensors, int robots);
  void control(const World& world, float* actuators) override;

 private:
  py::object control_;
  py::object sensors_;
  py::array_t<float> actuators_;
  int robots_;
};

// a C++ swarm controller that asks for nothing (every robot stands still), passed from Python
// as swarmsim._swarmsim.IdleController(): the baseline that measures what the Python layer
// costs per step (tools/bench/python_bench.py)
class IdleController final : public SwarmController {
 public:
  void control(const World& /*world*/, float* /*actuators*/) override {}
};

// an object with any of on_start(sim), on_step(sim), on_epoch(sim, epoch),
// on_consume(event), on_carry(event), on_end(sim); SIM is the Python Simulation. Edits of
// the world (sim.place_token...) are allowed from on_start, on_step and on_epoch only
class PyObserver final : public Observer {
 public:
  // throws TypeError when OBSERVER has none of the methods
  explicit PyObserver(py::object observer);
  // the Python Simulation the callbacks receive (before the run starts)
  void setSim(py::handle sim) { sim_ = sim; }
  void onStart(WorldView& world) override;
  void onConsume(const Consumption& event) override;
  void onCarry(const CarryEvent& event) override;
  void onStep(WorldView& world) override;
  void onEpoch(WorldView& world, int64_t epoch) override;
  void onEnd(WorldView& world) override;

 private:
  py::object method(const char* name) const;
  py::object observer_;
  py::handle sim_;  // (borrowed: the Simulation owns this observer)
  py::object onStart_, onConsume_, onCarry_, onStep_, onEpoch_, onEnd_;
};

}  // namespace swarmsim::python
