#pragma once
// JSON forms of bed parameters and bed statistics, shared by the commands
// that print them.

#include <nlohmann/json.hpp>

#include "saltbed/bed/bed_parameters.hpp"
#include "saltbed/bed/bed_statistics.hpp"
#include "saltbed/ensemble/running_stats.hpp"

namespace saltbed::cli {

nlohmann::json to_json(const RunningStats& stats);
nlohmann::json to_json(const BedParameters& parameters);
nlohmann::json to_json(const BedStatistics& statistics);

}  // namespace saltbed::cli
