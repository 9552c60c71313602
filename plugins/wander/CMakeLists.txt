# wander: a Braitenberg obstacle avoider, the smallest real controller (wander.cpp), and the
# same rule four robots at a time for the benchmark runs (wander_fast.cpp, through core/simd)
swarmsim_add_plugin(wander wander.cpp wander_fast.cpp)
target_link_libraries(wander PRIVATE swarmsim_simd)
