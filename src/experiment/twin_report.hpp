#pragma once
// The twin's change report (shm_twin report): what changed on the deck at the last survey.
// In --out: report.md and report.json (new cracks, cracks that grew since their previous sighting,
// cells overdue for inspection: not inspected at the last survey, with the date each was last
// inspected), plots/crack_widths.png (each tracked crack's measured width over time) and
// change_map.png (the deck and its cells, overdue ones red, the cracks coloured by state: new red,
// growing orange, stable green, not seen grey).

#include "twin/store.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace shm::experiment {

/// The report's figures as report.json holds them.
nlohmann::json twinChanges(const twin::TwinSnapshot& twin, const twin::TrackerConfig& tracker = {});

/// Writes the report of the twin file `twin_path` into `out` (staged, replaced whole, core/output_dir.hpp). Throws core::Error("twin", ...) for a file that is not a twin.
void writeTwinReport(const std::string& twin_path, const std::filesystem::path& out);

}  // namespace shm::experiment
