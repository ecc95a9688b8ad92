#include "render/offscreen_target.h"

#include <GL/osmesa.h>
#include <fmt/format.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
// Mesa's OSMesa keeps the framebuffers OSMesaMakeCurrent allocates until the process ends and
// never frees them; LeakSanitizer would fail every program that renders. This hook (read by
// LeakSanitizer at exit) ignores leaks allocated inside libOSMesa only, not our own.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace farlab::render {

namespace {

// OSMesa here is llvmpipe, which compiles its shaders for the processor it runs on: with AVX2 it
// fuses multiplies and adds (FMA) that a processor without rounds twice, and about one
// anti-aliased edge pixel in ten thousand comes out a level apart (Mesa 22.3: AVX2 and AVX-512
// draw alike, SSE4.1 and SSSE3 alike, SSE2 differently again). Held to SSE4.1 (x86-64-v2, every
// x86-64 processor made since about 2011), llvmpipe compiles the same instructions on all of
// them, at no cost we could measure; the vector width alone (LP_NATIVE_VECTOR_WIDTH) changes no
// pixel. A value the user set wins. Mesa reads it once, at the process's first context.
void hold_llvmpipe_to_sse41() {
#if defined(__x86_64__)
  setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 0);
#endif
}

}  // namespace

struct OffscreenTarget::Impl {
  OSMesaContext context = nullptr;
  int width = 0;
  int height = 0;
  std::vector<unsigned char> buffer;  // what OSMesa draws into, rows bottom to top
  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }
};

OffscreenTarget::OffscreenTarget(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OffscreenTarget::~OffscreenTarget() = default;

std::unique_ptr<OffscreenTarget> OffscreenTarget::create(int width, int height) {
  if (width < 1 || height < 1) throw std::invalid_argument(fmt::format("offscreen target {}x{}: empty", width, height));
  auto impl = std::make_unique<Impl>();
  impl->width = width;
  impl->height = height;
  // No depth or stencil: ImGui draws flat, in order.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  hold_llvmpipe_to_sse41();
  impl->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl->context) throw std::runtime_error("OSMesa cannot create an OpenGL 3.3 core context");
  impl->buffer.resize(static_cast<std::size_t>(width) * height * 4);
  auto target = std::unique_ptr<OffscreenTarget>(new OffscreenTarget(std::move(impl)));
  target->make_current();
  return target;
}

int OffscreenTarget::width() const { return impl_->width; }
int OffscreenTarget::height() const { return impl_->height; }

void OffscreenTarget::make_current() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width, impl_->height))
    throw std::runtime_error(fmt::format("OSMesa cannot make a {}x{} target current", impl_->width, impl_->height));
}

void OffscreenTarget::pixels(Image& out) const {
  glFinish();
  out.width = impl_->width;
  out.height = impl_->height;
  const std::size_t stride = static_cast<std::size_t>(impl_->width) * 4;
  out.rgba.resize(stride * impl_->height);
  // OpenGL's rows run bottom to top, images' top to bottom.
  for (int y = 0; y < impl_->height; ++y)
    std::memcpy(&out.rgba[y * stride], &impl_->buffer[(impl_->height - 1 - y) * stride], stride);
}

}  // namespace farlab::render
