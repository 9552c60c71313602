// old_api_plugin.cpp — a real plugin library as one built against plugin API 2 registers
// itself: the descriptor, whose layout every version keeps, says apiVersion 2. The registry
// must refuse it with both versions named (plugin_registry_test.cpp) before touching anything
// else of it (its Plugin and WorldView would not match this engine's).
#include "swarmsim/plugin.h"

namespace {

std::vector<swarmsim::KeyDecl> noKeys() { return {}; }

}  // namespace

SWARMSIM_PLUGIN_EXPORT const swarmsim::PluginDescriptor* swarmsim_plugin_descriptor() {
  static const swarmsim::PluginDescriptor descriptor{
      2, "old_api", "built against plugin API 2", &noKeys,
      [](const swarmsim::PluginEnv&) -> std::unique_ptr<swarmsim::Plugin> { return nullptr; }};
  return &descriptor;
}
