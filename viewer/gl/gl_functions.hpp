#pragma once
// The OpenGL functions saltbed calls, reached only through pointers.
//
// One saltbed binary renders both into a GLFW window (libGL through GLX)
// and into headless OSMesa frames. Calling gl* symbols directly would bind
// every call to whichever of the two libraries the linker saw first, so no
// saltbed code and no ImGui backend calls GL by symbol: load_gl() fills the
// pointer table of ImGui's OpenGL 3 loader (imgl3w, which the backend's
// calls go through) and saltbed's own few functions below from the
// get-proc-address callback of the context that is current. The table is
// process-wide: the viewer renders from one thread.

#include <cstdint>
#include <vector>

#include "saltbed/render/canvas.hpp"

namespace saltbed::viewer {

// A GL function as a get-proc-address callback returns it, and such a
// callback (glfwGetProcAddress, OSMesaGetProcAddress, eglGetProcAddress).
using GlProc = void (*)();
using ProcLoader = GlProc (*)(const char* name);

// The GL version saltbed's shaders (GLSL 330 core) and ImGui's backend need.
inline constexpr int kGlMajorVersion = 3;
inline constexpr int kGlMinorVersion = 3;

// Loads every GL function of saltbed and of ImGui's OpenGL 3 backend from
// `loader`, for the context current on this thread. The contexts of this
// module call it from their make_current(); after a switch of context the
// pointers belong to the new one. Throws std::runtime_error when a function
// is missing or the context is older than 3.3.
void load_gl(ProcLoader loader);

// One process holds contexts of two GL libraries: GLX ones (through GLFW)
// and OSMesa ones. Both are Mesa and share one GL dispatch, but each library
// tracks its own current context: binding a context of one while the
// other's is still bound crashes in glXMakeCurrent, and a GLX context that
// GLX believes current would not be bound again. So a context is bound
// only after the other library's current one is released.
//
// A function that releases its library's current context on this thread.
using ReleaseCurrent = void (*)();
// Call before binding a context of the library that `release` releases:
// releases the thread's current context if another library bound it, and
// records `release` as the way to release the one bound next.
void take_current(ReleaseCurrent release);
// Call when a context of that library stopped being current (it was
// destroyed while current), so that nothing is released for it later.
void drop_current(ReleaseCurrent release);

// The calls below need load_gl() first.
void gl_viewport(int x, int y, int width, int height);
// Clears the colour buffer of the current framebuffer to `color`.
void gl_clear(const render::Color& color);
// Waits until every GL command issued has completed.
void gl_finish();
// The width x height pixels at the origin of the current read framebuffer
// as RGBA8, rows top-down (GL returns them bottom-up; they are flipped).
std::vector<std::uint8_t> gl_read_rgba(int width, int height);

}  // namespace saltbed::viewer
