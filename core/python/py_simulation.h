// py_simulation.h — swarmsim.Simulation: one run driven from Python.
//
// The run is loaded, checked, built and recorded by core/sim/run.h, exactly as the command
// line does it. The engine's state (a Run) is held by a shared pointer that every NumPy view
// shares, so a view stays valid memory for as long as it lives, even after close().
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "python/py_callbacks.h"
#include "sim/run.h"

namespace swarmsim::python {

namespace py = pybind11;

class PySimulation {
 public:
  // loads and builds the run; OVERRIDES are KEY=VALUE as --set takes them. OUT empty: no
  // run folder. Throws ConfigError on bad input
  PySimulation(const std::string& properties, const std::vector<std::string>& overrides,
               const std::string& out, bool force, const std::string& logLevel,
               py::object controller, py::list observers);
  ~PySimulation();

  // N iterations (the first step starts the run); run() the rest up to gMaxIt, then the end
  void step(int64_t n);
  void run();
  // ends the run (the plugin's onEnd, run.json complete) and frees its folder; views keep
  // their memory. Idempotent
  void close();
  // an observer ends the run after this step (WorldView::stopRun: run() returns, run.json
  // complete with stopped_by REASON); the reason a plugin or an observer gave, else None
  void stop(const std::string& reason);
  py::object stoppedBy() const;

  int64_t iteration() const;
  int64_t maxIterations() const;
  uint64_t stateHash() const;
  py::dict params() const;
  py::dict results() const;
  py::object outDir() const;
  bool closed() const { return closed_; }
  bool finished() const { return finished_; }
  std::string controllerName() const;

  // the views: namespaces of read-only arrays over the engine's state (robots, tokens, the
  // last sensor readings); an error once the simulation is closed
  py::object robots() const;
  py::object tokens() const;
  py::object sensors() const;
  // the tokens' values now (a new array: set_token_value's, else the season's)
  py::array tokenValues() const;
  // robots other than ROBOT within RADIUS px of its centre, ascending (as WorldView)
  std::vector<int> neighbors(int robot, float radius) const;
  // every robot's neighbors at once (WorldView::neighbourLists): new arrays START and IDS
  py::tuple neighbourLists(float radius) const;
  // world-level power of an observer (as WorldView::energy): robot ROBOT's energy
  void setEnergy(int robot, double value);
  // the season now and its positive type (as WorldView), live tokens of each type
  int64_t season() const;
  int positiveType() const;
  std::vector<int> activeTokens() const;
  // a value for run.json's "results" (as RunOutput::setResult); None is written as null
  void setResult(const std::string& key, std::optional<double> value);

  // the WorldView edits (py_world.cpp), refused by the engine (WorldEditError) unless
  // on_start, on_step or on_epoch is running, and the reads that go with them
  void placeToken(int token, float x, float y);
  void moveToken(int token, float x, float y);
  void removeToken(int token, int64_t respawnAfter);
  void setTokenValue(int type, double value);
  void setRespawnDelay(int type, int64_t delay);
  void teleportRobot(int robot, float x, float y, float headingDeg);
  void setRobotColour(int robot, int64_t rgb);
  bool tokenFits(float x, float y, int ignore) const;
  bool robotFits(int robot, float x, float y) const;
  double tokenValue(int type) const;
  uint32_t groundColourAt(float x, float y) const;
  int groundZoneAt(float x, float y) const;

  Simulation& sim() { return run_->sim(); }

 private:
  void checkOpen(const char* what) const;
  // checkOpen, and not from inside a callback or another thread while the engine runs
  void checkIdle(const char* what) const;
  // checkOpen, and not from another thread while the engine runs (the engine checks the rest)
  void checkEdit(const char* edit) const;
  // the text run.json gives a failure E of the step (a C++ plugin's refused edit as the
  // command line words it)
  std::string failureText(const std::exception& e) const;
  void ensureStarted();
  // the run stopped on ERROR: run.json failed, nothing more runs
  void fail(const std::string& error);
  void finishRun();
  // the engine's PHASE (Simulation::start or step) with the GIL released and the run busy; an
  // exception fails the run (run.json) and propagates
  void callEngine(void (Simulation::*phase)());

  std::shared_ptr<Run> run_;
  std::unique_ptr<PyController> controller_;
  std::unique_ptr<IdleController> idle_;
  std::vector<std::unique_ptr<PyObserver>> observers_;
  py::object robotsView_, tokensView_, sensorsView_;
  bool started_ = false, finished_ = false, closed_ = false, failed_ = false;
  // the engine is inside a step, a start or an end (the GIL released, or a callback
  // running): step, run and close are refused until it is out
  bool busy_ = false;
  std::thread::id stepper_;  // the thread inside while busy_
  std::string failure_;
  std::chrono::steady_clock::time_point t0_;
  double seconds_ = 0;
};

}  // namespace swarmsim::python
