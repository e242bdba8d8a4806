#pragma once
// What the explorer writes: the current view as a figure (PNG, SVG or PDF
// through render/'s Cairo canvas, the same drawing as the window) and the
// computed history as the CSV files of `saltbed run` (hops.csv,
// collisions.csv, the same columns), so that a session's hops can be read
// by the same scripts as a run's.

#include <filesystem>
#include <string>

#include "explorer/camera.hpp"
#include "explorer/session.hpp"
#include "explorer/view_drawing.hpp"

namespace saltbed::explorer {

// Writes the view (width x height pt, format from the extension: .png,
// .svg or .pdf) as `camera` shows it. Throws InputError for an unknown
// extension, std::runtime_error when the file cannot be written.
void export_view(const std::filesystem::path& path, double width, double height,
                 const Session& session, const Camera& camera, const ViewLayers& layers,
                 const std::string& font_file);

// Writes directory/hops.csv and directory/collisions.csv with every hop and
// impact computed so far (creating the directory).
void export_history(const std::filesystem::path& directory, const Session& session);

}  // namespace saltbed::explorer
