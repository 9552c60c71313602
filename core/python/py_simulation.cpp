// py_simulation.cpp — the life of a run driven from Python: load, step, record, close.
#include "python/py_simulation.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "python/py_views.h"
#include "sim/logging.h"

namespace swarmsim::python {

namespace fs = std::filesystem;

namespace {

// the folders plugins are looked for in: beside libswarmsim.so (the build's plugins/, the
// install's lib/swarmsim/plugins/), then the command line's own search path
std::vector<fs::path> pluginSearchPath() {
  std::vector<fs::path> folders;
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&escapeText), &info) != 0 && info.dli_fname != nullptr) {
    const fs::path libDir = fs::absolute(info.dli_fname).parent_path();
    folders.push_back(libDir / "plugins");
    folders.push_back(libDir / "swarmsim" / "plugins");
  }
  for (const fs::path& f : PluginRegistry::defaultSearchPath()) {
    if (std::find(folders.begin(), folders.end(), f) == folders.end()) folders.push_back(f);
  }
  return folders;
}

// the text of the Python exception E, for run.json: "ValueError: what it said"
std::string pythonErrorText(const py::error_already_set& e) {
  return std::string(py::str(e.type().attr("__name__"))) + ": " + std::string(py::str(e.value()));
}

}  // namespace

PySimulation::PySimulation(const std::string& properties, const std::vector<std::string>& overrides,
                           const std::string& out, bool force, const std::string& logLevel,
                           py::object controller, py::list observers) {
  const auto level = parseLogLevel(logLevel);
  if (!level) {
    throw py::value_error("log_level " + quoteText(logLevel) +
                          " is not one of: trace, debug, info, warning, error");
  }
  // the observers are checked before anything is built
  for (py::handle o : observers) {
    observers_.push_back(std::make_unique<PyObserver>(py::reinterpret_borrow<py::object>(o)));
  }
  const bool idle = py::isinstance<IdleController>(controller);
  if (!controller.is_none() && !idle && !py::hasattr(controller, "control")) {
    throw py::type_error("controller " + std::string(py::repr(controller)) +
                         " has no control(sensors, actuators, iteration) method");
  }
  RunRequest request;
  request.properties = properties;
  request.overrides = overrides;
  request.outDir = out;
  request.force = force;
  request.logLevel = *level;
  request.writeFolder = !out.empty();
  // (parsing, images, placement: C++ alone, without the GIL)
  {
    py::gil_scoped_release release;
    const PluginRegistry registry(pluginSearchPath());
    run_ = std::make_shared<Run>(request, registry);
    run_->open();
  }
  robotsView_ = robotViews(run_);
  tokensView_ = tokenViews(run_);
  sensorsView_ = sensorViews(run_);
  if (idle) {
    idle_ = std::make_unique<IdleController>();
    sim().setSwarmController(idle_.get());
  } else if (!controller.is_none()) {
    controller_ = std::make_unique<PyController>(controller, sensorsView_,
                                                 run_->experiment().params.robotCount);
    sim().setSwarmController(controller_.get());
  }
}

PySimulation::~PySimulation() {
  // an unclosed simulation closes when it goes (its errors have nowhere to go then)
  try {
    close();
  } catch (py::error_already_set& e) {
    e.discard_as_unraisable("swarmsim.Simulation.__del__");
  } catch (const std::exception&) {
  }
}

void PySimulation::checkOpen(const char* what) const {
  if (closed_) {
    throw py::value_error(std::string("swarmsim.Simulation.") + what +
                          ": the simulation is closed");
  }
}

void PySimulation::checkIdle(const char* what) const {
  checkOpen(what);
  if (busy_) {
    throw std::runtime_error(std::string("swarmsim.Simulation.") + what +
                             ": the simulation is running (called from one of its callbacks, "
                             "or from another thread during a step)");
  }
}

// busy_ for the life of a scope, and the thread that runs the engine meanwhile
struct BusyScope {
  BusyScope(bool& flag, std::thread::id& stepper) : flag_(flag) {
    stepper = std::this_thread::get_id();
    flag_ = true;
  }
  ~BusyScope() { flag_ = false; }
  BusyScope(const BusyScope&) = delete;
  BusyScope& operator=(const BusyScope&) = delete;
  bool& flag_;
};

void PySimulation::ensureStarted() {
  if (started_) return;
  started_ = true;
  // the observers receive this Simulation; they run after the plugin and the snapshots
  const py::handle self = py::cast(this, py::return_value_policy::reference);
  for (auto& o : observers_) {
    o->setSim(self);
    sim().addObserver(o.get());
  }
  t0_ = std::chrono::steady_clock::now();
  callEngine(&Simulation::start);
}

std::string PySimulation::failureText(const std::exception& e) const {
  // (an edit refused to a Python observer reaches here as its Python exception: this one is
  // a C++ plugin's or observer's)
  if (dynamic_cast<const WorldEditError*>(&e) == nullptr) return e.what();
  return "plugin '" + run_->experiment().plugin.name + "' at iteration " +
         std::to_string(run_->sim().iteration()) + ": " + e.what();
}

void PySimulation::fail(const std::string& error) {
  failed_ = finished_ = true;
  failure_ = error;
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  try {
    run_->record(iteration(), seconds_, error);
  } catch (const std::exception&) {
  }
}

void PySimulation::callEngine(void (Simulation::*phase)()) {
  try {
    const BusyScope busy(busy_, stepper_);
    py::gil_scoped_release release;
    (sim().*phase)();
  } catch (py::error_already_set& e) {
    fail(pythonErrorText(e));
    throw;
  } catch (const std::exception& e) {
    fail(failureText(e));
    throw;
  }
}

void PySimulation::step(int64_t n) {
  checkIdle("step");
  if (n < 0) throw py::value_error("step(n): n = " + std::to_string(n) + " is negative");
  if (finished_) {
    throw std::runtime_error("swarmsim.Simulation.step: the run has ended" +
                             (failed_ ? " (failed: " + failure_ + ")" : std::string()));
  }
  ensureStarted();
  for (int64_t k = 0; k < n && !sim().stopRequested(); ++k) {
    // Ctrl-C (or any Python signal handler's exception) stops the run between two steps
    if (PyErr_CheckSignals() != 0) {
      fail("interrupted at iteration " + std::to_string(iteration()));
      throw py::error_already_set();
    }
    callEngine(&Simulation::step);
  }
  // (a stop asked for by a hook, the plugin's or an observer's, ends the run here)
  if (sim().stopRequested()) finishRun();
}

void PySimulation::run() {
  checkIdle("run");
  if (finished_) {
    throw std::runtime_error("swarmsim.Simulation.run: the run has ended" +
                             (failed_ ? " (failed: " + failure_ + ")" : std::string()));
  }
  ensureStarted();
  while (iteration() < maxIterations() && !sim().stopRequested()) {
    if (PyErr_CheckSignals() != 0) {
      fail("interrupted at iteration " + std::to_string(iteration()));
      throw py::error_already_set();
    }
    callEngine(&Simulation::step);
  }
  finishRun();
}

void PySimulation::finishRun() {
  if (finished_) return;
  try {
    const BusyScope busy(busy_, stepper_);
    py::gil_scoped_release release;
    sim().finish();
  } catch (py::error_already_set& e) {
    fail(pythonErrorText(e));
    throw;
  } catch (const std::exception& e) {
    fail(failureText(e));
    throw;
  }
  finished_ = true;
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  try {
    run_->record(iteration(), seconds_, "");
  } catch (const OutputError& e) {
    failed_ = true;
    failure_ = e.what();
    throw;
  }
}

void PySimulation::close() {
  if (closed_ || !run_) return;
  checkIdle("close");
  // a run closed before its end ends here: onEnd, and run.json complete at this iteration
  if (!finished_) {
    ensureStarted();
    finishRun();
  }
  closed_ = true;
  sim().setSwarmController(nullptr);
  run_->closeFolder();
  // (the views share the state and keep it while they live)
  robotsView_ = tokensView_ = sensorsView_ = py::object();
  run_.reset();
}

int64_t PySimulation::iteration() const {
  checkOpen("iteration");
  return run_->sim().world().iteration();
}

int64_t PySimulation::maxIterations() const {
  checkOpen("max_iterations");
  return run_->experiment().params.maxIterations;
}

uint64_t PySimulation::stateHash() const {
  checkOpen("state_hash");
  return run_->sim().world().stateHash();
}

py::dict PySimulation::params() const {
  checkOpen("params");
  py::dict d;
  // (a named entry, not a structured binding: clang does not capture those in lambdas)
  for (const auto& entry : run_->experiment().config.items) {
    const py::str key(entry.first);
    std::visit([&](const auto& v) { d[key] = py::cast(v); }, entry.second.value);
  }
  return d;
}

py::dict PySimulation::results() const {
  checkOpen("results");
  py::dict d;
  for (const auto& [key, value] : run_->runRecord().results) {
    d[py::str(key)] = value ? py::cast(*value) : py::object(py::none());
  }
  return d;
}

py::object PySimulation::outDir() const {
  checkOpen("out");
  if (!run_->writesFolder()) return py::none();
  return py::module_::import("pathlib").attr("Path")(run_->dir().string());
}

std::string PySimulation::controllerName() const {
  checkOpen("controller");
  return run_->experiment().plugin.name;
}

py::object PySimulation::robots() const {
  checkOpen("robots");
  return robotsView_;
}

py::object PySimulation::tokens() const {
  checkOpen("tokens");
  return tokensView_;
}

py::object PySimulation::sensors() const {
  checkOpen("sensors");
  return sensorsView_;
}

py::array PySimulation::tokenValues() const {
  checkOpen("token_values");
  const World& world = run_->sim().world();
  const std::vector<int32_t>& types = world.tokens().type;
  py::array_t<double> values(static_cast<py::ssize_t>(types.size()));
  double* out = values.mutable_data();
  for (size_t i = 0; i < types.size(); ++i) {
    out[i] = world.tokenValueAt(types[i], world.iteration());
  }
  return values;
}

std::vector<int> PySimulation::neighbors(int robot, float radius) const {
  checkOpen("neighbors");
  if (robot < 0 || robot >= run_->experiment().params.robotCount) {
    throw py::index_error("neighbors: robot " + std::to_string(robot) + " is not in [0, " +
                          std::to_string(run_->experiment().params.robotCount) + ")");
  }
  if (!(radius >= 0) || !std::isfinite(radius)) {
    throw py::value_error("neighbors: radius must be a finite number >= 0");
  }
  std::vector<int> out;
  run_->sim().neighbors(robot, radius, out);
  return out;
}

py::tuple PySimulation::neighbourLists(float radius) const {
  checkOpen("neighbour_lists");
  if (!(radius >= 0) || !std::isfinite(radius)) {
    throw py::value_error("neighbour_lists: radius must be a finite number >= 0");
  }
  // (copies: the engine's lists are refilled by its next call)
  const NeighbourLists lists = run_->sim().neighbourLists(radius);
  py::array_t<int32_t> start(static_cast<py::ssize_t>(lists.start.size()));
  py::array_t<int32_t> ids(static_cast<py::ssize_t>(lists.ids.size()));
  std::copy(lists.start.begin(), lists.start.end(), start.mutable_data());
  std::copy(lists.ids.begin(), lists.ids.end(), ids.mutable_data());
  return py::make_tuple(start, ids);
}

void PySimulation::setEnergy(int robot, double value) {
  checkOpen("set_energy");
  if (robot < 0 || robot >= run_->experiment().params.robotCount) {
    throw py::index_error("set_energy: robot " + std::to_string(robot) + " is not in [0, " +
                          std::to_string(run_->experiment().params.robotCount) + ")");
  }
  if (!std::isfinite(value)) throw py::value_error("set_energy: the energy must be finite");
  run_->sim().energy()[robot] = value;
}

int64_t PySimulation::season() const {
  checkOpen("season");
  return run_->sim().season();
}

int PySimulation::positiveType() const {
  checkOpen("positive_type");
  return run_->sim().positiveType();
}

std::vector<int> PySimulation::activeTokens() const {
  checkOpen("active_tokens");
  std::vector<int> live;
  for (int type = 0; type < run_->experiment().params.tokenTypes; ++type) {
    live.push_back(run_->sim().activeTokens(type));
  }
  return live;
}

void PySimulation::setResult(const std::string& key, std::optional<double> value) {
  checkOpen("set_result");
  if (key.empty()) throw py::value_error("set_result: the key is empty");
  run_->sim().output().setResult(key, value);
}

}  // namespace swarmsim::python
