#pragma once
// The Canvas on an ImGui draw list: saltbed's figures drawn live in the
// explorer, through the same vocabulary as the Cairo figures.
//
// Page points are the draw list's pixels, with the origin at the top-left
// corner of the page rectangle. Differences from Cairo, by ImGui's design:
// fills must be convex (they go through AddConvexPolyFilled; circles,
// arrow heads and boxes, all the figures fill, are), lines have butt caps
// and mitred joins, and text is the ImGui font atlas scaled to each size.

#include <string_view>
#include <vector>

#include "saltbed/render/canvas.hpp"

struct ImDrawList;
struct ImFont;

namespace saltbed::viewer {

class ImGuiCanvas final : public render::Canvas {
 public:
  // Draws onto `list` within `page`, a rectangle in screen pixels, with
  // `font` (of the list's font atlas). Drawing is clipped to the page while
  // the canvas lives.
  ImGuiCanvas(ImDrawList& list, const ImFont& font, const render::Rect& page);
  ~ImGuiCanvas() override;
  ImGuiCanvas(const ImGuiCanvas&) = delete;
  ImGuiCanvas& operator=(const ImGuiCanvas&) = delete;

  double width() const override { return page_.width(); }
  double height() const override { return page_.height(); }
  void page_path(const std::vector<render::Point>& points, bool closed,
                 const render::Stroke* stroke, const render::Color* fill) override;
  void page_ellipse(render::Point centre, double rx, double ry, const render::Stroke* stroke,
                    const render::Color* fill) override;
  void page_text(render::Point anchor, std::string_view text,
                 const render::TextStyle& style) override;
  render::Point text_size(std::string_view text, double size) const override;
  void push_clip(const render::Rect& page) override;
  void pop_clip() override;

 private:
  ImDrawList& list_;
  const ImFont& font_;
  render::Rect page_;
  int clips_ = 0;  // push_clip() calls not yet popped
};

}  // namespace saltbed::viewer
