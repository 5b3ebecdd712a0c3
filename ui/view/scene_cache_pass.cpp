#include "ui/view/scene_cache_pass.h"

#include <vtkCamera.h>
#include <vtkCameraPass.h>
#include <vtkLightsPass.h>
#include <vtkObjectFactory.h>
#include <vtkOpaquePass.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkOverlayPass.h>
#include <vtkProp.h>
#include <vtkRenderPassCollection.h>
#include <vtkRenderState.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSequencePass.h>
#include <vtkTranslucentPass.h>
#include <vtk_glew.h>

#include <algorithm>

namespace fm::ui {

vtkStandardNewMacro(SceneCachePass)

SceneCachePass::SceneCachePass() {
  vtkNew<vtkRenderPassCollection> steps;
  vtkNew<vtkLightsPass> lights;
  vtkNew<vtkOpaquePass> opaque;
  vtkNew<vtkTranslucentPass> translucent;
  steps->AddItem(lights);
  steps->AddItem(opaque);
  steps->AddItem(translucent);
  geometrySteps_->SetPasses(steps);
  geometry_->SetDelegatePass(geometrySteps_);
}

SceneCachePass::~SceneCachePass() {
  if (cache_) cache_->Delete();
}

void SceneCachePass::setRole(vtkProp* prop, PropRole role) {
  if (role == PropRole::Cached)
    roles_.erase(prop);
  else
    roles_[prop] = role;
  // No redraw: a prop joining or leaving the cached scene changes the scene's prop list.
}

void SceneCachePass::forget(vtkProp* prop) {
  roles_.erase(prop);
}

SceneCachePass::Background SceneCachePass::background(vtkRenderer* renderer) {
  Background b;
  renderer->GetBackground(b.colour.data());
  renderer->GetBackground2(b.colour.data() + 3);
  b.gradient = renderer->GetGradientBackground() != 0;
  return b;
}

PropRole SceneCachePass::role(vtkProp* prop) const {
  const auto it = roles_.find(prop);
  return it == roles_.end() ? PropRole::Cached : it->second;
}

void SceneCachePass::ReleaseGraphicsResources(vtkWindow* window) {
  geometry_->ReleaseGraphicsResources(window);
  overlaySteps_->ReleaseGraphicsResources(window);
  if (cache_) {
    cache_->ReleaseGraphicsResources(window);
    cache_->Delete();
    cache_ = nullptr;
  }
  valid_ = false;
}

bool SceneCachePass::ensureCache(vtkOpenGLRenderWindow* window, int width, int height) {
  if (cache_ && width == width_ && height == height_) return true;
  if (!cache_) {
    cache_ = vtkOpenGLFramebufferObject::New();
    cache_->SetContext(window);
  }
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  cache_->Bind();
  // The same formats as the render framebuffer, which a depth blit needs.
  const bool ok = cache_->PopulateFramebuffer(width, height, true, 1, VTK_UNSIGNED_CHAR, true, 32,
                                              0, window->GetStencilCapable() != 0);
  state->PopFramebufferBindings();
  width_ = width;
  height_ = height;
  valid_ = false;
  return ok;
}

void SceneCachePass::copyWhole(vtkOpenGLRenderWindow* window, vtkOpenGLFramebufferObject* from,
                               vtkOpenGLFramebufferObject* to) const {
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  from->Bind(GL_READ_FRAMEBUFFER);
  to->Bind(GL_DRAW_FRAMEBUFFER);
  const int extent[4] = {0, width_ - 1, 0, height_ - 1};
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  vtkOpenGLFramebufferObject::Blit(extent, extent, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                                   GL_NEAREST);
  state->PopFramebufferBindings();
}

void SceneCachePass::copyRenderToCache(vtkOpenGLRenderWindow* window) {
  copyWhole(window, window->GetRenderFramebuffer(), cache_);
}

void SceneCachePass::copyCacheToRender(vtkOpenGLRenderWindow* window) {
  copyWhole(window, cache_, window->GetRenderFramebuffer());
}

bool SceneCachePass::cacheStillValid(const vtkRenderState* state,
                                     const std::vector<vtkProp*>& scene) const {
  if (!valid_ || scene != cachedScene_) return false;
  vtkRenderer* renderer = state->GetRenderer();
  const vtkMTimeType at = cachedAt_.GetMTime();
  if (renderer->GetActiveCamera()->GetMTime() > at || background(renderer) != background_)
    return false;
  for (vtkProp* prop : scene) {
    // A growing prop's data may grow (its Fresh props draw that); its look may not change.
    const vtkMTimeType changed =
        role(prop) == PropRole::Growing ? prop->GetMTime() : prop->GetRedrawMTime();
    if (changed > at) return false;
  }
  return true;
}

void SceneCachePass::renderGeometry(const vtkRenderState* state, std::vector<vtkProp*>& props,
                                    bool clear) {
  if (props.empty() && !clear) return;
  vtkRenderer* renderer = state->GetRenderer();
  vtkRenderState sub(renderer);
  sub.SetFrameBuffer(state->GetFrameBuffer());
  sub.SetPropArrayAndCount(props.data(), static_cast<int>(props.size()));
  if (clear) {
    geometry_->Render(&sub);
    NumberOfRenderedProps += geometry_->GetNumberOfRenderedProps();
    return;
  }
  // What the camera pass does, without the clear (toggling an erase flag would modify the
  // renderer or the window, which makes colour bars lay themselves out again).
  renderWithoutClear(state, geometrySteps_, sub);
}

void SceneCachePass::renderWithoutClear(const vtkRenderState* state, vtkRenderPass* pass,
                                        const vtkRenderState& sub) {
  vtkRenderer* renderer = state->GetRenderer();
  vtkOpenGLState* gl = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow())->GetState();
  int width = 0, height = 0, x = 0, y = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  vtkOpenGLState::ScopedglViewport viewport(gl);
  vtkOpenGLState::ScopedglScissor scissor(gl);
  vtkOpenGLState::ScopedglEnableDisable scissorTest(gl, GL_SCISSOR_TEST);
  gl->vtkglViewport(x, y, width, height);
  gl->vtkglEnable(GL_SCISSOR_TEST);
  gl->vtkglScissor(x, y, width, height);
  pass->Render(&sub);
  NumberOfRenderedProps += pass->GetNumberOfRenderedProps();
}

void SceneCachePass::Render(const vtkRenderState* state) {
  NumberOfRenderedProps = 0;
  vtkRenderer* renderer = state->GetRenderer();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  std::vector<vtkProp*> scene, fresh, live, all;
  for (int i = 0; i < state->GetPropArrayCount(); ++i) {
    vtkProp* prop = state->GetPropArray()[i];
    all.push_back(prop);
    switch (role(prop)) {
      case PropRole::Cached:
      case PropRole::Growing:
        scene.push_back(prop);
        break;
      case PropRole::Fresh:
        fresh.push_back(prop);
        break;
      case PropRole::Live:
        live.push_back(prop);
        break;
    }
  }
  int width = 0, height = 0, x = 0, y = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  const bool canCache = window && window->GetRenderFramebuffer() && x == 0 && y == 0 &&
                        ensureCache(window, width, height);
  // Scene changes made while the cached image is drawn belong to the next frame.
  const bool reuse = canCache && cacheStillValid(state, scene);
  if (reuse) {
    copyCacheToRender(window);
    // What clearing the buffers would have set up: the depth test against the cached depth.
    vtkOpenGLState* gl = window->GetState();
    gl->vtkglEnable(GL_DEPTH_TEST);
    gl->vtkglDepthMask(GL_TRUE);
    ++cachedFrames_;
  } else {
    renderGeometry(state, scene, true);
    ++redraws_;
  }
  renderGeometry(state, fresh, false);
  if (canCache) {
    copyRenderToCache(window);
    cachedScene_ = scene;
    background_ = background(renderer);
    cachedAt_.Modified();
    valid_ = true;
  }
  renderGeometry(state, live, false);

  // Every 2D overlay over the geometry, as the renderer's own path draws them.
  vtkRenderState overlays(renderer);
  overlays.SetFrameBuffer(state->GetFrameBuffer());
  overlays.SetPropArrayAndCount(all.data(), static_cast<int>(all.size()));
  renderWithoutClear(state, overlaySteps_, overlays);
}

}  // namespace fm::ui
