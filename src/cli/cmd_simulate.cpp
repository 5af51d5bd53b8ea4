// `bogie simulate ...`: time integration of a scenario.

#include "commands.h"

namespace bogie::cli {

void registerSimulateCommand(CLI::App& app, Context& ctx) {
    registerPlannedCommand(app, ctx, "simulate", "Time simulation of a scenario",
                           "reference-model issue");
}

}  // namespace bogie::cli
