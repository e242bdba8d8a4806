// Dear ImGui's GLFW platform backend, as Debian ships it in
// /usr/share/doc/libimgui-dev/examples/backends/, compiled unchanged. It
// makes no GL calls.

#include "imgui_impl_glfw.cpp"
