// module.cpp — the compiled module swarmsim._swarmsim (the package swarmsim re-exports it).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "python/py_simulation.h"
#include "sim/build_info.h"

namespace py = pybind11;
using swarmsim::python::PySimulation;

namespace {

// a --set value from a Python value: bools as true/false, numbers as the shortest text that
// reads back the same (repr), text as it is
std::string overrideText(py::handle value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    return py::repr(value).cast<std::string>();
  }
  if (py::isinstance(value, py::module_::import("os").attr("PathLike"))) {
    return py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>();
  }
  throw py::type_error("set: a value must be a str, int, float, bool or path, not " +
                       py::str(value.get_type().attr("__name__")).cast<std::string>());
}

std::string pathText(py::handle path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

}  // namespace

PYBIND11_MODULE(_swarmsim, m) {
  m.doc() = "swarmsim's engine: runs, NumPy views of the world, Python controllers and observers";
  m.attr("__version__") = SWARMSIM_VERSION;
  m.attr("git_commit") = swarmsim::gitCommit();

  // bad input: one line, the command line's message (without its "swarmsim: ")
  static py::exception<swarmsim::ConfigError> configError(m, "ConfigError", PyExc_ValueError);
  // an edit of the world refused (plugin.h's WorldEditError): one line saying why
  static py::exception<swarmsim::WorldEditError> worldEditError(m, "WorldEditError",
                                                                PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const swarmsim::ConfigError& e) {
      PyErr_SetString(configError.ptr(), swarmsim::escapeText(e.what()).c_str());
    } catch (const swarmsim::OutputError& e) {
      PyErr_SetString(PyExc_OSError, swarmsim::escapeText(e.what()).c_str());
    } catch (const swarmsim::WorldEditError& e) {
      PyErr_SetString(worldEditError.ptr(), e.what());
    }
  });

  py::class_<swarmsim::Consumption>(m, "Consumption", "a token consumed by a robot")
      .def_readonly("robot", &swarmsim::Consumption::robot)
      .def_readonly("token_type", &swarmsim::Consumption::tokenType)
      .def_readonly("token_index", &swarmsim::Consumption::tokenIndex)
      .def_readonly("value", &swarmsim::Consumption::value)
      .def_readonly("iteration", &swarmsim::Consumption::iteration)
      .def("__repr__", [](const swarmsim::Consumption& c) {
        return "Consumption(robot=" + std::to_string(c.robot) +
               ", token_type=" + std::to_string(c.tokenType) +
               ", token_index=" + std::to_string(c.tokenIndex) +
               ", value=" + swarmsim::formatNumber(c.value) +
               ", iteration=" + std::to_string(c.iteration) + ")";
      });

  py::class_<swarmsim::CarryEvent>(m, "CarryEvent", "a carryable token picked up or dropped")
      .def_readonly("robot", &swarmsim::CarryEvent::robot)
      .def_readonly("token_type", &swarmsim::CarryEvent::tokenType)
      .def_readonly("token_index", &swarmsim::CarryEvent::tokenIndex)
      .def_readonly("picked_up", &swarmsim::CarryEvent::pickedUp)
      .def_readonly("x", &swarmsim::CarryEvent::x)
      .def_readonly("y", &swarmsim::CarryEvent::y)
      .def_readonly("iteration", &swarmsim::CarryEvent::iteration)
      .def("__repr__", [](const swarmsim::CarryEvent& c) {
        return "CarryEvent(robot=" + std::to_string(c.robot) +
               ", token_type=" + std::to_string(c.tokenType) +
               ", token_index=" + std::to_string(c.tokenIndex) +
               ", picked_up=" + (c.pickedUp ? "True" : "False") +
               ", x=" + swarmsim::formatNumber(c.x) + ", y=" + swarmsim::formatNumber(c.y) +
               ", iteration=" + std::to_string(c.iteration) + ")";
      });

  py::class_<swarmsim::python::IdleController>(
      m, "IdleController",
      "as controller=: a C++ swarm controller that asks for nothing (the benchmark's baseline)")
      .def(py::init<>());

  py::class_<PySimulation>(m, "Simulation")
      .def(py::init([](py::object properties, py::object set, py::object seed, py::object out,
                       bool force, py::object controller, py::object observers,
                       const std::string& logLevel) {
             // the overrides as --set takes them; seed= is --seed (gRandomSeed)
             std::vector<std::string> overrides;
             if (!set.is_none()) {
               for (auto [key, value] : set.cast<py::dict>()) {
                 overrides.push_back(py::str(key).cast<std::string>() + "=" + overrideText(value));
               }
             }
             if (!seed.is_none()) overrides.push_back("gRandomSeed=" + overrideText(seed));
             const std::string outDir = out.is_none() ? "" : pathText(out);
             if (!out.is_none() && outDir.empty()) {
               throw py::value_error(
                   "out='' is empty; expected a folder path (or None: no run "
                   "folder)");
             }
             py::list observerList = observers.is_none() ? py::list() : py::list(observers);
             return std::make_unique<PySimulation>(pathText(properties), overrides, outDir, force,
                                                   logLevel, controller, observerList);
           }),
           py::arg("properties"), py::arg("set") = py::none(), py::arg("seed") = py::none(),
           py::arg("out") = py::none(), py::arg("force") = false,
           py::arg("controller") = py::none(), py::arg("observers") = py::none(),
           py::arg("log_level") = "warning")
      .def("step", &PySimulation::step, py::arg("n") = 1,
           "runs N iterations (the first one starts the run)")
      .def("run", &PySimulation::run, "runs to gMaxIt, then ends the run (run.json complete)")
      .def("close", &PySimulation::close,
           "ends the run if it has not ended and frees its folder; views keep their memory")
      .def("stop", &PySimulation::stop, py::arg("reason") = "stop() from Python",
           "from on_start, on_step or on_epoch: the run ends after this step, run.json "
           "complete with stopped_by REASON (WorldView::stopRun)")
      .def("state_hash", &PySimulation::stateHash,
           "FNV-1a of the whole state, as run.json's state hash")
      .def("neighbors", &PySimulation::neighbors, py::arg("robot"), py::arg("radius"),
           "robots other than ROBOT within RADIUS px of its centre, ascending")
      .def("neighbour_lists", &PySimulation::neighbourLists, py::arg("radius"),
           "every robot's neighbors at once: (start, ids), robot i's ascending in "
           "ids[start[i]:start[i + 1]] (new arrays)")
      .def("set_energy", &PySimulation::setEnergy, py::arg("robot"), py::arg("energy"),
           "sets a robot's energy (an observer's world-level power)")
      .def("token_values", &PySimulation::tokenValues,
           "every token's value now (a new array; values follow the season)")
      .def("set_result", &PySimulation::setResult, py::arg("key"), py::arg("value"),
           "a value for run.json's results (None: null), as a C++ plugin's setResult")
      .def("active_tokens", &PySimulation::activeTokens, "live tokens of each type")
      // the world's edits (plugin.h's WorldView): from on_start, on_step and on_epoch only,
      // refused with WorldEditError otherwise or when the world cannot take them
      .def("place_token", &PySimulation::placeToken, py::arg("token"), py::arg("x"), py::arg("y"),
           "token TOKEN, off the floor, appears at (X, Y)")
      .def("move_token", &PySimulation::moveToken, py::arg("token"), py::arg("x"), py::arg("y"),
           "token TOKEN, on the floor, moves to (X, Y)")
      .def("remove_token", &PySimulation::removeToken, py::arg("token"), py::arg("respawn_after"),
           "token TOKEN leaves the floor; back at a random free place RESPAWN_AFTER >= 1 "
           "iterations later, or -1: only when place_token puts it back")
      .def("set_token_value", &PySimulation::setTokenValue, py::arg("type"), py::arg("value"),
           "from the next consumption on, a token of TYPE is worth VALUE (whatever the season)")
      .def("set_respawn_delay", &PySimulation::setRespawnDelay, py::arg("type"), py::arg("delay"),
           "a token of TYPE consumed from now on is back DELAY >= 1 iterations later (-1: "
           "only when place_token puts it back)")
      .def("teleport_robot", &PySimulation::teleportRobot, py::arg("robot"), py::arg("x"),
           py::arg("y"), py::arg("heading"), "robot ROBOT jumps to (X, Y) facing HEADING degrees")
      .def("set_robot_colour", &PySimulation::setRobotColour, py::arg("robot"), py::arg("rgb"),
           "robot ROBOT's colour in snapshots, 0xRRGGBB")
      .def("token_fits", &PySimulation::tokenFits, py::arg("x"), py::arg("y"),
           py::arg("ignore") = -1,
           "whether a token at (X, Y) would be in the arena, off walls, robots and tokens "
           "(IGNORE: a token not counted)")
      .def("robot_fits", &PySimulation::robotFits, py::arg("robot"), py::arg("x"), py::arg("y"),
           "whether robot ROBOT at (X, Y) would be in the arena, off walls, robots and tokens")
      .def("token_value", &PySimulation::tokenValue, py::arg("type"),
           "what a token of TYPE is worth if consumed now")
      .def("ground_colour_at", &PySimulation::groundColourAt, py::arg("x"), py::arg("y"),
           "the floor's colour under (X, Y), 0xRRGGBB (white without a floor image)")
      .def("ground_zone_at", &PySimulation::groundZoneAt, py::arg("x"), py::arg("y"),
           "the floor's zone under (X, Y) (-1 without gGroundPalette)")
      .def_property_readonly("stopped_by", &PySimulation::stoppedBy,
                             "the reason a hook gave to stop the run, else None")
      .def_property_readonly("season", &PySimulation::season)
      .def_property_readonly("positive_type", &PySimulation::positiveType)
      .def_property_readonly("iteration", &PySimulation::iteration)
      .def_property_readonly("max_iterations", &PySimulation::maxIterations)
      .def_property_readonly("params", &PySimulation::params)
      .def_property_readonly("results", &PySimulation::results)
      .def_property_readonly("out", &PySimulation::outDir)
      .def_property_readonly("controller", &PySimulation::controllerName)
      .def_property_readonly("closed", &PySimulation::closed)
      .def_property_readonly("finished", &PySimulation::finished)
      .def_property_readonly("robots", &PySimulation::robots)
      .def_property_readonly("tokens", &PySimulation::tokens)
      .def_property_readonly("sensors", &PySimulation::sensors)
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](PySimulation& s, py::args) {
        s.close();
        return false;
      });
}
