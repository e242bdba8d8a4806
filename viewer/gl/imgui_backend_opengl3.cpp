// Dear ImGui's OpenGL 3 renderer backend, as Debian ships it in
// /usr/share/doc/libimgui-dev/examples/backends/, compiled unchanged.
//
// Its GL calls must go through pointers (gl_functions.hpp), so the backend
// is built with IMGUI_IMPL_OPENGL_LOADER_CUSTOM after ImGui's loader header
// with IMGL3W_IMPL: the header's `#define glXxx imgl3wProcs.gl.Xxx` then
// routes every call through the table that load_gl() fills, and this file
// holds the table and imgl3wInit2(). The backend's own default loader, which
// dlopens libGL.so.1, is never called: it would miss OSMesa.

#define IMGL3W_IMPL
#include "imgui_impl_opengl3_loader.h"

#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#include "imgui_impl_opengl3.cpp"
