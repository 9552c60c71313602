// ray_microbench.cpp — ns per ray of the fast caster and the reference on the study's worlds.
//
// Worlds: 100 robots (radius 16) placed at random on free space of data/arena_square.png or
// data/arena_obstacles.png, with 0, 2 x 300 or 2 x 1150 tokens (radius 4), a grid of 64 px cells
// (as the engine uses). Rays: the study's 8-ray layout (range 196) of every robot at several
// random headings. One iteration is one cast, so the reported time is ns per ray; for
// castFansAll (the engine's sense phase: every robot's fan in one call, AVX-512 lanes where the
// processor has them) one iteration is all 800 rays of one set of headings, and the items per
// second are rays per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ray_scene_util.h"
#include "sense/ray_caster.h"
#include "swarmsim/rng.h"
#include "swarmsim/sensors.h"
#include "arena/arena.h"

namespace swarmsim {
namespace {

constexpr float kRange = 196;
constexpr float kCellSize = 64;  // as the engine
constexpr int kHeadingsPerRobot = 10;

// one cast's arguments
struct Ray {
  float ox, oy, dx, dy;
  int ignore;
};

// an arena, robots and tokens placed at random (the caster tests' RandomWorld), and the rays
// of every robot
struct BenchWorld {
  Arena arena;
  testing::RandomWorld discs;
  std::vector<Ray> rays;

  BenchWorld(const std::string& image, int robots, int tokensPerType)
      : arena(Arena::load(std::filesystem::path(SWARMSIM_SOURCE_DIR) / "data" / image, 1024, 1024)),
        discs(arena, robots, 2 * tokensPerType, 2, kCellSize, 2017) {
    // the study's sensor layout at random headings
    Rng rng(2018);
    const std::vector<RaySpec> layout = parseSensorLayout(kDefaultSensorLayout);
    for (int h = 0; h < kHeadingsPerRobot; ++h) {
      for (size_t i = 0; i < discs.robotX.size(); ++i) {
        const double heading = rng.uniform(0, 2 * M_PI);
        const double ch = std::cos(heading), sh = std::sin(heading);
        for (const RaySpec& spec : layout) {
          const double a = heading + spec.angleDeg * M_PI / 180;
          rays.push_back(
              {static_cast<float>(discs.robotX[i] + spec.forward * ch - spec.lateral * sh),
               static_cast<float>(discs.robotY[i] + spec.forward * sh + spec.lateral * ch),
               static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)),
               static_cast<int>(i)});
        }
      }
    }
  }

  RayScene scene() const { return discs.scene(); }
};

// worlds are built once per process, by name (Google Benchmark calls each case several times)
const BenchWorld& world(const std::string& name) {
  static std::map<std::string, std::unique_ptr<BenchWorld>> worlds;
  auto& w = worlds[name];
  if (!w) {
    if (name == "empty") w = std::make_unique<BenchWorld>("arena_square.png", 100, 0);
    if (name == "obstacles") w = std::make_unique<BenchWorld>("arena_obstacles.png", 100, 0);
    if (name == "tokens2x300") w = std::make_unique<BenchWorld>("arena_square.png", 100, 300);
    if (name == "tokens2x1150") w = std::make_unique<BenchWorld>("arena_square.png", 100, 1150);
    if (name == "obstacles2x625") {
      w = std::make_unique<BenchWorld>("arena_obstacles.png", 100, 625);
    }
  }
  return *w;
}

// times CAST over all the world's rays, in order
template <class Cast>
void runRays(benchmark::State& state, const BenchWorld& w, Cast&& cast) {
  const RayScene scene = w.scene();
  size_t k = 0;
  for (auto _ : state) {
    const Ray& r = w.rays[k];
    benchmark::DoNotOptimize(cast(scene, r));
    k = k + 1 == w.rays.size() ? 0 : k + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

void castFast(benchmark::State& state, const std::string& name) {
  const BenchWorld& w = world(name);
  const RayCaster caster(w.arena, kRange);
  runRays(state, w, [&](const RayScene& scene, const Ray& r) {
    return caster.cast(scene, r.ox, r.oy, r.dx, r.dy, kRange, r.ignore);
  });
}

// castWalls: the wall boxes where the arena is few of them (the walled square), else the march
void castWallsOnly(benchmark::State& state, const std::string& name) {
  const BenchWorld& w = world(name);
  const RayCaster caster(w.arena, kRange);
  runRays(state, w, [&](const RayScene&, const Ray& r) {
    return caster.castWalls(r.ox, r.oy, r.dx, r.dy, kRange);
  });
}

// the march over the wall bitmap, which arenas of too many wall boxes use
void marchWallsOnly(benchmark::State& state, const std::string& name) {
  const BenchWorld& w = world(name);
  const RayCaster caster(w.arena, kRange);
  runRays(state, w, [&](const RayScene&, const Ray& r) {
    return caster.marchWalls(r.ox, r.oy, r.dx, r.dy, kRange);
  });
}

void castFansAll(benchmark::State& state, const std::string& name) {
  const BenchWorld& w = world(name);
  // (a caster with the grid's wall cells following its grid, and the world's promises, as the
  // engine has them)
  RayCaster caster(w.arena, kRange, kCellSize);
  caster.follow(*w.scene().grid);
  const RayScene scene = w.scene();
  const std::vector<RaySpec> layout = parseSensorLayout(kDefaultSensorLayout);
  SceneGuarantees promises;
  promises.clearOrigins = originsWellInside(layout, scene.robotRadius);
  promises.sharedRadii = true;
  const int count = static_cast<int>(layout.size());
  std::vector<float> rayCos, raySin;
  for (const RaySpec& spec : layout) {
    rayCos.push_back(static_cast<float>(std::cos(spec.angleDeg * M_PI / 180)));
    raySin.push_back(static_cast<float>(std::sin(spec.angleDeg * M_PI / 180)));
  }
  const int robots = static_cast<int>(w.discs.robotX.size());
  // kHeadingsPerRobot sets of random headings
  Rng rng(2019);
  std::vector<std::vector<float>> c(kHeadingsPerRobot), s(kHeadingsPerRobot);
  for (int h = 0; h < kHeadingsPerRobot; ++h) {
    for (int i = 0; i < robots; ++i) {
      const double heading = rng.uniform(0, 2 * M_PI);
      c[static_cast<size_t>(h)].push_back(static_cast<float>(std::cos(heading)));
      s[static_cast<size_t>(h)].push_back(static_cast<float>(std::sin(heading)));
    }
  }
  std::vector<RayHit> out(static_cast<size_t>(robots * count));
  size_t h = 0;
  for (auto _ : state) {
    caster.castFans(scene, promises, 0, robots, w.discs.robotX.data(), w.discs.robotY.data(),
                    c[h].data(), s[h].data(), layout.data(), rayCos.data(), raySin.data(), count,
                    kRange, out.data());
    benchmark::DoNotOptimize(out.data());
    h = h + 1 == c.size() ? 0 : h + 1;
  }
  state.SetItemsProcessed(state.iterations() * robots * count);
}

void castReferenceRays(benchmark::State& state, const std::string& name) {
  const BenchWorld& w = world(name);
  runRays(state, w, [&](const RayScene& scene, const Ray& r) {
    return castReference(w.arena, scene, r.ox, r.oy, r.dx, r.dy, kRange, r.ignore);
  });
}

BENCHMARK_CAPTURE(castFast, empty, std::string("empty"));
BENCHMARK_CAPTURE(castFast, obstacles, std::string("obstacles"));
BENCHMARK_CAPTURE(castFast, tokens2x300, std::string("tokens2x300"));
BENCHMARK_CAPTURE(castFast, tokens2x1150, std::string("tokens2x1150"));
BENCHMARK_CAPTURE(castFast, obstacles2x625, std::string("obstacles2x625"));
BENCHMARK_CAPTURE(castFansAll, empty, std::string("empty"));
BENCHMARK_CAPTURE(castFansAll, obstacles, std::string("obstacles"));
BENCHMARK_CAPTURE(castFansAll, tokens2x300, std::string("tokens2x300"));
BENCHMARK_CAPTURE(castFansAll, tokens2x1150, std::string("tokens2x1150"));
BENCHMARK_CAPTURE(castWallsOnly, empty, std::string("empty"));
BENCHMARK_CAPTURE(castWallsOnly, obstacles, std::string("obstacles"));
BENCHMARK_CAPTURE(marchWallsOnly, empty, std::string("empty"));
BENCHMARK_CAPTURE(castReferenceRays, empty, std::string("empty"));
BENCHMARK_CAPTURE(castReferenceRays, tokens2x300, std::string("tokens2x300"));
BENCHMARK_CAPTURE(castReferenceRays, tokens2x1150, std::string("tokens2x1150"));

}  // namespace
}  // namespace swarmsim
