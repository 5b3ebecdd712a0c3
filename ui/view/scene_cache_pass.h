#pragma once

#include <vtkNew.h>
#include <vtkRenderPass.h>
#include <vtkTimeStamp.h>

#include <array>
#include <unordered_map>
#include <vector>

class vtkCameraPass;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOverlayPass;
class vtkProp;
class vtkRenderer;
class vtkSequencePass;

namespace fm::ui {

// How a prop takes part in the cached scene of SceneCachePass.
enum class PropRole {
  Cached,   // part of the cached image; any change to it redraws the cache
  Growing,  // part of the cached image; its growth is drawn by Fresh props, so its data may
            // change without a redraw (its actor and property may not)
  Fresh,    // drawn into the cache over the cached image: what a Growing prop gained since
  Live,     // drawn over the cached image every frame, never kept in it
};

// A render pass for frames drawn while something moves step by step over a still scene (the
// stepper's overlay over the mesh). The scene's opaque and translucent geometry is drawn once
// into an offscreen framebuffer (colour and depth) and kept while the camera, the size and the
// scene's props stay the same; each frame then copies it back, draws the Fresh props into it
// (depth-tested against the cached depth, so the picture is the one a full redraw would give)
// and the Live props and every 2D overlay over it. No FXAA: the still picture is drawn by the
// renderer's own path.
class SceneCachePass : public vtkRenderPass {
 public:
  static SceneCachePass* New();
  vtkTypeMacro(SceneCachePass, vtkRenderPass)

  void Render(const vtkRenderState* state) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  void setRole(vtkProp* prop, PropRole role);
  void forget(vtkProp* prop);
  // The next frame redraws the cached image.
  void invalidate() { valid_ = false; }
  // Frames that redrew the cached image, and frames drawn from it (for tests and profiles).
  long cacheRedraws() const { return redraws_; }
  long cachedFrames() const { return cachedFrames_; }

 protected:
  SceneCachePass();
  ~SceneCachePass() override;

 private:
  SceneCachePass(const SceneCachePass&) = delete;
  void operator=(const SceneCachePass&) = delete;

  // The renderer's background, the one renderer setting the cached image depends on (its
  // modification time also counts switching between passes).
  struct Background {
    std::array<double, 6> colour{};
    bool gradient = false;
    bool operator==(const Background&) const = default;
  };
  static Background background(vtkRenderer* renderer);
  PropRole role(vtkProp* prop) const;
  bool cacheStillValid(const vtkRenderState* state, const std::vector<vtkProp*>& scene) const;
  bool ensureCache(vtkOpenGLRenderWindow* window, int width, int height);
  void renderGeometry(const vtkRenderState* state, std::vector<vtkProp*>& props, bool clear);
  void renderWithoutClear(const vtkRenderState* state, vtkRenderPass* pass,
                          const vtkRenderState& sub);
  void copyRenderToCache(vtkOpenGLRenderWindow* window);
  void copyCacheToRender(vtkOpenGLRenderWindow* window);
  // Colour and depth of the whole view, from one framebuffer to the other.
  void copyWhole(vtkOpenGLRenderWindow* window, vtkOpenGLFramebufferObject* from,
                 vtkOpenGLFramebufferObject* to) const;

  vtkNew<vtkCameraPass> geometry_;  // camera → lights, opaque, translucent
  vtkNew<vtkSequencePass> geometrySteps_;
  vtkNew<vtkOverlayPass> overlaySteps_;  // the 2D overlays
  vtkOpenGLFramebufferObject* cache_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  bool valid_ = false;
  vtkTimeStamp cachedAt_;
  std::vector<vtkProp*> cachedScene_;
  Background background_;  // the Cached and Growing props the cache holds
  std::unordered_map<vtkProp*, PropRole> roles_;
  long redraws_ = 0;
  long cachedFrames_ = 0;
};

}  // namespace fm::ui
