# wander: a Braitenberg obstacle avoider, the smallest real controller
swarmsim_add_plugin(wander wander.cpp)
