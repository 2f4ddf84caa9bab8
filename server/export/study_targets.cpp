#include "server/export/study_targets.hpp"

#include "server/study/study.hpp"

namespace clicker::exporting {

void add_target_tasks(const study::Study& study, ExportOptions& options)
{
    for (const auto& environment : study.resources.environments) {
        if (!environment.true_task.empty()) {
            options.target_tasks[{study.name, environment.command}] = environment.true_task;
        }
    }
}

} // namespace clicker::exporting
