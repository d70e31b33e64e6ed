#pragma once
/// @file html_reports.h
/// The HTML reports of `suspsim paper` and `suspsim run` (html_report.h renders them).

#include <string>
#include <vector>

#include "suspsim/io/output.h"
#include "suspsim/report/html_report.h"
#include "suspsim/report/paper.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim {

/// The reproduction: the paper's claims with a verdict measured on `cases`, the tables of
/// summary.csv and of the envelope exits, figures 3-11, the scenario and its provenance.
/// `chain` names the chain ("ideal", "deployed") in the title; empty: none named.
HtmlReport PaperHtmlReport(const std::vector<PaperCase>& cases, const Scenario& scenario,
                           const std::string& chain = "ideal");

/// One run: its status, metrics per window, envelope exits, figures 3-11 and the scenario.
HtmlReport RunHtmlReport(const Trajectory& trajectory, const SimulationStatus& status,
                         const RunReport& report, const Scenario& scenario);

/// The rows of a CSV text (RFC 4180 quoting) as a table; cells that parse completely as numbers
/// become numbers. Throws std::invalid_argument for a row of another width than the header.
HtmlTable HtmlTableFromCsv(std::string id, std::string title, const std::string& csv);

/// The provenance of every scenario value (key, where it comes from) as a table.
HtmlTable ProvenanceTable(std::string id, const Scenario& scenario);

}  // namespace suspsim
