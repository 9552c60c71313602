// py_world.cpp — an observer's world-level power: the WorldView edits and reads of plugin.h.
//
// Each edit goes to the engine's own WorldView call, which refuses it (WorldEditError, raised
// in Python as swarmsim.WorldEditError) unless on_start, on_step or on_epoch is running;
// nothing here bypasses that check. Nothing here runs unless an observer calls it.
#include <cmath>
#include <string>
#include <thread>

#include "python/py_simulation.h"

namespace swarmsim::python {

void PySimulation::checkEdit(const char* edit) const {
  checkOpen(edit);
  // (the engine allows edits while its observe phase runs, on the thread that steps; a call
  // from another Python thread then would race the engine)
  if (busy_ && std::this_thread::get_id() != stepper_) {
    throw WorldEditError(std::string(edit) +
                         ": the world is edited from the simulation's own on_start, on_step "
                         "and on_epoch only, not from another thread");
  }
}

void PySimulation::placeToken(int token, float x, float y) {
  checkEdit("placeToken");
  sim().placeToken(token, x, y);
}

void PySimulation::moveToken(int token, float x, float y) {
  checkEdit("moveToken");
  sim().moveToken(token, x, y);
}

void PySimulation::removeToken(int token, int64_t respawnAfter) {
  checkEdit("removeToken");
  sim().removeToken(token, respawnAfter);
}

void PySimulation::setTokenValue(int type, double value) {
  checkEdit("setTokenValue");
  sim().setTokenValue(type, value);
}

void PySimulation::setRespawnDelay(int type, int64_t delay) {
  checkEdit("setRespawnDelay");
  sim().setRespawnDelay(type, delay);
}

void PySimulation::teleportRobot(int robot, float x, float y, float headingDeg) {
  checkEdit("teleportRobot");
  sim().teleportRobot(robot, x, y, headingDeg);
}

void PySimulation::setRobotColour(int robot, int64_t rgb) {
  checkEdit("setRobotColour");
  // (a Python int of any size: those no uint32_t holds are refused as the engine words it)
  const uint32_t colour = rgb < 0 || rgb > 0xFFFFFFFFLL ? 0xFFFFFFFFu : static_cast<uint32_t>(rgb);
  if (colour != rgb) {
    throw WorldEditError("setRobotColour: robot " + std::to_string(robot) + ": colour " +
                         std::to_string(rgb) + " is not 0xRRGGBB");
  }
  sim().setRobotColour(robot, colour);
}

void PySimulation::stop(const std::string& reason) {
  checkEdit("stopRun");
  sim().stopRun(reason);
}

py::object PySimulation::stoppedBy() const {
  checkOpen("stopped_by");
  const std::string& reason = run_->sim().stopReason();
  return reason.empty() ? py::object(py::none()) : py::object(py::str(reason));
}

bool PySimulation::tokenFits(float x, float y, int ignore) const {
  checkOpen("token_fits");
  return run_->sim().tokenFits(x, y, ignore);
}

bool PySimulation::robotFits(int robot, float x, float y) const {
  checkOpen("robot_fits");
  return run_->sim().robotFits(robot, x, y);
}

double PySimulation::tokenValue(int type) const {
  checkOpen("token_value");
  const int types = run_->experiment().params.tokenTypes;
  if (type < 0 || type >= types) {
    throw py::index_error("token_value: type " + std::to_string(type) + " is not in [0, " +
                          std::to_string(types) + ")");
  }
  return run_->sim().tokenValue(type);
}

uint32_t PySimulation::groundColourAt(float x, float y) const {
  checkOpen("ground_colour_at");
  return run_->sim().groundColourAt(x, y);
}

int PySimulation::groundZoneAt(float x, float y) const {
  checkOpen("ground_zone_at");
  return run_->sim().groundZoneAt(x, y);
}

}  // namespace swarmsim::python
