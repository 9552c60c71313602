// py_views.cpp — the arrays over robots, tokens and sensor readings.
#include "python/py_views.h"

#include <cstddef>
#include <string>
#include <vector>

namespace swarmsim::python {

namespace {

// a read-only array of SHAPE and byte STRIDES over DATA, holding RUN alive
template <class T>
py::array view(const std::shared_ptr<Run>& run, const T* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides) {
  py::capsule owner(new std::shared_ptr<Run>(run),
                    [](void* p) { delete static_cast<std::shared_ptr<Run>*>(p); });
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// one value per item: a vector's elements as a 1-D array
template <class T>
py::array column(const std::shared_ptr<Run>& run, const std::vector<T>& values) {
  return view(run, values.data(), {static_cast<py::ssize_t>(values.size())},
              {static_cast<py::ssize_t>(sizeof(T))});
}

py::object simpleNamespace(py::kwargs fields) {
  return py::module_::import("types").attr("SimpleNamespace")(**fields);
}

}  // namespace

py::object robotViews(const std::shared_ptr<Run>& run) {
  const RobotArrays& r = run->sim().world().robots();
  py::kwargs f;
  f["x"] = column(run, r.x);
  f["y"] = column(run, r.y);
  f["heading"] = column(run, r.headingDeg);
  f["energy"] = column(run, r.energy);
  // (RobotStatus is one byte: 0 stopped, 1 active)
  static_assert(sizeof(RobotStatus) == 1);
  f["status"] = view(run, reinterpret_cast<const uint8_t*>(r.status.data()),
                     {static_cast<py::ssize_t>(r.status.size())}, {1});
  f["translation"] = column(run, r.translation);
  f["rotation"] = column(run, r.rotation);
  // the ground sensor (white and -1 without a floor), the token carried (-1 none), the
  // display colour (0xRRGGBB, set_robot_colour)
  f["ground_colour"] = column(run, r.groundColour);
  f["ground_zone"] = column(run, r.groundZone);
  f["carrying"] = column(run, r.carrying);
  f["colour"] = view(run, run->sim().robotColour(), {static_cast<py::ssize_t>(r.x.size())},
                     {static_cast<py::ssize_t>(sizeof(uint32_t))});
  return simpleNamespace(f);
}

py::object tokenViews(const std::shared_ptr<Run>& run) {
  const TokenArrays& t = run->sim().world().tokens();
  py::kwargs f;
  f["x"] = column(run, t.x);
  f["y"] = column(run, t.y);
  f["type"] = column(run, t.type);
  f["alive"] = column(run, t.alive);
  f["carrier"] = column(run, t.carrier);  // the robot carrying it, -1 none
  return simpleNamespace(f);
}

py::object sensorViews(const std::shared_ptr<Run>& run) {
  const World& world = run->sim().world();
  const RobotArrays& r = world.robots();
  const auto robots = static_cast<py::ssize_t>(world.params().robotCount);
  const auto rays = static_cast<py::ssize_t>(world.params().rays.size());
  // each reading is a RayHit of 16 bytes: the fields as strided robots x rays arrays
  const std::vector<py::ssize_t> shape{robots, rays};
  const std::vector<py::ssize_t> strides{rays * static_cast<py::ssize_t>(sizeof(RayHit)),
                                         static_cast<py::ssize_t>(sizeof(RayHit))};
  const auto* base = reinterpret_cast<const std::byte*>(r.hits.data());
  const auto field = [&](size_t offset) { return base + offset; };
  py::kwargs f;
  f["distance"] =
      view(run, reinterpret_cast<const float*>(field(offsetof(RayHit, distance))), shape, strides);
  static_assert(sizeof(HitKind) == 1);
  f["kind"] =
      view(run, reinterpret_cast<const uint8_t*>(field(offsetof(RayHit, kind))), shape, strides);
  f["type"] =
      view(run, reinterpret_cast<const int32_t*>(field(offsetof(RayHit, type))), shape, strides);
  f["index"] =
      view(run, reinterpret_cast<const int32_t*>(field(offsetof(RayHit, index))), shape, strides);
  f["range"] = world.params().sensorRange;
  // per robot (as RobotSensors): the floor under it and the token it carries
  f["ground_colour"] = column(run, r.groundColour);
  f["ground_zone"] = column(run, r.groundZone);
  f["carrying"] = column(run, r.carrying);
  return simpleNamespace(f);
}

}  // namespace swarmsim::python
