#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/translate/rendition_report.h"

namespace rose::tools::synth {

void add_verify_command(CLI::App& app, ToolContext& context) {
  auto db = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "verify", "Re-hash every recorded rendition file; report missing or changed files (exit 3).");
  add_catalog_option(*command, *db);
  command->callback([db, &context] {
    const auto catalog = open_catalog_to_read(*db);
    std::size_t checked = 0;
    const auto problems = translate::verify_renditions(*catalog, &checked);
    for (const auto& problem : problems)
      std::cerr << problem.path << ": " << problem.problem << '\n';
    std::cout << checked << " files checked, " << problems.size() << " missing or changed\n";
    context.exit_code = problems.empty() ? kExitOk : kExitPartialFailure;
  });
}

}  // namespace rose::tools::synth
