// plugin.cpp — registers mEDEA_rf with the engine (gController = medea_rf).
#include "medea_params.h"
#include "medea_plugin.h"

SWARMSIM_PLUGIN(medea_rf, "mEDEA_rf with individual learning (baseline, il, evo, evo_il)",
                swarmsim::medea::medeaKeys, swarmsim::medea::MedeaPlugin)
