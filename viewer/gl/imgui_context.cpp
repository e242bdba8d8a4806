#include "gl/imgui_context.hpp"

#include <imgui.h>

#include <array>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "gl/gl_functions.hpp"
#include "imgui_impl_opengl3.h"

namespace saltbed::viewer {
namespace {

// The characters the font atlas holds: pairs of first and last code point,
// zero-terminated. ImGui bakes only these, so a label needs its symbols here.
constexpr ImWchar kGlyphRanges[] = {
    0x0020, 0x00FF,  // Basic Latin, Latin-1 Supplement: · ± ° × µ ¹ ² ³
    0x0304, 0x0304,  // combining macron, of d̄ (the mean diameter)
    0x0370, 0x03FF,  // Greek: α β γ ... ω, μ, σ, τ
    0x2013, 0x2014,  // en and em dash
    0x2022, 0x2022,  // bullet •
    0x2070, 0x209F,  // superscript and subscript digits and signs: ⁻ ⁸ ₀ ... ₉
    0x2190, 0x2193,  // arrows ← ↑ → ↓
    0x2212, 0x2212,  // minus sign −
    0x2248, 0x2248,  // ≈
    0x2264, 0x2265,  // ≤ ≥
    0,
};

// The first four bytes of a font file stb_truetype reads: TrueType 1.0,
// Apple's 'true', OpenType with CFF outlines, and a collection.
bool is_truetype(const std::vector<unsigned char>& data) {
  constexpr std::array<const char*, 4> kSignatures = {"\x00\x01\x00\x00", "true", "OTTO", "ttcf"};
  if (data.size() < 4) return false;
  for (const char* signature : kSignatures) {
    if (std::memcmp(data.data(), signature, 4) == 0) return true;
  }
  return false;
}

std::vector<unsigned char> read_font(const std::string& font_file) {
  std::ifstream in(font_file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read the viewer font " + font_file);
  std::vector<unsigned char> data{std::istreambuf_iterator<char>(in),
                                  std::istreambuf_iterator<char>()};
  if (!is_truetype(data)) {
    throw std::runtime_error("the viewer font " + font_file + " is not a TrueType font");
  }
  return data;
}

// ImGui's light colours with a few sizes tuned for a tool whose figures sit
// on white: thin borders so that frames stand out from the light
// background, small roundings.
constexpr float kFrameBorder = 1.0f;   // px, around buttons, sliders and inputs
constexpr float kRounding = 2.0f;      // px, windows, frames and grabs
constexpr float kWindowBorder = 1.0f;  // px

void apply_style() {
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.FrameBorderSize = kFrameBorder;
  style.WindowBorderSize = kWindowBorder;
  style.WindowRounding = kRounding;
  style.FrameRounding = kRounding;
  style.GrabRounding = kRounding;
  style.Colors[ImGuiCol_WindowBg] = ImVec4(1.0f, 1.0f, 1.0f, 1.0f);
}

}  // namespace

ImGuiInstance::ImGuiInstance(const std::string& font_file, float font_pixels)
    : font_data_(read_font(font_file)) {
  if (!(font_pixels > 0.0f)) {
    throw std::invalid_argument("the viewer font size must be positive, got " +
                                std::to_string(font_pixels) + " px");
  }
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  try {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the explorer's layout is its own, not a file's
    ImFontConfig config;
    config.FontDataOwnedByAtlas = false;
    font_ = io.Fonts->AddFontFromMemoryTTF(font_data_.data(), static_cast<int>(font_data_.size()),
                                           font_pixels, &config, kGlyphRanges);
    if (font_ == nullptr || !io.Fonts->Build()) {
      throw std::runtime_error("cannot build the viewer font " + font_file + " at " +
                               std::to_string(font_pixels) + " px");
    }
    apply_style();
    if (!ImGui_ImplOpenGL3_Init(kGlslVersion)) {
      throw std::runtime_error("cannot start ImGui's OpenGL 3 renderer");
    }
  } catch (...) {
    ImGui::DestroyContext(context_);
    throw;
  }
}

ImGuiInstance::~ImGuiInstance() {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
}

void ImGuiInstance::begin_frame(float display_width, float display_height, float framebuffer_scale,
                                float delta_time) {
  if (!(display_width > 0.0f && display_height > 0.0f && framebuffer_scale > 0.0f &&
        delta_time > 0.0f)) {
    throw std::invalid_argument(
        "an ImGui frame needs a positive size, scale and time step, got " +
        std::to_string(display_width) + " x " + std::to_string(display_height) + " at scale " +
        std::to_string(framebuffer_scale) + " after " + std::to_string(delta_time) + " s");
  }
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(display_width, display_height);
  io.DisplayFramebufferScale = ImVec2(framebuffer_scale, framebuffer_scale);
  io.DeltaTime = delta_time;
  begin_frame();
}

void ImGuiInstance::begin_frame() {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

void ImGuiInstance::end_frame_and_render(const render::Color& background) {
  ImGui::Render();
  ImDrawData* data = ImGui::GetDrawData();
  gl_viewport(0, 0, static_cast<int>(data->DisplaySize.x * data->FramebufferScale.x),
              static_cast<int>(data->DisplaySize.y * data->FramebufferScale.y));
  gl_clear(background);
  ImGui_ImplOpenGL3_RenderDrawData(data);
}

}  // namespace saltbed::viewer
