// `bogie table ...`: contact-table tools.

#include <iostream>

#include "bogie/common/errors.h"
#include "bogie/common/paths.h"
#include "bogie/rsgeo/rsgeo_table.h"
#include "bogie/rsgeo/table_summary.h"
#include "commands.h"

namespace bogie::cli {

namespace {
struct TableInfoOptions {
    std::string file;
    bool json = false;
};
}  // namespace

void registerTableCommands(CLI::App& app, Context& ctx) {
    CLI::App* table = app.add_subcommand("table", "Wheel/rail contact tables (RSGEO layout)");
    table->require_subcommand(1);

    auto opts = std::make_shared<TableInfoOptions>();
    CLI::App* info = table->add_subcommand(
        "info", "Summary of a contact table: rows, y range, N, contact angle, rolling-radius "
                "difference, start of flange contact");
    info->add_option("FILE", opts->file, "RSGEO table file, or a shipped table name")
        ->required();
    info->add_flag("--json", opts->json, "print the summary as JSON");
    info->callback([&ctx, opts]() {
        ctx.action = [opts]() {
            const RsgeoTable t = RsgeoTable::read(resolveTablePath(opts->file));
            for (const auto& w : t.warnings()) printWarning(w);
            const TableSummary s = summarizeTable(t);
            std::cout << (opts->json ? formatSummaryJson(s) : formatSummaryText(s));
            return static_cast<int>(kExitOk);
        };
    });

    registerPlannedCommand(*table, ctx, "make",
                           "Compute a contact table from wheel and rail profiles",
                           "contact-geometry issue");
    registerPlannedCommand(*table, ctx, "conicity", "Equivalent conicity after EN 15302",
                           "contact-geometry issue");
}

}  // namespace bogie::cli
