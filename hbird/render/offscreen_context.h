// An OSMesa (software) GL context with MuJoCo's render context on top, for
// rendering with no display. One per thread: it is made current in the
// thread that creates it and must be used only there.
#ifndef HBIRD_RENDER_OFFSCREEN_CONTEXT_H_
#define HBIRD_RENDER_OFFSCREEN_CONTEXT_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "hbird/base/error_kinds.h"
#include "hbird/plant/mujoco_handles.h"

struct osmesa_context;  // GL/osmesa.h's OSMesaContext points to one

namespace hbird {

// Rendering failed or was asked for something impossible; what() is one line.
class RenderError : public RunError {
 public:
  using RunError::RunError;
};

class OffscreenContext {
 public:
  // Renders `model` into an offscreen framebuffer of width_px x height_px.
  // Throws RenderError if OSMesa cannot make a context or the size exceeds
  // what the GL context allows (checked before anything large is allocated).
  OffscreenContext(const mjModel* model, int width_px, int height_px);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes this context current in the calling thread.
  void MakeCurrent();

  mjrContext* context() { return mujoco_context_.get(); }
  const mjrContext* context() const { return mujoco_context_.get(); }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

  // The largest width and height the current GL context renders to.
  static std::pair<int, int> MaxSizePx();

  // Packed RGB of the whole framebuffer, row 0 at the bottom (GL order).
  void ReadPixels(unsigned char* rgb);

 private:
  struct OsMesaDeleter {
    void operator()(osmesa_context* context) const;
  };
  struct MjrDeleter {
    void operator()(mjrContext* context) const;
  };

  int width_px_;
  int height_px_;
  std::unique_ptr<osmesa_context, OsMesaDeleter> osmesa_;
  // OSMesa's own (window) buffer; MuJoCo draws to its FBO, so it stays tiny.
  std::vector<unsigned char> window_buffer_;
  // A copy whose offwidth / offheight size MuJoCo's offscreen buffer.
  UniqueMjModel sized_model_;
  std::unique_ptr<mjrContext, MjrDeleter> mujoco_context_;
};

}  // namespace hbird

#endif  // HBIRD_RENDER_OFFSCREEN_CONTEXT_H_
