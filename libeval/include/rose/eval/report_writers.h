#pragma once

// The text of each report file, from the report model (report.h says what each file holds).

#include <string>

#include "rose/eval/report.h"
#include "rose/eval/report_panels.h"

namespace rose::eval {

std::string markdown_report(const ReportModel& model);
std::string latex_table(const ReportModel& model);
std::string results_csv(const ReportModel& model);
std::string results_json(const ReportModel& model);
std::string html_report(const ReportModel& model, const PanelSet& panels);

}  // namespace rose::eval
