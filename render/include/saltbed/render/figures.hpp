#pragma once
// saltbed's figures: the paper's Figs. 1 to 7 and Table 1 recomputed, and
// results of the default scene. Each is drawn from the engine's own data (a
// real bed, a real collision record, a real ensemble) and is a function of
// (scene, seed): the same inputs give the same bytes.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "saltbed/accuracy_study.hpp"
#include "saltbed/render/cairo_canvas.hpp"
#include "saltbed/render/canvas.hpp"
#include "saltbed/scene.hpp"

namespace saltbed::render {

struct FigureContext {
  Scene scene;             // the scene whose bed, flow and grain are drawn
  std::uint64_t seed = 1;  // every random stream of the figure
  std::string font_file;   // assets/fonts/DejaVuSans.ttf
};

struct Figure {
  std::string_view name;     // "fig1", ..., "table1", "trajectory", "statistics"
  std::string_view caption;  // one sentence, for the index and the docs
  double width;              // pt
  double height;             // pt
  void (*draw)(Canvas& canvas, const FigureContext& context);
};

// Every figure, in the order of the paper, then the results.
std::span<const Figure> all_figures();
// The figure of that name; throws InputError listing the names.
const Figure& find_figure(std::string_view name);

// Draws `figure` and writes it to `path` in `format`.
void render_figure(const Figure& figure, const FigureContext& context, ImageFormat format,
                   const std::string& path);

// The standard plot area of a figure: the page less margins for tick
// labels and titles (pt).
Rect plot_area(const Canvas& canvas, double left = 52.0, double right = 14.0, double top = 24.0,
               double bottom = 40.0);
// A figure title at the top left of the page.
void draw_title(Canvas& canvas, std::string_view title);

// The draw functions, one per figure (render/src/figures/*.cpp).
void draw_fig1_elevation(Canvas& canvas, const FigureContext& context);
void draw_fig2_collision(Canvas& canvas, const FigureContext& context);
void draw_fig3_simple_bed(Canvas& canvas, const FigureContext& context);
void draw_fig4_segment_density(Canvas& canvas, const FigureContext& context);
void draw_fig5_rejections(Canvas& canvas, const FigureContext& context);
void draw_fig6_bed(Canvas& canvas, const FigureContext& context);
void draw_fig7_contact_frame(Canvas& canvas, const FigureContext& context);
void draw_table1(Canvas& canvas, const FigureContext& context);
void draw_trajectory(Canvas& canvas, const FigureContext& context);
void draw_statistics(Canvas& canvas, const FigureContext& context);

// The work-precision figure of an accuracy study (`saltbed accuracy`),
// drawn from the study's results (not a function of a seed: its time axis
// is measured).
void draw_work_precision(Canvas& canvas, const AccuracyStudy& study, std::string_view title);

}  // namespace saltbed::render
