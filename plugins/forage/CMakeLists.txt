# forage: central-place foraging, robots carry tokens to a nest drawn on the floor image
swarmsim_add_plugin(forage forage.cpp)
